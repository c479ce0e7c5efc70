#include "server/mission_map.hpp"

#include <unordered_map>

#include "server/protocol/errors.hpp"
#include "server/protocol/read.hpp"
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
    if (v.destinations.size() < kMaxViewDestinations) {
      v.destinations.push_back({d.id, plane.coordinates(d.at), assigned ? s->second.first : "",
                                assigned ? s->second.second : 0});
    }
    if (!assigned) v.unassigned.push_back({d.id, "no route serves it"});
  }
  return v;
}

bool live_mission_view(Service& service, const std::string& name, protocol::MapView& out) {
  Problem problem;
  std::vector<MissionRoute> routes;
  std::uint64_t version = 0;
  double cost = 0, bound = 0;
  std::optional<LatLon> origin;
  const bool live = service.with_live_mission(name, [&](const Mission& m) {
    origin = m.origin();
    problem = m.problem();
    routes = m.routes();
    version = m.version();
    cost = m.cost();
    bound = m.lower_bound();
  });
  if (!live) return false;
  out = map_from_mission(name, problem, routes, version, cost, bound);
  // A WGS84 mission's view is in lon/lat around its own origin, as it was
  // given (the plane is the GeoFrame's, so placing it there is exact).
  if (origin) out = protocol::place_on_earth(out, *origin);
  return true;
}

json mission_map(Service& service, const json& params) {
  protocol::require_object(params, "", {"mission"});
  const std::string name = protocol::read_string(params, "", "mission");
  // routes.get's errors for a mission that is not live (unknown,
  // restoring, unavailable), named as it names them.
  service.call("routes.get", {{"mission", name}, {"max_legs", 1}}, nullptr);
  protocol::MapView view;
  if (!live_mission_view(service, name, view)) {
    throw protocol::ProtocolError(protocol::kUnknownMission, "mission",
                                  "no mission '" + name + "'");
  }
  return protocol::map_to_json(view);
}

}  // namespace uavroute::server
