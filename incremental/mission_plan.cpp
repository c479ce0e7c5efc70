// The plan's side of a mission: local repairs after each change, the
// guarantee against MVA's routes, and the exchange with the optimiser.
#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"
#include "core/optimiser.hpp"
#include "incremental/mission.hpp"
#include "incremental/plan_search.hpp"

namespace uavroute {

namespace {

std::size_t index_of(const PlanRoute& r, VertexId z) {
  return static_cast<std::size_t>(std::find(r.stops.begin(), r.stops.end(), z) - r.stops.begin());
}

// At most this many destinations of a new UAV's tree are offered to it
// directly; the optimiser moves the rest if that pays.
constexpr std::size_t kTakeOverCandidates = 256;

// The route as served already has these stops with these arrival headings.
bool same_route(const PlanRoute& served, const std::vector<VertexId>& stops,
                const std::vector<Angle>& headings) {
  if (served.stops != stops || headings.size() != stops.size()) return false;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    if (mod2pi(served.legs[i].arrival_heading) != mod2pi(headings[i])) return false;
  }
  return true;
}

}  // namespace

void Mission::plan_set(UavState& u, PlanRoute route) {
  for (VertexId v : u.plan.stops) {
    if (plan_owner_[v] == u.slot) plan_owner_[v] = kNoSlot;
  }
  u.plan = std::move(route);
  for (VertexId v : u.plan.stops)
    plan_owner_[v] = u.slot;
}

bool Mission::plan_insert(VertexId z, std::vector<std::string>& changed, std::uint32_t skip,
                          bool local, const std::vector<char>* only) {
  // Candidate places: next to z's neighbours in the plane (two Delaunay
  // rings), at the start of nearby UAVs' routes, and at both ends of the
  // route of the UAV whose tree holds z — never a scan of every position.
  // Under makespan every route's ends too (an idle UAV far away may be the
  // one to take it), and when none of them keeps its range, every gap of
  // every route that a straight bound does not rule out (at once when not
  // `local`: a destination tried again, which seldom fits).
  local = local || !ranged();
  std::vector<std::pair<std::uint32_t, std::size_t>> gaps;
  auto route_ends = [&](const UavState& u) {
    if (u.slot == skip) return;
    gaps.emplace_back(u.slot, 0);
    gaps.emplace_back(u.slot, u.plan.stops.size());
  };
  for (VertexId w : local ? forest_.nearby(z, 2) : std::vector<VertexId>{}) {
    if (forest_.is_uav(w)) {
      route_ends(uav_by_id_.at(id_of_vertex_[w]));
      continue;
    }
    const std::uint32_t s = plan_owner_[w];
    if (s == kNoSlot || s == skip) continue;
    const std::size_t i = index_of(uav_in_slot(s).plan, w);
    gaps.emplace_back(s, i);
    gaps.emplace_back(s, i + 1);
  }
  if (local) route_ends(uav_by_id_.at(id_of_vertex_[forest_.owner(z)]));
  if (local && objective_ != ObjectiveKind::total) {
    for (const std::string& id : uav_order_)
      route_ends(uav_by_id_.at(id));
  }
  const PlanObjective objective = plan_objective();
  // A capped mission opens no route while max_uavs fly.
  const bool can_open = may_open();
  std::uint32_t best_slot = kNoSlot;
  Insertion best;
  double best_score = std::numeric_limits<double>::infinity();
  // The gaps are tried by a lower bound on their score (straight legs:
  // RouteFlyer::insertion_bound; the objective's delta grows with the
  // route's length), and once a gap's bound exceeds the best score found no
  // later one can beat it. The choice is the scan's in (slot, gap) order —
  // the least score, ties to the first — whatever the order tried.
  std::uint32_t best_gap_slot = kNoSlot;
  std::size_t best_gap = 0;
  std::vector<std::pair<double, std::size_t>> by_bound;
  const auto search = [&] {
    std::sort(gaps.begin(), gaps.end());
    gaps.erase(std::unique(gaps.begin(), gaps.end()), gaps.end());
    by_bound.clear();
    for (std::size_t i = 0; i < gaps.size(); ++i) {
      const auto [slot, gap] = gaps[i];
      if (only != nullptr && (*only)[slot] == 0) continue;
      const UavState& u = uav_in_slot(slot);
      if (ranged() && range_short(u)) continue;
      if (!can_open && u.plan.stops.empty()) continue;
      const Length bound = flyer(u).insertion_bound(u.plan, gap, z);
      by_bound.emplace_back(objective.delta(slot, u.plan.length + bound), i);
    }
    std::sort(by_bound.begin(), by_bound.end());
    for (const auto& [bound, i] : by_bound) {
      if (bound > best_score) break;  // every later gap's score is above its bound
      const auto [slot, gap] = gaps[i];
      const UavState& u = uav_in_slot(slot);
      const Insertion at = flyer(u).insertion(u.plan, gap, z);
      if (!fits(u, u.plan.length + at.delta)) continue;
      const double score = objective.delta(slot, u.plan.length + at.delta);
      const bool first = std::pair(slot, gap) < std::pair(best_gap_slot, best_gap);
      if (score < best_score || (best_slot != kNoSlot && score == best_score && first)) {
        best = at, best_slot = slot, best_score = score;
        best_gap_slot = slot, best_gap = gap;
      }
    }
  };
  search();
  if (best_slot == kNoSlot && !can_open) {
    // The places near z are all on idle UAVs a full cap keeps idle: the
    // flying routes' ends and the gaps beside each one's stop nearest to z
    // (O(N) once, only then), so that z is not left out for want of a look.
    gaps.clear();
    flying_gaps(z, skip, gaps);
    search();
  }
  if (best_slot == kNoSlot && ranged()) {
    gaps.clear();
    range_gaps(z, skip, gaps, only);
    search();
  }
  plan_owner_[z] = best_slot;
  if (best_slot == kNoSlot) {
    unassigned_.insert(z);  // fits nowhere within the ranges
    return false;
  }
  unassigned_.erase(z);
  UavState& u = uav_in_slot(best_slot);
  flyer(u).insert(u.plan, z, best);
  changed.push_back(u.uav.id);
  return true;
}

void Mission::flying_gaps(VertexId z, std::uint32_t skip,
                          std::vector<std::pair<std::uint32_t, std::size_t>>& gaps) const {
  const Point at = forest_.position(z);
  for (const std::string& id : uav_order_) {
    const UavState& u = uav_by_id_.at(id);
    if (u.slot == skip || u.plan.stops.empty()) continue;
    gaps.emplace_back(u.slot, 0);
    gaps.emplace_back(u.slot, u.plan.stops.size());
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < u.plan.stops.size(); ++i) {
      const double d = distance(forest_.position(u.plan.stops[i]), at);
      if (d < best) best = d, nearest = i;
    }
    gaps.emplace_back(u.slot, nearest);
    gaps.emplace_back(u.slot, nearest + 1);
  }
}

void Mission::plan_remove(VertexId z, std::vector<std::string>& changed) {
  unassigned_.erase(z);
  const std::uint32_t s = plan_owner_[z];
  if (s == kNoSlot) return;
  UavState& u = uav_in_slot(s);
  flyer(u).remove(u.plan, index_of(u.plan, z));
  plan_owner_[z] = kNoSlot;
  changed.push_back(u.uav.id);
}

void Mission::plan_take_over(UavState& fresh, std::vector<std::string>& changed) {
  // The destinations the new UAV's tree took from the others are the ones
  // likely cheaper with it; each moves when that shortens the plan.
  std::vector<std::pair<double, VertexId>> cand;
  for (VertexId d : fresh.mva.sequence)
    cand.emplace_back(squared_distance(forest_.position(d), fresh.uav.pose.point()), d);
  std::sort(cand.begin(), cand.end());
  if (cand.size() > kTakeOverCandidates) cand.resize(kTakeOverCandidates);
  const RouteFlyer mine = flyer(fresh);
  if (range_short(fresh)) return;
  if (fresh.plan.stops.empty() && !may_open()) return;  // max_uavs fly already
  for (const auto& [dist, d] : cand) {
    const std::uint32_t s = plan_owner_[d];
    if (s == kNoSlot || s == fresh.slot) continue;
    UavState& other = uav_in_slot(s);
    const std::size_t i = index_of(other.plan, d);
    const Length gain = flyer(other).removal_gain(other.plan, i);
    Insertion best;
    best.delta = std::numeric_limits<Length>::infinity();
    for (std::size_t g = 0; g <= fresh.plan.stops.size(); ++g) {
      const Insertion at = mine.insertion(fresh.plan, g, d);
      if (at.delta < best.delta) best = at;
    }
    if (!fits(fresh, fresh.plan.length + best.delta)) continue;
    // Judged by the objective over both routes (for total: the saving).
    const double change = plan_objective().delta(fresh.slot, fresh.plan.length + best.delta, s,
                                                 other.plan.length - gain);
    if (!(change < -1e-9 * std::max(1.0, gain))) continue;
    flyer(other).remove(other.plan, i);
    mine.insert(fresh.plan, d, best);
    plan_owner_[d] = fresh.slot;
    changed.push_back(other.uav.id);
  }
}

bool Mission::mva_within_ranges() const {
  if (!ranged()) return true;
  return std::all_of(uav_by_id_.begin(), uav_by_id_.end(),
                     [&](const auto& e) { return fits(e.second, e.second.mva.length); });
}

double Mission::mva_value() const {
  std::vector<Length> lengths(uav_of_slot_.size(), 0.0);
  std::vector<double> speeds(uav_of_slot_.size(), 1.0);
  for (const auto& [id, u] : uav_by_id_) {
    lengths[u.slot] = u.mva.length;
    speeds[u.slot] = u.uav.speed;
  }
  return PlanObjective(objective_, std::move(lengths), speeds).value();
}

void Mission::plan_within_mva(std::vector<std::string>& changed) {
  // MVA's routes serve every destination; when they keep every range they
  // are a plan too, and the served one is never worse (MVA ignores ranges:
  // with a range they break, there is nothing to fall back to).
  if (!mva_within_ranges()) return;
  const double mva = mva_value();
  if (unassigned_.empty() && plan_objective().value() <= mva + 1e-9 * std::max(1.0, mva)) return;
  // The guarantee: serve them, and let the optimiser improve from there.
  for (const std::string& id : uav_order_) {
    UavState& u = uav_by_id_.at(id);
    PlanRoute r{u.mva.sequence, u.mva.legs, u.mva.length};
    if (r.stops != u.plan.stops || r.length != u.plan.length) changed.push_back(id);
    plan_set(u, std::move(r));
  }
  unassigned_.clear();
  ++epoch_;
}

PlanJob Mission::plan_job() const {
  PlanJob j;
  j.epoch = epoch_;
  j.layout = compactions_;
  j.cost = cost();
  std::vector<std::uint32_t> index(forest_.slot_count(), static_cast<std::uint32_t>(-1));
  j.objective = objective_;
  j.max_uavs = max_uavs_;
  for (const auto& [id, d] : dest_by_id_) {
    index[d.vertex] = static_cast<std::uint32_t>(j.destinations.size());
    j.destinations.push_back(d.vertex);
    j.points.push_back(d.dest.at);
    j.priorities.push_back(d.dest.priority);
  }
  for (const std::string& id : uav_order_) {
    const UavState& u = uav_by_id_.at(id);
    j.uavs.push_back(id);
    j.vehicles.push_back(u.uav);
    std::vector<std::uint32_t> route;
    std::vector<Angle> headings;
    for (std::size_t i = 0; i < u.plan.stops.size(); ++i) {
      route.push_back(index[u.plan.stops[i]]);
      headings.push_back(u.plan.legs[i].arrival_heading);
    }
    j.routes.push_back(std::move(route));
    j.headings.push_back(std::move(headings));
    j.settled.push_back(u.plan.settled ? 1 : 0);
  }
  return j;
}

ChangeResult Mission::apply_plan(const PlanJob& job,
                                 const std::vector<std::vector<std::uint32_t>>& routes,
                                 const std::vector<std::vector<Angle>>& headings) {
  const ChangeResult none{version_, {}};
  if (job.epoch != epoch_) return apply_rebased_plan(job, routes, headings);
  if (job.uavs != uav_order_ || routes.size() != job.uavs.size() ||
      headings.size() != routes.size()) {
    return none;  // made for another state
  }
  // Every destination at most once, every route within its range as flown,
  // or the plan is refused.
  std::vector<char> seen(job.destinations.size(), 0);
  std::vector<PlanRoute> fresh(routes.size());
  std::vector<Length> lengths(uav_of_slot_.size(), 0.0);
  std::vector<double> speeds(uav_of_slot_.size(), 1.0);
  for (std::size_t v = 0; v < routes.size(); ++v) {
    if (headings[v].size() != routes[v].size()) return none;
    for (std::uint32_t i : routes[v]) {
      if (i >= seen.size() || seen[i]) return none;
      seen[i] = 1;
      fresh[v].stops.push_back(job.destinations[i]);
    }
    // Flown from the current poses: a pose report since the job was taken
    // changes the first leg only. A route the search left as it is served
    // is already flown from the current pose: kept, not flown again (less
    // time under the mission's lock).
    const UavState& u = uav_by_id_.at(job.uavs[v]);
    if (same_route(u.plan, fresh[v].stops, headings[v])) {
      fresh[v] = u.plan;
    } else {
      flyer(u).fly(fresh[v], headings[v]);
    }
    fresh[v].settled = true;  // the optimiser's flight of this order
    if (!fits(u, fresh[v].length) && !fresh[v].stops.empty()) return none;
    lengths[u.slot] = fresh[v].length;
    speeds[u.slot] = u.uav.speed;
  }
  if (capped()) {  // the cap, whatever the search did
    const auto with_stops = std::count_if(fresh.begin(), fresh.end(),
                                          [](const PlanRoute& r) { return !r.stops.empty(); });
    if (static_cast<std::size_t>(with_stops) > *max_uavs_) return none;
  }
  // Less priority left out first, then the objective.
  double left = 0.0;
  for (std::size_t i = 0; i < seen.size(); ++i)
    left +=
        seen[i]
            ? 0.0
            : static_cast<double>(dest_by_id_.at(id_of_vertex_[job.destinations[i]]).dest.priority);
  const double left_now = unassigned_priority();
  const double value = PlanObjective(objective_, std::move(lengths), speeds).value();
  const double served = plan_objective().value();
  if (left > left_now) return none;
  if (left == left_now && !(value < served - 1e-9 * std::max(1.0, served))) return none;
  unassigned_.clear();
  reassign_all_ = true;  // what the search left out was never tried in every route
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i]) {
      unassigned_.insert(job.destinations[i]);
      plan_owner_[job.destinations[i]] = kNoSlot;
    }
  }
  std::vector<std::string> changed;
  for (std::size_t v = 0; v < routes.size(); ++v) {
    UavState& u = uav_by_id_.at(job.uavs[v]);
    if (fresh[v].stops == u.plan.stops && fresh[v].length == u.plan.length) continue;
    plan_set(u, std::move(fresh[v]));
    changed.push_back(u.uav.id);
  }
  return commit(std::move(changed), false);
}

ChangeResult Mission::improve(double budget_ms, int headings) {
  const PlanJob job = plan_job();
  // No budget, no search (the search reads 0 s as no deadline at all).
  if (job.destinations.empty() || !(budget_ms > 0)) return {version_, {}};
  PlanSearchOptions o;
  o.seconds = budget_ms / 1000.0;
  o.headings = headings;
  o.seed = version_ + 1;
  const PlanSearchResult r = search_plan(job, o);
  if (!r.improved) return {version_, {}};
  return apply_plan(job, r.routes, r.headings);
}

}  // namespace uavroute
