#include "core/route_flight.hpp"

#include <cmath>

#include "core/dubins.hpp"
#include "core/geometry.hpp"
#include "core/headings.hpp"
#include "core/route_build.hpp"

namespace uavroute {

namespace {

Leg make_leg(std::size_t to, DubinsWord word, Length length, Angle heading) {
  Leg leg;
  leg.to = to;
  leg.word = word;
  leg.length = length;
  leg.arrival_heading = heading;
  return leg;
}

}  // namespace

Route fly_route(const SearchInstance& inst, std::size_t v, const std::vector<std::uint32_t>& stops,
                const std::vector<Angle>& headings) {
  const SearchVehicle& veh = inst.vehicle(v);
  Route route;
  route.uav = v;
  route.sequence.assign(stops.begin(), stops.end());
  Pose pose = veh.start;
  const bool given = headings.size() == stops.size() && !stops.empty();
  for (std::size_t i = 0; i <= stops.size(); ++i) {
    const bool last = i == stops.size();
    const Point to = last ? veh.end : inst.point(stops[i]);
    const std::size_t id = last ? Leg::kEnd : stops[i];
    // One leg by core's one rule (core/route_build.hpp).
    if (given && !last && veh.turn_radius > 0.0) {
      route.legs.push_back(fly_leg(pose, Pose{to.x, to.y, headings[i]}, veh.turn_radius, id));
    } else {
      route.legs.push_back(fly_leg(pose, to, veh.turn_radius, id));
    }
    route.length += route.legs.back().length;
  }
  return route;
}

namespace {

Route plan_order(const SearchInstance& inst, std::size_t v, const std::vector<std::uint32_t>& stops,
                 int k, const std::vector<Angle>& extra) {
  const SearchVehicle& veh = inst.vehicle(v);
  Route best = fly_route(inst, v, stops);
  if (veh.turn_radius <= 0.0 || stops.empty()) return best;
  if (extra.size() == stops.size()) {
    Route given = fly_route(inst, v, stops, extra);
    if (given.length < best.length) best = std::move(given);
  }
  std::vector<Point> pts;
  pts.reserve(stops.size());
  for (std::uint32_t d : stops)
    pts.push_back(inst.point(d));
  // The alternating algorithm's headings among the candidates (core's
  // route_build.hpp), so never longer than flying them on this order.
  std::vector<std::vector<Angle>> more = alternating_headings(veh.start.point(), pts, veh.end);
  for (std::size_t i = 0; i < stops.size(); ++i) {
    if (extra.size() == stops.size()) more[i].push_back(mod2pi(extra[i]));
  }
  const HeadingPlan plan = plan_headings(veh.start, pts, veh.end, veh.turn_radius, k, more);
  if (!(plan.length < best.length)) return best;
  Route route;
  route.uav = v;
  route.sequence.assign(stops.begin(), stops.end());
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    const bool last = i == stops.size();
    route.legs.push_back(make_leg(last ? Leg::kEnd : stops[i], plan.legs[i].word(),
                                  plan.legs[i].length(),
                                  last ? plan.legs[i].end().heading : plan.headings[i]));
    route.length += plan.legs[i].length();
  }
  return route;
}

}  // namespace

Route plan_route(const SearchInstance& inst, std::size_t v, const std::vector<std::uint32_t>& stops,
                 int k, const std::vector<Angle>& extra) {
  Route best = plan_order(inst, v, stops, k, extra);
  const SearchVehicle& veh = inst.vehicle(v);
  // A closed route is as long the other way round with straight legs, not
  // with Dubins legs (the start heading favours one direction): both fly.
  if (veh.turn_radius > 0.0 && stops.size() >= 2 && veh.end == veh.start.point()) {
    const std::vector<std::uint32_t> back(stops.rbegin(), stops.rend());
    Route other = plan_order(inst, v, back, k, {});
    if (other.length < best.length) best = std::move(other);
  }
  return best;
}

std::vector<Angle> arrival_headings(const Route& route) {
  std::vector<Angle> out;
  for (std::size_t i = 0; i < route.sequence.size(); ++i)
    out.push_back(route.legs[i].arrival_heading);
  return out;
}

}  // namespace uavroute
