// The plan under ranges and the objective: which routes fit, what a route
// over its range gives up, where unassigned destinations go when room
// appears, and the certified bound of each objective.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry.hpp"
#include "incremental/mission.hpp"

namespace uavroute {

void Mission::track_range(const Uav& before, const Uav& after) {
  if (before.max_length) --ranged_count_;
  if (after.max_length) ++ranged_count_;
}

bool Mission::range_short(const UavState& u) const {
  if (!u.uav.max_length) return false;
  const Point home = u.uav.home_pose().point();
  UavState::ShortMemo& memo = u.short_memo;
  const Pose& p = u.uav.pose;
  if (memo.pose.x == p.x && memo.pose.y == p.y && memo.pose.heading == p.heading &&
      memo.home == home && memo.range == *u.uav.max_length && memo.radius == u.uav.turn_radius) {
    return memo.value;
  }
  // The empty route, as flown: the way home from the current pose.
  Pose from = p;
  const bool value = fly_free(from, home, u.uav.turn_radius, kNoVertex).length > *u.uav.max_length;
  memo = {p, home, *u.uav.max_length, u.uav.turn_radius, value};
  return value;
}

PlanObjective Mission::plan_objective() const {
  std::vector<Length> lengths(uav_of_slot_.size(), 0.0);
  std::vector<double> speeds(uav_of_slot_.size(), 1.0);
  for (const auto& [id, u] : uav_by_id_) {
    lengths[u.slot] = u.plan.length;
    speeds[u.slot] = u.uav.speed;
  }
  return PlanObjective(objective_, std::move(lengths), speeds);
}

double Mission::unassigned_priority() const {
  double s = 0.0;
  for (VertexId v : unassigned_)
    s += dest_by_id_.at(id_of_vertex_[v]).dest.priority;
  return s;
}

void Mission::range_gaps(VertexId z, std::uint32_t skip,
                         std::vector<std::pair<std::uint32_t, std::size_t>>& gaps,
                         const std::vector<char>* only) const {
  const Point zp = forest_.position(z);
  // sqrt of the squared distance: std::hypot's overflow guard is not needed
  // for range-checked coordinates and costs several times more here, where
  // every gap of every route is bounded for every unassigned destination.
  const auto straight = [](Point a, Point b) { return std::sqrt(squared_distance(a, b)); };
  for (const std::string& id : uav_order_) {
    const UavState& u = uav_by_id_.at(id);
    if (u.slot == skip || (only != nullptr && (*only)[u.slot] == 0) || range_short(u)) continue;
    const double room = u.uav.max_length ? *u.uav.max_length - u.plan.length
                                         : std::numeric_limits<double>::infinity();
    // A Dubins leg is never shorter than the straight one: an insertion
    // costs at least |a z| + |z b| minus the leg it replaces.
    for (std::size_t g = 0; g <= u.plan.stops.size(); ++g) {
      const Point a = g == 0 ? u.uav.pose.point() : forest_.position(u.plan.stops[g - 1]);
      const Point b =
          g < u.plan.stops.size() ? forest_.position(u.plan.stops[g]) : u.uav.home_pose().point();
      if (straight(a, zp) + straight(zp, b) - u.plan.legs[g].length <= room) {
        gaps.emplace_back(u.slot, g);
      }
    }
  }
}

void Mission::plan_keep_ranges(std::vector<std::string>& changed) {
  if (!ranged()) return;
  std::vector<std::pair<VertexId, std::uint32_t>> dropped;  // and the slot it left
  for (const std::string& id : uav_order_) {
    UavState& u = uav_by_id_.at(id);
    if (fits(u, u.plan.length) || u.plan.stops.empty()) continue;  // empty: nothing to give up
    changed.push_back(id);
    const RouteFlyer f = flyer(u);
    if (range_short(u)) {  // the emergency: no stops, straight home
      for (VertexId z : u.plan.stops)
        dropped.emplace_back(z, u.slot);
      PlanRoute home;
      f.fly(home);
      plan_set(u, std::move(home));
      continue;
    }
    while (!u.plan.stops.empty() && !fits(u, u.plan.length)) {
      std::size_t worst = 0;
      double worst_gain = 0.0;
      std::uint32_t worst_priority = 0;
      for (std::size_t i = 0; i < u.plan.stops.size(); ++i) {
        const std::uint32_t p = dest_by_id_.at(id_of_vertex_[u.plan.stops[i]]).dest.priority;
        const double gain = f.removal_gain(u.plan, i);
        if (i == 0 || p < worst_priority || (p == worst_priority && gain > worst_gain)) {
          worst = i, worst_gain = gain, worst_priority = p;
        }
      }
      const VertexId z = u.plan.stops[worst];
      f.remove(u.plan, worst);
      plan_owner_[z] = kNoSlot;
      dropped.emplace_back(z, u.slot);
    }
  }
  for (const auto& [z, slot] : dropped)
    plan_insert(z, changed, slot);
}

void Mission::plan_reassign(std::vector<std::string>& changed) {
  // Each unassigned destination fitted nowhere when it was last tried, in
  // every route; a route this change did not touch (its stops, pose, range
  // and home as they were) still has no room for it. Only the touched ones
  // are tried, unless the plan was replaced as a whole (or a landing
  // mission's sites moved its routes' ends): then every route.
  const bool all = reassign_all_ || landing_;
  reassign_all_ = false;
  if (unassigned_.empty()) return;
  std::vector<char> only(uav_of_slot_.size(), 0);
  bool any = all;
  for (const std::string& id : changed) {
    const auto it = uav_by_id_.find(id);
    if (it == uav_by_id_.end()) continue;  // removed
    only[it->second.slot] = 1;
    any = true;
  }
  if (!any) return;
  std::vector<std::pair<std::uint32_t, VertexId>> order;
  for (VertexId v : unassigned_)
    order.emplace_back(dest_by_id_.at(id_of_vertex_[v]).dest.priority, v);
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  for (const auto& [p, v] : order)
    plan_insert(v, changed, kNoSlot, false, all ? nullptr : &only);
}

void Mission::plan_rebuild() {
  for (const std::string& id : uav_order_) {
    UavState& u = uav_by_id_.at(id);
    PlanRoute empty;
    flyer(u).fly(empty);
    plan_set(u, std::move(empty));
  }
  unassigned_.clear();
  // Highest priority first, then the farthest from every UAV (as best's
  // start does): the far ones decide how the work spreads.
  std::vector<std::tuple<std::uint32_t, double, VertexId>> order;
  for (const auto& [id, d] : dest_by_id_) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& [uid, u] : uav_by_id_)
      nearest = std::min(nearest, distance(d.dest.at, u.uav.pose.point()));
    order.emplace_back(d.dest.priority, nearest, d.vertex);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    if (std::get<0>(a) != std::get<0>(b)) return std::get<0>(a) > std::get<0>(b);
    if (std::get<1>(a) != std::get<1>(b)) return std::get<1>(a) > std::get<1>(b);
    return std::get<2>(a) < std::get<2>(b);
  });
  std::vector<std::string> changed;
  for (const auto& [p, far, v] : order)
    plan_insert(v, changed);
  reassign_all_ = true;  // one tried early may fit a route that grew after
  ++epoch_;
}

std::vector<MissionUnassigned> Mission::unassigned() const {
  std::vector<MissionUnassigned> out;
  for (VertexId v : unassigned_) {
    const Destination& d = dest_by_id_.at(id_of_vertex_[v]).dest;
    out.push_back({d.id, "range", d.priority});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.priority != b.priority ? a.priority > b.priority : a.id < b.id;
  });
  return out;
}

Length Mission::lower_bound() const {
  // Where a route from `from` can end, at the least: its home, or in a
  // mission with landing sites the nearest site in use (any UAV may end at
  // any of them: the bound relaxes which one the certificate gives it).
  std::vector<Point> ends;
  for (const SiteState& s : sites_) {
    if (s.in_use) ends.push_back(s.site.at);
  }
  const auto to_end = [&](const UavState& u, Point from) {
    if (!landing_ || ends.empty()) return distance(from, u.uav.home_pose().point());
    double best = std::numeric_limits<double>::infinity();
    for (Point e : ends)
      best = std::min(best, distance(from, e));
    return best;
  };
  // What every plan flies whatever it serves: each UAV's way home.
  double idle_total = 0.0, idle_time = 0.0, speeds = 0.0;
  for (const auto& [id, u] : uav_by_id_) {
    const double home = to_end(u, u.uav.pose.point());
    idle_total += home;
    idle_time = std::max(idle_time, home / u.uav.speed);
    speeds += u.uav.speed;
  }
  const bool total = objective_ == ObjectiveKind::total;
  // With destinations left out another plan may serve another set: only the
  // ways home are certain.
  if (!unassigned_.empty()) return total ? idle_total : idle_time;
  const Length length = std::max(total_bound(), idle_total);
  if (total) return length;
  // Makespan: the total spread over the fleet's speeds, and the round trip
  // each destination forces on the UAV that serves it (the best that can).
  double bound = std::max(idle_time, speeds > 0.0 ? length / speeds : 0.0);
  for (const auto& [id, d] : dest_by_id_) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [uid, u] : uav_by_id_) {
      const double trip = distance(u.uav.pose.point(), d.dest.at) + to_end(u, d.dest.at);
      if (!u.uav.max_length || trip <= *u.uav.max_length) best = std::min(best, trip / u.uav.speed);
    }
    if (std::isfinite(best)) bound = std::max(bound, best);
  }
  return bound;
}

}  // namespace uavroute
