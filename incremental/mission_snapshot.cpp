// Snapshots, restores and compaction: the certificate rebuilt from plain
// values, with vertex ids renumbered in order.
#include <algorithm>

#include "incremental/mission.hpp"

namespace uavroute {

namespace {

// Vertex ids compacted in their order: every tie-break (edge_less compares
// ids) and every child order (preorders visit children by id) stays as it
// was, and later vertices still get larger ids than all of these.
class Renumbering {
 public:
  explicit Renumbering(std::vector<VertexId> live) : old_(std::move(live)) {
    std::sort(old_.begin(), old_.end());
  }
  VertexId operator()(VertexId v) const {
    if (v == kNoVertex) return v;
    return static_cast<VertexId>(std::lower_bound(old_.begin(), old_.end(), v) - old_.begin()) + 1;
  }
  std::size_t size() const { return old_.size(); }

 private:
  std::vector<VertexId> old_;
};

}  // namespace

MissionSnapshot Mission::snapshot() const {
  MissionSnapshot s;
  s.version = version_;
  s.objective = objective_;
  s.origin = origin_;
  for (const std::string& id : uav_order_) {
    const UavState& u = uav_by_id_.at(id);
    s.uavs.push_back({u.uav, u.vertex, u.anchor});
  }
  for (const auto& [id, d] : dest_by_id_)
    s.destinations.push_back({d.dest, d.vertex});
  std::sort(s.destinations.begin(), s.destinations.end(),
            [](const auto& a, const auto& b) { return a.vertex < b.vertex; });
  s.landing = landing_;
  for (const SiteState& t : sites_)
    s.terminals.push_back({t.site, t.in_use});
  s.max_uavs = max_uavs_;
  return s;
}

Mission Mission::restore(const MissionSnapshot& s, Options options) {
  std::vector<VertexId> live;
  for (const auto& u : s.uavs)
    live.push_back(u.vertex);
  for (const auto& d : s.destinations)
    live.push_back(d.vertex);
  const Renumbering fresh(std::move(live));
  std::vector<IncrementalForest::VertexSpec> specs;
  for (const auto& u : s.uavs)
    specs.push_back({fresh(u.vertex), u.anchor, true});
  for (const auto& d : s.destinations)
    specs.push_back({fresh(d.vertex), d.destination.at, false});
  Mission m(options);
  m.objective_ = s.objective;
  m.forest_ = IncrementalForest::build(specs);
  m.landing_ = s.landing;
  for (const auto& t : s.terminals)
    m.sites_.push_back({t.terminal, m.next_site_serial_++, t.in_use});
  for (const auto& d : s.destinations) {
    const VertexId v = fresh(d.vertex);
    m.name_vertex(v, d.destination.id);
    m.dest_by_id_.emplace(d.destination.id, DestState{d.destination, v});
  }
  m.max_uavs_ = s.max_uavs;
  if (m.capped()) {  // CT's tree over the destinations' MST, built afresh at once
    std::vector<std::pair<VertexId, Point>> keyed;
    keyed.reserve(s.destinations.size());
    for (const auto& d : s.destinations)
      keyed.emplace_back(fresh(d.vertex), d.destination.at);
    std::sort(keyed.begin(), keyed.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    m.ct_ = CtForest::build(keyed);
  }
  for (const auto& e : s.uavs) {
    const VertexId v = fresh(e.vertex);
    m.name_vertex(v, e.uav.id);
    const auto slot = static_cast<std::uint32_t>(m.uav_of_slot_.size());
    m.uav_of_slot_.push_back(e.uav.id);
    UavState state{e.uav, v, e.anchor, slot, {}, {}, {}};
    if (!state.uav.home) state.uav.home = e.uav.pose;
    m.track_range(Uav{}, e.uav);
    m.uav_by_id_.emplace(e.uav.id, std::move(state));
    m.uav_order_.push_back(e.uav.id);
  }
  if (m.landing_) {
    std::vector<std::string> changed;
    m.landing_refresh(changed);  // the constrained forest solved afresh, CF's routes
  }
  if (m.capped()) m.ct_refresh();  // CT's tree and routes
  for (const std::string& id : m.uav_order_) {
    UavState& u = m.uav_by_id_.at(id);
    if (!m.landing_ && !m.capped()) refresh_mva_route(u.mva, m.forest_, u.vertex, u.uav);
    m.plan_set(u, PlanRoute{u.mva.sequence, u.mva.legs, u.mva.length});
  }
  // MVA's routes know neither ranges nor makespan: a constrained mission's
  // plan starts again by insertion (MVA's routes come back when they keep
  // every range and are better).
  if (m.objective_ != ObjectiveKind::total || m.ranged()) {
    m.plan_rebuild();
    std::vector<std::string> changed;
    m.plan_within_mva(changed);
  }
  m.version_ = s.version;
  m.state_version_ = s.version;
  m.origin_ = s.origin;
  return m;
}

void Mission::rebuild_from_scratch() {
  const std::uint64_t version = version_, state = state_version_, epoch = epoch_;
  *this = restore(snapshot(), options_);
  version_ = version;
  state_version_ = state;
  epoch_ = epoch + 1;
}

void Mission::compact_if_sparse() {
  // Vertex ids are never reused (a UAV that moves far is a new vertex), so
  // the forest's slots would grow with the mission's history; renumbering
  // keeps memory proportional to what is live. Amortised O(log n) a change.
  const std::size_t live = uav_by_id_.size() + dest_by_id_.size();
  if (forest_.slot_count() <= 2 * live + 1024) return;
  std::vector<VertexId> ids;
  for (const auto& [id, u] : uav_by_id_)
    ids.push_back(u.vertex);
  for (const auto& [id, d] : dest_by_id_)
    ids.push_back(d.vertex);
  const Renumbering fresh(ids);
  landing_kept_ = false;  // the next refresh rebuilds it in the new numbering
  ++compactions_;         // plans made for the old numbering apply no more
  std::vector<IncrementalForest::VertexSpec> specs;
  std::vector<std::string> names(fresh.size() + 1);
  for (auto& [id, u] : uav_by_id_) {
    u.vertex = fresh(u.vertex);
    specs.push_back({u.vertex, u.anchor, true});
    names[u.vertex] = id;
  }
  std::vector<std::uint32_t> owners(fresh.size() + 1, kNoSlot);
  for (auto& [id, d] : dest_by_id_) {
    const VertexId nv = fresh(d.vertex);  // 1..live: d.vertex is live
    if (nv < owners.size()) owners[nv] = plan_owner_[d.vertex];
    d.vertex = nv;
    specs.push_back({d.vertex, d.dest.at, false});
    names[d.vertex] = id;
  }
  forest_ = IncrementalForest::build(specs);
  auto remap = [&](std::vector<VertexId>& stops, std::vector<Leg>& legs) {
    for (VertexId& v : stops)
      v = fresh(v);
    for (Leg& l : legs)
      l.to = fresh(l.to);
  };
  for (auto& [id, u] : uav_by_id_) {
    remap(u.mva.sequence, u.mva.legs);
    remap(u.plan.stops, u.plan.legs);
  }
  std::set<VertexId> unassigned;
  for (VertexId v : unassigned_)
    unassigned.insert(fresh(v));
  unassigned_ = std::move(unassigned);
  landing_forest_.rekey([&](VertexId v) { return fresh(v); });  // the same instance, new keys
  if (capped()) ct_.rekey([&](VertexId v) { return fresh(v); });
  id_of_vertex_ = std::move(names);
  plan_owner_ = std::move(owners);
}

}  // namespace uavroute
