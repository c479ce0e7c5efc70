#include "incremental/plan_route.hpp"

#include <cmath>
#include <limits>

#include "core/geometry.hpp"

namespace uavroute {

namespace {

// Arrival headings tried at an inserted destination: evenly spaced ones,
// the free heading from the departure, and the direction of the next leg.
constexpr int kInsertHeadings = 8;

}  // namespace

void RouteFlyer::total(PlanRoute& r) {
  r.length = 0.0;
  for (const Leg& l : r.legs)
    r.length += l.length;
}

Pose RouteFlyer::departure(const PlanRoute& r, std::size_t gap) const {
  if (gap == 0) return uav_.pose;
  const Point p = forest_.position(r.stops[gap - 1]);
  return {p.x, p.y, r.legs[gap - 1].arrival_heading};
}

Leg RouteFlyer::leg_to(Pose from, const PlanRoute& r, std::size_t next) const {
  if (next >= r.stops.size()) {
    return fly_free(from, uav_.home_pose().point(), uav_.turn_radius, kNoVertex);
  }
  return fly_to_pose(from, forest_.position(r.stops[next]), r.legs[next].arrival_heading,
                     uav_.turn_radius, r.stops[next]);
}

void RouteFlyer::fly(PlanRoute& r, const std::vector<Angle>& headings) const {
  r.settled = false;  // the caller says when these are the optimiser's headings
  r.legs.clear();
  Pose pose = uav_.pose;
  for (std::size_t i = 0; i < r.stops.size(); ++i) {
    const Point p = forest_.position(r.stops[i]);
    r.legs.push_back(headings.empty()
                         ? fly_free(pose, p, uav_.turn_radius, r.stops[i])
                         : fly_to_pose(pose, p, headings[i], uav_.turn_radius, r.stops[i]));
  }
  r.legs.push_back(fly_free(pose, uav_.home_pose().point(), uav_.turn_radius, kNoVertex));
  total(r);
}

Insertion RouteFlyer::insertion(const PlanRoute& r, std::size_t gap, VertexId z) const {
  const Pose from = departure(r, gap);
  const Point zp = forest_.position(z);
  const Length old_leg = r.legs[gap].length;
  Insertion best;
  best.gap = gap;
  best.delta = std::numeric_limits<Length>::infinity();
  auto consider = [&](Leg in, Pose at) {
    const Leg out = leg_to(at, r, gap);
    const Length delta = in.length + out.length - old_leg;
    if (delta < best.delta) {
      best.delta = delta;
      best.in = in;
      best.out = out;
    }
  };
  // The free heading first (with r = 0 the only one that matters).
  Pose at = from;
  consider(fly_free(at, zp, uav_.turn_radius, z), at);
  if (uav_.turn_radius <= 0.0) return best;
  std::vector<Angle> tries;
  for (int k = 0; k < kInsertHeadings; ++k)
    tries.push_back(kTwoPi * k / kInsertHeadings);
  const Point next =
      gap < r.stops.size() ? forest_.position(r.stops[gap]) : uav_.home_pose().point();
  if (!(next == zp)) tries.push_back(mod2pi(std::atan2(next.y - zp.y, next.x - zp.x)));
  for (Angle h : tries) {
    Pose p = from;
    const Leg in = fly_to_pose(p, zp, h, uav_.turn_radius, z);
    consider(in, p);
  }
  return best;
}

Length RouteFlyer::insertion_bound(const PlanRoute& r, std::size_t gap, VertexId z) const {
  const Point from = departure(r, gap).point();
  const Point zp = forest_.position(z);
  const Point next =
      gap < r.stops.size() ? forest_.position(r.stops[gap]) : uav_.home_pose().point();
  const Length straight = distance(from, zp) + distance(zp, next);
  // A leg to a point within 1e-12·(r + |x| + |y|) of its start is flown as
  // no leg (dubins_to_point), and the turning circles' centres round at
  // that scale: each of the two legs gives ten times that away.
  auto scale = [&](Point p) { return uav_.turn_radius + std::fabs(p.x) + std::fabs(p.y); };
  const Length slack = 1e-11 * (scale(from) + scale(zp));
  return straight * (1.0 - 1e-9) - 1e-9 - slack - r.legs[gap].length;
}

void RouteFlyer::insert(PlanRoute& r, VertexId z, const Insertion& at) const {
  r.stops.insert(r.stops.begin() + static_cast<std::ptrdiff_t>(at.gap), z);
  r.legs[at.gap] = at.out;
  r.legs.insert(r.legs.begin() + static_cast<std::ptrdiff_t>(at.gap), at.in);
  r.settled = false;
  total(r);
}

Length RouteFlyer::removal_gain(const PlanRoute& r, std::size_t index) const {
  // The bridging leg flies to the stop after it (or home), as in r.
  const Leg bridge = leg_to(departure(r, index), r, index + 1);
  return r.legs[index].length + r.legs[index + 1].length - bridge.length;
}

void RouteFlyer::remove(PlanRoute& r, std::size_t index) const {
  const Pose from = departure(r, index);
  r.stops.erase(r.stops.begin() + static_cast<std::ptrdiff_t>(index));
  r.legs.erase(r.legs.begin() + static_cast<std::ptrdiff_t>(index));
  r.legs[index] = leg_to(from, r, index);
  r.settled = false;
  total(r);
}

void RouteFlyer::refly_ends(PlanRoute& r) const {
  r.legs[0] = leg_to(uav_.pose, r, 0);
  const std::size_t last = r.stops.size();
  if (last > 0) r.legs[last] = leg_to(departure(r, last), r, last);
  total(r);
}

}  // namespace uavroute
