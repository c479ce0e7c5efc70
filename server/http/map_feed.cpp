#include "server/http/map_feed.hpp"

#include <spdlog/spdlog.h>

#include <set>
#include <unordered_map>

#include "server/protocol/line.hpp"
#include "server/service.hpp"

namespace uavroute::server {

using nlohmann::json;
using protocol::MapView;

protocol::MapView map_from_mission(const std::string& name, const Problem& problem,
                                   const std::vector<MissionRoute>& routes, std::uint64_t version,
                                   double cost, double lower_bound) {
  const protocol::Frame plane;
  MapView v;
  v.mission = name;
  v.version = version;
  v.cost = cost;
  v.lower_bound = lower_bound;
  std::unordered_map<std::string, const Uav*> uav_by_id;
  for (const Uav& u : problem.uavs) {
    uav_by_id[u.id] = &u;
    v.uavs.push_back({u.id, plane.coordinates(u.pose.point()), u.pose.heading, u.turn_radius,
                      plane.coordinates(u.home_pose().point())});
  }
  std::unordered_map<std::string, Point> at;
  for (const Destination& d : problem.destinations)
    at[d.id] = d.at;
  std::unordered_map<std::string, std::pair<std::string, std::size_t>> served;
  for (const MissionRoute& r : routes) {
    const auto it = uav_by_id.find(r.uav);
    if (it == uav_by_id.end()) continue;
    const Uav& u = *it->second;
    std::vector<FlownLeg> legs;
    legs.reserve(r.legs.size());
    for (const MissionLeg& l : r.legs) {
      const auto d = at.find(l.to);
      legs.push_back(
          {d == at.end() ? u.home_pose().point() : d->second, l.word, l.arrival_heading});
    }
    MapView::Route out;
    out.uav = r.uav;
    out.sequence = r.sequence;
    out.length = r.length;
    for (std::size_t i = 0; i < r.sequence.size(); ++i)
      served[r.sequence[i]] = {r.uav, i + 1};
    const Polyline line =
        route_polyline(u.pose, u.turn_radius, legs, protocol::default_spacing(u.turn_radius));
    out.capped = line.capped;
    for (const Point& p : line.points)
      out.line.push_back(plane.coordinates(p));
    v.routes.push_back(std::move(out));
  }
  for (const Destination& d : problem.destinations) {
    const auto s = served.find(d.id);
    const bool assigned = s != served.end();
    if (v.destinations.size() < MapFeed::kMaxViewDestinations) {
      v.destinations.push_back({d.id, plane.coordinates(d.at), assigned ? s->second.first : "",
                                assigned ? s->second.second : 0});
    }
    if (!assigned) v.unassigned.push_back({d.id, "no route serves it"});
  }
  return v;
}

MapFeed::MapFeed(Service& service, std::string tiles)
    : service_(service),
      hello_(protocol::dump(
          {{"type", "hello"}, {"tiles", tiles.empty() ? json(nullptr) : json(tiles)}})) {}

std::string MapFeed::view_message(const std::string& name) {
  Problem problem;
  std::vector<MissionRoute> routes;
  std::uint64_t version = 0;
  double cost = 0, bound = 0;
  const bool live = service_.with_live_mission(name, [&](const Mission& m) {
    problem = m.problem();
    routes = m.routes();
    version = m.version();
    cost = m.cost();
    bound = m.lower_bound();
  });
  if (!live) return {};
  json j = protocol::map_to_json(map_from_mission(name, problem, routes, version, cost, bound));
  j["type"] = "mission";
  return protocol::dump(j);
}

std::vector<std::string> MapFeed::poll() {
  const json list = service_.call("mission.list", json::object(), nullptr).at("missions");
  std::vector<std::string> out;
  std::lock_guard<std::mutex> g(lock_);
  std::set<std::string> present;
  for (const json& m : list) {
    const std::string name = m.at("mission");
    present.insert(name);
    if (m.value("state", "") != "live") continue;
    const std::uint64_t version = m.at("version");
    const auto it = versions_.find(name);
    if (it != versions_.end() && it->second == version) continue;
    try {
      std::string msg = view_message(name);
      if (msg.empty()) continue;
      versions_[name] = version;
      views_[name] = msg;
      out.push_back(std::move(msg));
    } catch (const std::exception& e) {
      spdlog::warn("map: mission '{}' could not be drawn: {}", protocol::printable(name), e.what());
      versions_[name] = version;  // not again until it changes
    }
  }
  for (auto it = views_.begin(); it != views_.end();) {
    if (present.count(it->first)) {
      ++it;
      continue;
    }
    out.push_back(protocol::dump({{"type", "removed"}, {"mission", it->first}}));
    versions_.erase(it->first);
    it = views_.erase(it);
  }
  std::string list_msg = protocol::dump({{"type", "missions"}, {"missions", list}});
  if (list_msg != list_) {
    list_ = list_msg;
    out.insert(out.begin(), std::move(list_msg));
  }
  return out;
}

std::vector<std::string> MapFeed::snapshot() {
  std::lock_guard<std::mutex> g(lock_);
  std::vector<std::string> out{hello_};
  if (!list_.empty()) out.push_back(list_);
  for (const auto& [name, msg] : views_)
    out.push_back(msg);
  return out;
}

}  // namespace uavroute::server
