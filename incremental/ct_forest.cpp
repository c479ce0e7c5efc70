#include "incremental/ct_forest.hpp"

#include <algorithm>
#include <limits>

#include "core/degree_constrained_mst.hpp"
#include "core/geometry.hpp"
#include "core/gmtsp.hpp"

namespace uavroute {

namespace {

constexpr std::uint32_t kNone = static_cast<std::uint32_t>(-1);

}  // namespace

void CtForest::add(VertexId key, Point p) {
  // The first destination is the anchor: the forest's one UAV.
  const bool first = vertex_of_.empty();
  const VertexId v = mst_.insert(p, first);
  if (first) anchor_ = v;
  if (key_of_.size() <= v) key_of_.resize(v + 1, kNoVertex);
  key_of_[v] = key;
  vertex_of_.emplace(key, v);
  tree_dirty_ = true;
}

CtForest CtForest::build(const std::vector<std::pair<VertexId, Point>>& destinations) {
  // Ids 1..n in key order with the first as the anchor: what n add()s in
  // key order into an empty forest number them (IncrementalForest::build
  // gives the tree of that history, ties broken by the same ids).
  CtForest ct;
  std::vector<IncrementalForest::VertexSpec> specs;
  specs.reserve(destinations.size());
  ct.key_of_.assign(destinations.size() + 1, kNoVertex);
  VertexId id = 1;
  for (const auto& [key, p] : destinations) {
    specs.push_back({id, p, id == 1});
    ct.key_of_[id] = key;
    ct.vertex_of_.emplace_hint(ct.vertex_of_.end(), key, id);
    ++id;
  }
  if (!destinations.empty()) ct.anchor_ = 1;
  ct.mst_ = IncrementalForest::build(specs);
  return ct;
}

void CtForest::replace_anchor() {
  // Another destination stands as the UAV: a UAV vertex at its point comes
  // first (a forest never holds destinations without a UAV), then the old
  // anchor and the destination's own vertex go.
  const auto next = std::find_if(vertex_of_.begin(), vertex_of_.end(),
                                 [&](const auto& e) { return e.second != anchor_; });
  const VertexId old_vertex = next->second;
  const VertexId fresh = mst_.insert(mst_.position(old_vertex), true);
  mst_.remove(anchor_);
  mst_.remove(old_vertex);
  if (key_of_.size() <= fresh) key_of_.resize(fresh + 1, kNoVertex);
  key_of_[fresh] = next->first;
  next->second = fresh;
  anchor_ = fresh;
}

void CtForest::remove(VertexId key) {
  tree_dirty_ = true;
  const auto it = vertex_of_.find(key);
  const VertexId v = it->second;
  if (v == anchor_ && vertex_of_.size() > 1) {
    replace_anchor();  // removes v from the forest too
    vertex_of_.erase(key);
    compact_if_sparse();
    return;
  }
  mst_.remove(v);
  vertex_of_.erase(it);
  if (vertex_of_.empty()) anchor_ = kNoVertex;
  compact_if_sparse();
}

void CtForest::compact_if_sparse() {
  // Vertex ids are never reused: rebuild over ids 1..n when the slots have
  // grown to twice what is live (amortised O(log n) a change), as the
  // mission's forest does.
  const std::size_t live = vertex_of_.size();
  if (mst_.slot_count() <= 2 * live + 1024) return;
  std::vector<IncrementalForest::VertexSpec> specs;
  std::vector<VertexId> keys(live + 1, kNoVertex);
  VertexId id = 1;
  const VertexId old_anchor = anchor_;
  for (auto& [key, v] : vertex_of_) {
    specs.push_back({id, mst_.position(v), v == old_anchor});
    if (v == old_anchor) anchor_ = id;
    keys[id] = key;
    v = id++;
  }
  mst_ = IncrementalForest::build(specs);
  key_of_ = std::move(keys);
}

void CtForest::rekey(const std::function<VertexId(VertexId)>& fresh) {
  std::map<VertexId, VertexId> again;
  for (const auto& [key, v] : vertex_of_) {
    again.emplace_hint(again.end(), fresh(key), v);
    key_of_[v] = fresh(key);
  }
  vertex_of_ = std::move(again);
  for (VertexId& k : keys_)
    k = fresh(k);  // the order is kept: the dense indices stay valid
  for (auto& order : orders_) {
    for (VertexId& k : order)
      k = fresh(k);
  }
}

void CtForest::update(const std::vector<Point>& uavs, std::size_t max_uavs) {
  ++stats_.updates;
  if (!tree_dirty_ && max_uavs == cap_ && uavs == uavs_) {
    ++stats_.skipped;  // the same tree over the same root costs
    return;
  }
  if (tree_dirty_) {
    read_tree();
    all_root_costs(uavs);
    ++stats_.tree_reads;
  } else if (uavs.size() == uavs_.size()) {
    moved_root_costs(uavs);  // max_uavs alone may have changed: then none moved
    ++stats_.moved_costs;
  } else {
    all_root_costs(uavs);  // a UAV came or went: every index shifts
    ++stats_.fleet_costs;
  }
  try {
    solve(uavs.size(), max_uavs);
  } catch (...) {
    tree_dirty_ = true;  // nothing cached: the next update starts afresh
    throw;
  }
  tree_dirty_ = false;
  uavs_ = uavs;
  cap_ = max_uavs;
}

void CtForest::read_tree() {
  // Dense indices in key order; the forest's edges among them.
  const std::size_t n = vertex_of_.size();
  std::vector<std::uint32_t> index(mst_.slot_count(), kNone);
  keys_.clear();
  points_.clear();
  keys_.reserve(n);
  points_.reserve(n);
  for (const auto& [key, v] : vertex_of_) {
    index[v] = static_cast<std::uint32_t>(keys_.size());
    keys_.push_back(key);
    points_.push_back(mst_.position(v));
  }
  edges_.clear();
  edges_.reserve(n == 0 ? 0 : n - 1);
  for (const auto& [key, v] : vertex_of_) {
    for (VertexId w : mst_.neighbours(v)) {
      if (w == IncrementalForest::kRoot || index[w] < index[v]) continue;
      edges_.push_back(
          make_edge(index[v], index[w], distance(points_[index[v]], points_[index[w]])));
    }
  }
}

void CtForest::all_root_costs(const std::vector<Point>& uavs) {
  // Each destination's root edge: to its nearest UAV (the first on ties,
  // as solve_ct).
  const std::size_t n = points_.size();
  root_cost_.assign(n, std::numeric_limits<Length>::infinity());
  root_uav_.assign(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t u = 0; u < uavs.size(); ++u) {
      const Length c = distance(uavs[u], points_[v]);
      if (c < root_cost_[v]) root_cost_[v] = c, root_uav_[v] = static_cast<std::uint32_t>(u);
    }
  }
}

void CtForest::moved_root_costs(const std::vector<Point>& uavs) {
  // The same UAVs, some of them re-anchored. A destination whose nearest
  // UAV moved looks at all of them again; any other keeps its nearest
  // unless a moved one is now nearer (or as near and first).
  std::vector<std::uint32_t> moved;
  std::vector<char> is_moved(uavs.size(), 0);
  for (std::size_t u = 0; u < uavs.size(); ++u) {
    if (!(uavs[u] == uavs_[u])) moved.push_back(static_cast<std::uint32_t>(u)), is_moved[u] = 1;
  }
  if (moved.empty()) return;
  for (std::size_t v = 0; v < points_.size(); ++v) {
    if (is_moved[root_uav_[v]]) {
      root_cost_[v] = std::numeric_limits<Length>::infinity();
      for (std::size_t u = 0; u < uavs.size(); ++u) {
        const Length c = distance(uavs[u], points_[v]);
        if (c < root_cost_[v]) root_cost_[v] = c, root_uav_[v] = static_cast<std::uint32_t>(u);
      }
      continue;
    }
    for (std::uint32_t u : moved) {
      const Length c = distance(uavs[u], points_[v]);
      if (c < root_cost_[v] || (c == root_cost_[v] && u < root_uav_[v])) {
        root_cost_[v] = c, root_uav_[v] = u;
      }
    }
  }
}

void CtForest::solve(std::size_t uav_count, std::size_t max_uavs) {
  const std::size_t n = keys_.size();
  orders_.assign(uav_count, {});
  weight_ = 0.0;
  if (n == 0 || uav_count == 0) return;
  const RootDegreeTree tree =
      min_spanning_tree_root_degree(n, edges_, root_cost_, max_uavs, "max_uavs");
  weight_ = tree.weight;
  // Each root child's subtree, in preorder with children by key, goes to
  // the UAV of its root edge.
  std::vector<std::vector<std::uint32_t>> adj(n);
  for (const Edge& e : tree.edges) {
    adj[e.u].push_back(static_cast<std::uint32_t>(e.v));
    adj[e.v].push_back(static_cast<std::uint32_t>(e.u));
  }
  for (auto& a : adj)
    std::sort(a.begin(), a.end(), std::greater<>());           // smallest popped first
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack;  // (vertex, from)
  for (VertexId c : tree.root_children) {
    std::vector<VertexId>& order = orders_[root_uav_[c]];
    stack.emplace_back(static_cast<std::uint32_t>(c), kNone);
    while (!stack.empty()) {
      const auto [v, from] = stack.back();
      stack.pop_back();
      order.push_back(keys_[v]);
      for (std::uint32_t w : adj[v]) {
        if (w != from) stack.emplace_back(w, v);
      }
    }
  }
}

Length CtForest::rebuilt_weight(const std::vector<Point>& uavs, std::size_t max_uavs) const {
  if (vertex_of_.empty() || uavs.empty()) return 0.0;
  Problem p;
  for (std::size_t u = 0; u < uavs.size(); ++u) {
    Uav a;
    a.id = "u" + std::to_string(u);
    a.pose = {uavs[u].x, uavs[u].y, 0.0};
    p.uavs.push_back(std::move(a));
  }
  for (const auto& [key, v] : vertex_of_) {
    Destination d;
    d.id = "d" + std::to_string(key);
    d.at = mst_.position(v);
    p.destinations.push_back(std::move(d));
  }
  p.max_uavs = max_uavs;
  return solve_ct(p).lower_bound;
}

}  // namespace uavroute
