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

void Mission::plan_insert(VertexId z, std::vector<std::string>& changed, std::uint32_t skip) {
  // Candidate places: next to z's neighbours in the plane (two Delaunay
  // rings), at the start of nearby UAVs' routes, and at both ends of the
  // route of the UAV whose tree holds z — never a scan of every position.
  std::vector<std::pair<std::uint32_t, std::size_t>> gaps;
  auto route_ends = [&](const UavState& u) {
    if (u.slot == skip) return;
    gaps.emplace_back(u.slot, 0);
    gaps.emplace_back(u.slot, u.plan.stops.size());
  };
  for (VertexId w : forest_.nearby(z, 2)) {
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
  route_ends(uav_by_id_.at(id_of_vertex_[forest_.owner(z)]));
  std::sort(gaps.begin(), gaps.end());
  gaps.erase(std::unique(gaps.begin(), gaps.end()), gaps.end());
  std::uint32_t best_slot = kNoSlot;
  Insertion best;
  best.delta = std::numeric_limits<Length>::infinity();
  for (const auto& [slot, gap] : gaps) {
    const UavState& u = uav_in_slot(slot);
    const Insertion at = flyer(u).insertion(u.plan, gap, z);
    if (at.delta < best.delta) best = at, best_slot = slot;  // ties: the first in (slot, gap)
  }
  UavState& u = uav_in_slot(best_slot);
  flyer(u).insert(u.plan, z, best);
  plan_owner_[z] = best_slot;
  changed.push_back(u.uav.id);
}

void Mission::plan_remove(VertexId z, std::vector<std::string>& changed) {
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
    if (!(best.delta < gain - 1e-9 * std::max(1.0, gain))) continue;
    flyer(other).remove(other.plan, i);
    mine.insert(fresh.plan, d, best);
    plan_owner_[d] = fresh.slot;
    changed.push_back(other.uav.id);
  }
}

void Mission::plan_within_mva(std::vector<std::string>& changed) {
  const Length served = cost();
  const Length mva = mva_cost();
  if (served <= mva + 1e-9 * std::max(1.0, mva)) return;
  // The guarantee: never longer than MVA's routes on the same state. Serve
  // them, and let the optimiser improve from there.
  for (const std::string& id : uav_order_) {
    UavState& u = uav_by_id_.at(id);
    PlanRoute r{u.mva.sequence, u.mva.legs, u.mva.length};
    if (r.stops != u.plan.stops || r.length != u.plan.length) changed.push_back(id);
    plan_set(u, std::move(r));
  }
  ++epoch_;
}

PlanJob Mission::plan_job() const {
  PlanJob j;
  j.epoch = epoch_;
  j.cost = cost();
  std::vector<std::uint32_t> index(forest_.slot_count(), static_cast<std::uint32_t>(-1));
  for (const auto& [id, d] : dest_by_id_) {
    index[d.vertex] = static_cast<std::uint32_t>(j.destinations.size());
    j.destinations.push_back(d.vertex);
    j.points.push_back(d.dest.at);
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
  if (job.epoch != epoch_ || job.uavs != uav_order_ || routes.size() != job.uavs.size() ||
      headings.size() != routes.size()) {
    return none;  // made for another state
  }
  // Every destination exactly once, or the plan is refused.
  std::vector<char> seen(job.destinations.size(), 0);
  std::vector<PlanRoute> fresh(routes.size());
  Length total = 0.0;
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
    total += fresh[v].length;
  }
  if (std::find(seen.begin(), seen.end(), 0) != seen.end()) return none;
  const Length served = cost();
  if (!(total < served - 1e-9 * std::max(1.0, served))) return none;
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
  if (job.destinations.empty()) return {version_, {}};
  PlanSearchOptions o;
  o.seconds = budget_ms / 1000.0;
  o.headings = headings;
  o.seed = version_ + 1;
  const PlanSearchResult r = search_plan(job, o);
  if (!r.improved) return {version_, {}};
  return apply_plan(job, r.routes, r.headings);
}

}  // namespace uavroute
