// A plan the optimiser made for an older epoch, brought to the current
// state (Mission::apply_rebased_plan): long searches outlive the changes
// that arrive meanwhile (docs/incremental.md, "The optimiser").
#include <algorithm>
#include <limits>

#include "incremental/mission.hpp"

namespace uavroute {

ChangeResult Mission::apply_rebased_plan(const PlanJob& job,
                                         const std::vector<std::vector<std::uint32_t>>& routes,
                                         const std::vector<std::vector<Angle>>& headings) {
  const ChangeResult none{version_, {}};
  if (ranged() || !unassigned_.empty() || job.layout != compactions_ || job.uavs != uav_order_ ||
      routes.size() != job.uavs.size() || headings.size() != routes.size()) {
    return none;
  }
  // Vertex ids are never reused within one numbering: a job's vertex that
  // still names a live destination is that destination.
  const auto live = [&](VertexId v) {
    if (v >= id_of_vertex_.size() || id_of_vertex_[v].empty()) return false;
    const auto it = dest_by_id_.find(id_of_vertex_[v]);
    return it != dest_by_id_.end() && it->second.vertex == v;
  };
  std::vector<char> placed(forest_.slot_count(), 0);
  std::vector<PlanRoute> fresh(routes.size());
  std::vector<std::vector<Angle>> kept(routes.size());
  for (std::size_t r = 0; r < routes.size(); ++r) {
    if (headings[r].size() != routes[r].size()) return none;
    for (std::size_t k = 0; k < routes[r].size(); ++k) {
      const std::uint32_t i = routes[r][k];
      if (i >= job.destinations.size()) return none;
      const VertexId v = job.destinations[i];
      if (!live(v) || placed[v]) continue;  // gone since (or twice)
      placed[v] = 1;
      fresh[r].stops.push_back(v);
      kept[r].push_back(headings[r][k]);
    }
  }
  if (capped()) {  // the cap, whatever the search did
    const auto with_stops = std::count_if(fresh.begin(), fresh.end(),
                                          [](const PlanRoute& r) { return !r.stops.empty(); });
    if (static_cast<std::size_t>(with_stops) > *max_uavs_) return none;
  }
  // What is served now, kept to go back to.
  std::vector<PlanRoute> before;
  for (const std::string& id : uav_order_)
    before.push_back(uav_by_id_.at(id).plan);
  const double served = plan_objective().value();
  std::vector<std::string> changed;
  for (std::size_t r = 0; r < routes.size(); ++r) {
    UavState& u = uav_by_id_.at(uav_order_[r]);
    flyer(u).fly(fresh[r], kept[r]);
    fresh[r].settled = true;  // the optimiser's headings, as apply_plan's
    plan_set(u, std::move(fresh[r]));
  }
  // The destinations the job did not have (or its plan left out) go where
  // a change would put them.
  std::vector<VertexId> missing;
  for (const auto& [id, d] : dest_by_id_) {
    if (!placed[d.vertex]) missing.push_back(d.vertex);
  }
  std::sort(missing.begin(), missing.end());
  for (VertexId v : missing)
    plan_insert(v, changed);
  const double value = plan_objective().value();
  if (!unassigned_.empty() || !(value < served - 1e-9 * std::max(1.0, served))) {
    for (std::size_t r = 0; r < uav_order_.size(); ++r)
      plan_set(uav_by_id_.at(uav_order_[r]), std::move(before[r]));
    unassigned_.clear();
    return none;
  }
  changed.clear();
  for (std::size_t r = 0; r < uav_order_.size(); ++r) {
    const UavState& u = uav_by_id_.at(uav_order_[r]);
    if (u.plan.stops != before[r].stops || u.plan.length != before[r].length)
      changed.push_back(u.uav.id);
  }
  return commit(std::move(changed), false);
}

}  // namespace uavroute
