// A live mission's answers as JSON: its routes, unassigned destinations,
// plan summary, verify's report and a change's result
// (server/protocol/values_json.hpp).
#include "core/dubins_path.hpp"
#include "server/protocol/values_json.hpp"

namespace uavroute::protocol {

json route_to_json(const MissionRoute& r, const Frame& frame, const LegEnd& end) {
  json legs = json::array();
  for (const MissionLeg& l : r.legs) {
    const double heading = frame.geographic()
                               ? frame.heading_out(end(r.uav, l.to), l.arrival_heading)
                               : l.arrival_heading;
    legs.push_back({{"to", l.to},
                    {"word", std::string(word_name(l.word))},
                    {"length", l.length},
                    {"arrival_heading", heading}});
  }
  json out = {{"uav", r.uav},       {"sequence", r.sequence}, {"end", r.end},
              {"length", r.length}, {"time", r.time},         {"legs", legs}};
  if (r.range_short) out["range_short"] = true;
  return out;
}

json unassigned_to_json(const std::vector<MissionUnassigned>& unassigned) {
  json out = json::array();
  for (const MissionUnassigned& u : unassigned)
    out.push_back({{"id", u.id}, {"reason", u.reason}, {"priority", u.priority}});
  return out;
}

json plan_summary_to_json(const Mission& m) {
  const double cost = m.objective_cost(), lb = m.lower_bound();
  json out = {{"objective", objective_name(m.objective())},
              {"cost", cost},
              {"total_length", m.cost()},
              {"makespan", m.makespan()},
              {"lower_bound", lb},
              {"gap", lb > 0 ? json(cost / lb - 1.0) : json(nullptr)},
              {"unassigned", unassigned_to_json(m.unassigned())}};
  if (m.max_uavs()) {
    out["max_uavs"] = *m.max_uavs();
    out["flying"] = m.flying();
  }
  return out;
}

json routes_to_json(const std::vector<MissionRoute>& routes, const Frame& frame,
                    const LegEnd& end) {
  json out = json::array();
  for (const MissionRoute& r : routes)
    out.push_back(route_to_json(r, frame, end));
  return out;
}

json verify_to_json(const VerifyReport& r) {
  return {{"ok", r.ok},
          {"edges_match", r.edges_match},
          {"weight_match", r.weight_match},
          {"forest_weight_match", r.forest_weight_match},
          {"ct_weight_match", r.ct_weight_match},
          {"allocation_match", r.allocation_match},
          {"mva_cache_match", r.mva_cache_match},
          {"served_within_mva", r.served_within_mva},
          {"within_ranges", r.within_ranges},
          {"destinations_once", r.destinations_once},
          {"bound_within_cost", r.bound_within_cost},
          {"landing", r.landing},
          {"certificate_ok", r.certificate_ok},
          {"capped", r.capped},
          {"within_cap", r.within_cap},
          {"incremental_weight", r.incremental_weight},
          {"rebuilt_weight", r.rebuilt_weight},
          {"forest_weight", r.forest_weight},
          {"forest_rebuilt_weight", r.forest_rebuilt_weight},
          {"served_cost", r.served_cost},
          {"mva_cost", r.mva_cost},
          {"incremental_ms", r.incremental_ms},
          {"rebuild_ms", r.rebuild_ms},
          {"replaced", r.replaced},
          {"detail", r.detail}};
}

json change_to_json(const ChangeResult& c) {
  return {{"version", c.version}, {"changed", c.changed_uavs}};
}

}  // namespace uavroute::protocol
