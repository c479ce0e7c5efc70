#include "incremental/mission.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/routing.hpp"

namespace uavroute {

ChangeResult Mission::apply(const Command& command) {
  validate(command, *this);
  return uavroute::apply(command, *this);
}

ChangeResult Mission::add_destinations(const std::vector<Destination>& destinations) {
  return apply(AddDestinations{destinations});
}
ChangeResult Mission::remove_destinations(const std::vector<std::string>& ids) {
  return apply(RemoveDestinations{ids});
}
ChangeResult Mission::add_uav(const Uav& uav) {
  return apply(AddUav{uav});
}
ChangeResult Mission::remove_uav(const std::string& id) {
  return apply(RemoveUav{id});
}
ChangeResult Mission::update_uav(const std::string& id, const Pose& pose,
                                 const std::vector<std::string>& visited,
                                 std::optional<double> max_length) {
  return apply(UpdateUav{id, pose, visited, max_length});
}
ChangeResult Mission::set_home(const std::string& id, const Pose& home) {
  return apply(SetHome{id, home});
}
ChangeResult Mission::set_objective(ObjectiveKind objective) {
  return apply(SetObjective{objective});
}
ChangeResult Mission::add_terminals(const std::vector<Terminal>& terminals) {
  return apply(AddTerminals{terminals});
}
ChangeResult Mission::remove_terminals(const std::vector<std::string>& ids) {
  return apply(RemoveTerminals{ids});
}

void Mission::name_vertex(VertexId v, const std::string& id) {
  if (id_of_vertex_.size() <= v) id_of_vertex_.resize(v + 1);
  if (plan_owner_.size() <= v) plan_owner_.resize(v + 1, kNoSlot);
  id_of_vertex_[v] = id;
}

Mission::UavState& Mission::uav_in_slot(std::uint32_t slot) {
  return uav_by_id_.at(uav_of_slot_[slot]);
}

void Mission::collect_touched(std::vector<VertexId>& owners) const {
  for (VertexId v : forest_.last_touched()) {
    if (v != IncrementalForest::kRoot && forest_.alive(v)) owners.push_back(forest_.owner(v));
  }
}

void Mission::refresh_mva(std::vector<VertexId> owners) {
  // The fallback is CF's routes (landing_refresh) or CT's (ct_refresh), at the commit.
  if (landing_ || capped()) return;
  std::sort(owners.begin(), owners.end());
  owners.erase(std::unique(owners.begin(), owners.end()), owners.end());
  for (VertexId o : owners) {
    if (!forest_.alive(o) || !forest_.is_uav(o)) continue;
    UavState& u = uav_by_id_.at(id_of_vertex_[o]);
    refresh_mva_route(u.mva, forest_, u.vertex, u.uav);
  }
}

ChangeResult Mission::commit(std::vector<std::string> changed, bool state) {
  // Every change ends the same way: the certificate of a mission with
  // landing sites repaired (the sites its routes end at may move), ranges
  // kept, unassigned destinations tried again where room may have appeared,
  // and never worse than the fallback (MVA's or CF's routes).
  if (landing_ && state) landing_refresh(changed);
  if (capped() && state) ct_refresh();
  plan_keep_ranges(changed);
  plan_reassign(changed);
  plan_within_mva(changed);
  compact_if_sparse();
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  ++version_;
  if (state) state_version_ = version_;
  return {version_, std::move(changed)};
}

ChangeResult Mission::apply_add_destinations(const std::vector<Destination>& destinations) {
  if (destinations.empty()) return {version_, {}};  // nothing to do: no new version
  std::vector<VertexId> owners;
  std::vector<VertexId> added;
  for (const Destination& d : destinations) {
    const VertexId v = forest_.insert(d.at, false);
    name_vertex(v, d.id);
    dest_by_id_.emplace(d.id, DestState{d, v});
    if (landing_) landing_keep(v, &d.at);
    if (capped()) ct_.add(v, d.at);
    collect_touched(owners);
    added.push_back(v);
  }
  refresh_mva(std::move(owners));
  std::vector<std::string> changed;
  for (VertexId v : added)
    plan_insert(v, changed);
  ++epoch_;
  return commit(std::move(changed));
}

void Mission::remove_destination(VertexId v, std::vector<VertexId>& owners,
                                 std::vector<std::string>& changed) {
  plan_remove(v, changed);
  owners.push_back(forest_.owner(v));  // its old tree changes
  forest_.remove(v);
  if (capped()) ct_.remove(v);
  collect_touched(owners);
  dest_by_id_.erase(id_of_vertex_[v]);
  if (landing_) landing_keep(v, nullptr);
}

ChangeResult Mission::apply_remove_destinations(const std::vector<std::string>& ids) {
  if (ids.empty()) return {version_, {}};  // nothing to do: no new version
  std::vector<VertexId> owners;
  std::vector<std::string> changed;
  for (const std::string& id : ids)
    remove_destination(dest_by_id_.at(id).vertex, owners, changed);
  refresh_mva(std::move(owners));
  ++epoch_;
  return commit(std::move(changed));
}

ChangeResult Mission::apply_add_uav(const Uav& uav) {
  const VertexId v = forest_.insert(uav.pose.point(), true);
  name_vertex(v, uav.id);
  const auto slot = static_cast<std::uint32_t>(uav_of_slot_.size());
  uav_of_slot_.push_back(uav.id);
  UavState state{uav, v, uav.pose.point(), slot, {}, {}, {}};
  if (!state.uav.home) state.uav.home = uav.pose;  // home is the pose at creation
  track_range(Uav{}, uav);
  UavState& u = uav_by_id_.emplace(uav.id, std::move(state)).first->second;
  if (landing_) take_free_site(u);  // the certificate may assign it another
  uav_order_.push_back(uav.id);
  std::vector<VertexId> owners{v};
  collect_touched(owners);
  refresh_mva(std::move(owners));
  std::vector<std::string> changed{uav.id};  // a new UAV always has a new route
  // With landing sites the fallback routes are CF's, flown in commit():
  // the new UAV's is needed now, for what it takes over.
  if (landing_) landing_refresh(changed);
  if (capped()) ct_refresh();  // likewise CT's
  flyer(u).fly(u.plan);        // no stops yet: straight home (or to its site)
  plan_take_over(u, changed);
  ++epoch_;
  return commit(std::move(changed));
}

ChangeResult Mission::apply_remove_uav(const std::string& id) {
  UavState& u = uav_by_id_.at(id);
  const std::vector<VertexId> orphans = u.plan.stops;
  const std::uint32_t slot = u.slot;
  track_range(u.uav, Uav{});
  if (SiteState* s = landing_ ? site(u.site) : nullptr) s->in_use = false;  // free again
  forest_.remove(u.vertex);
  std::vector<VertexId> owners;
  collect_touched(owners);
  uav_by_id_.erase(id);
  uav_order_.erase(std::find(uav_order_.begin(), uav_order_.end(), id));
  uav_of_slot_[slot].clear();
  refresh_mva(std::move(owners));
  std::vector<std::string> changed{id};
  for (VertexId z : orphans) {
    plan_owner_[z] = kNoSlot;
    plan_insert(z, changed, slot);
  }
  ++epoch_;
  return commit(std::move(changed));
}

double Mission::anchor_distance() const {
  // Re-anchoring a UAV of a landing mission moves a depot of CF's forest: a
  // repair (often a full solve, tens of milliseconds at a thousand
  // destinations) on every pose report of a flying UAV. Its anchor follows
  // only once the bound would lose its share of landing_anchor_slack.
  if (!landing_ || uav_by_id_.empty()) return options_.coalesce_distance;
  const double share = options_.landing_anchor_slack * landing_forest_.weight() /
                       static_cast<double>(uav_by_id_.size());
  return std::max(options_.coalesce_distance, share);
}

ChangeResult Mission::apply_update_uav(const std::string& id, const Pose& pose,
                                       const std::vector<std::string>& visited,
                                       std::optional<double> max_length) {
  std::vector<VertexId> owners;
  std::vector<std::string> changed{id};
  for (const std::string& d : visited)
    remove_destination(dest_by_id_.at(d).vertex, owners, changed);
  UavState& u = uav_by_id_.at(id);
  u.uav.pose = pose;
  if (max_length) {  // the range reported from this pose (commit() repairs the plan)
    Uav after = u.uav;
    after.max_length = max_length;
    track_range(u.uav, after);
    u.uav.max_length = max_length;
  }
  if (distance(pose.point(), u.anchor) >= anchor_distance()) {
    // Moved far: the forest re-hangs it (insert first, so a last UAV never
    // leaves its destinations without a tree).
    const VertexId fresh = forest_.insert(pose.point(), true);
    collect_touched(owners);
    forest_.remove(u.vertex);
    collect_touched(owners);
    name_vertex(fresh, id);
    u.vertex = fresh;
    u.anchor = pose.point();
  }
  owners.push_back(u.vertex);  // its first legs start from the new pose
  refresh_mva(std::move(owners));
  // The plan keeps its order: only the first leg leaves from the new pose.
  flyer(u).refly_ends(u.plan);
  if (!visited.empty()) ++epoch_;
  return commit(std::move(changed));
}

ChangeResult Mission::apply_set_home(const std::string& id, const Pose& home) {
  UavState& u = uav_by_id_.at(id);
  u.uav.home = home;
  refresh_mva({u.vertex});  // only the last leg changes
  flyer(u).refly_ends(u.plan);
  return commit({id});
}

ChangeResult Mission::apply_set_objective(ObjectiveKind objective) {
  objective_ = objective;
  ++epoch_;  // the optimiser's running jobs were for the other objective
  std::vector<std::string> changed;
  // A plan made for the other objective starts again by insertion when
  // that is better under the new one (it seldom is not: switching back to
  // total brings MVA's routes in through commit()).
  std::map<std::string, PlanRoute> before;
  for (const auto& [id, u] : uav_by_id_)
    before.emplace(id, u.plan);
  const std::set<VertexId> before_unassigned = unassigned_;
  const double left_before = unassigned_priority();
  const double value_before = plan_objective().value();
  plan_rebuild();
  const double left = unassigned_priority();
  if (left > left_before || (left == left_before && plan_objective().value() >= value_before)) {
    for (auto& [id, r] : before)
      plan_set(uav_by_id_.at(id), std::move(r));
    unassigned_ = before_unassigned;
  } else {
    for (const auto& [id, r] : before) {
      const PlanRoute& now = uav_by_id_.at(id).plan;
      if (now.stops != r.stops || now.length != r.length) changed.push_back(id);
    }
  }
  return commit(std::move(changed));
}

std::vector<MissionRoute> Mission::routes(const std::vector<std::string>& uavs) const {
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    if (!uav_by_id_.count(uavs[i])) {
      throw Error(Errc::unknown_id, "uavs[" + std::to_string(i) + "]", "no UAV '" + uavs[i] + "'");
    }
  }
  std::vector<MissionRoute> out;
  for (const std::string& id : uav_order_) {
    if (!uavs.empty() && std::find(uavs.begin(), uavs.end(), id) == uavs.end()) continue;
    const UavState& u = uav_by_id_.at(id);
    MissionRoute r;
    r.uav = id;
    r.sequence.reserve(u.plan.stops.size());
    for (VertexId v : u.plan.stops)
      r.sequence.push_back(id_of_vertex_[v]);
    if (landing_) r.end = u.site;
    r.legs.reserve(u.plan.legs.size());
    for (const Leg& l : u.plan.legs) {
      r.legs.push_back(
          {l.to == kNoVertex ? r.end : id_of_vertex_[l.to], l.word, l.length, l.arrival_heading});
    }
    r.length = u.plan.length;
    r.time = u.plan.length / u.uav.speed;
    r.range_short = range_short(u);
    out.push_back(std::move(r));
  }
  return out;
}

Length Mission::cost() const {
  Length total = 0.0;
  for (const auto& [id, u] : uav_by_id_)
    total += u.plan.length;
  return total;
}

double Mission::makespan() const {
  double most = 0.0;
  for (const auto& [id, u] : uav_by_id_)
    most = std::max(most, u.plan.length / u.uav.speed);
  return most;
}

double Mission::objective_cost() const {
  return objective_ == ObjectiveKind::total ? cost() : makespan();
}

Length Mission::mva_cost() const {
  Length total = 0.0;
  for (const auto& [id, u] : uav_by_id_)
    total += u.mva.length;
  return total;
}

Length Mission::total_bound() const {
  // Every route from the latest pose is at least the route from the anchor
  // minus the distance between them (triangle inequality), and the forest
  // over anchors bounds those.
  Length slack = 0.0;
  for (const auto& [id, u] : uav_by_id_)
    slack += distance(u.uav.pose.point(), u.anchor);
  // A landing mission's forest is CF's constrained forest over the same
  // anchors, the sites in use and the destinations.
  // A capped mission's is CT's tree over the same anchors (T >= W: the
  // forest is the lightest tree with any root degree).
  const Length weight = landing_   ? landing_forest_.weight()
                        : capped() ? ct_.weight()
                                   : forest_.weight();
  const Length forest_bound = std::max(0.0, weight - slack);
  // A Held–Karp bound is kept only for the version it was computed on:
  // any later change (a removal, a move) could make it invalid.
  return tight_version_ == state_version_ ? std::max(forest_bound, tight_bound_) : forest_bound;
}

void Mission::set_tight_bound(std::uint64_t version, Length bound) {
  if (version < state_version_) return;  // the state changed since
  tight_bound_ = bound;
  tight_version_ = state_version_;
}

Length Mission::tighten_bound() {
  if (uav_order_.size() != 1) return lower_bound();
  const UavState& u = uav_by_id_.at(uav_order_[0]);
  std::vector<Point> pts;
  for (const auto& [id, d] : dest_by_id_)
    pts.push_back(d.dest.at);
  tight_bound_ = held_karp_path_bound(u.uav.pose.point(), pts, u.uav.home_pose().point(), cost());
  tight_version_ = state_version_;
  return lower_bound();
}

Problem Mission::problem() const {
  Problem p;
  for (const std::string& id : uav_order_)
    p.uavs.push_back(uav_by_id_.at(id).uav);
  std::vector<std::pair<VertexId, const Destination*>> ds;
  for (const auto& [id, d] : dest_by_id_)
    ds.emplace_back(d.vertex, &d.dest);
  std::sort(ds.begin(), ds.end());
  for (const auto& [v, d] : ds)
    p.destinations.push_back(*d);
  p.objective = objective_;
  p.max_uavs = max_uavs_;
  // A landing mission: the sites in use, one per UAV as solve's cf takes
  // them; each UAV's home is the site its route ends at now.
  for (const SiteState& s : sites_) {
    if (s.in_use) p.terminals.push_back(s.site);
  }
  return p;
}

}  // namespace uavroute
