#include "server/codec.hpp"

#include "server/json_fields.hpp"

namespace uavroute::server {

using namespace json_fields;

Pose pose_from_json(const json& j, const std::string& where, bool heading_required) {
  return {number(j, where, "x"), number(j, where, "y"),
          heading_required ? number(j, where, "heading") : number(j, where, "heading", 0.0)};
}

Uav uav_from_json(const json& j, const std::string& where) {
  only_fields(j, where, {"id", "x", "y", "heading", "turn_radius", "home"});
  Uav u;
  u.id = text(j, where, "id");
  u.pose = pose_from_json(j, where, false);
  u.turn_radius = number(j, where, "turn_radius", 0.0);
  if (j.contains("home")) {
    only_fields(j.at("home"), where + ".home", {"x", "y", "heading"});
    u.home = pose_from_json(j.at("home"), where + ".home", false);
  }
  return u;
}

Destination destination_from_json(const json& j, const std::string& where) {
  only_fields(j, where, {"id", "x", "y"});
  return {text(j, where, "id"), {number(j, where, "x"), number(j, where, "y")}};
}

std::vector<Destination> destinations_from_json(const json& params, const char* key) {
  const json& a = array(params, "", key, true);
  std::vector<Destination> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.push_back(destination_from_json(a[i], std::string(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

json route_to_json(const MissionRoute& r) {
  json legs = json::array();
  for (const MissionLeg& l : r.legs) {
    legs.push_back({{"to", l.to},
                    {"word", std::string(word_name(l.word))},
                    {"length", l.length},
                    {"arrival_heading", l.arrival_heading}});
  }
  return {{"uav", r.uav},
          {"sequence", r.sequence},
          {"end", "home"},
          {"length", r.length},
          {"legs", legs}};
}

json routes_to_json(const std::vector<MissionRoute>& routes) {
  json out = json::array();
  for (const MissionRoute& r : routes)
    out.push_back(route_to_json(r));
  return out;
}

json verify_to_json(const VerifyReport& r) {
  return {{"ok", r.ok},
          {"edges_match", r.edges_match},
          {"weight_match", r.weight_match},
          {"allocation_match", r.allocation_match},
          {"served_within_mva", r.served_within_mva},
          {"destinations_once", r.destinations_once},
          {"incremental_weight", r.incremental_weight},
          {"rebuilt_weight", r.rebuilt_weight},
          {"served_cost", r.served_cost},
          {"mva_cost", r.mva_cost},
          {"incremental_ms", r.incremental_ms},
          {"rebuild_ms", r.rebuild_ms},
          {"replaced", r.replaced},
          {"detail", r.detail}};
}

}  // namespace uavroute::server
