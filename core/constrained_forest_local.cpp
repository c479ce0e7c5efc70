// constrained_forest_local: one destination added or removed, the forest
// repaired where the change happened and certified against the pairs the
// change can have affected (docs/incremental.md, "The local certificate").
#include <algorithm>
#include <exception>
#include <numeric>

#include "core/cf_internal.hpp"
#include "core/cf_local_trees.hpp"
#include "core/constrained_forest.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {

// The sources the local certificate may take (points below the new edge in
// either tree) before the change counts as not local.
constexpr std::size_t kMaxSources = 1024;
// The nearest points an added destination may connect to.
constexpr std::size_t kHubCandidates = 8;
constexpr std::size_t kNoEdge = static_cast<std::size_t>(-1);
// Rounds of freeing old splits, and the most edges free at once.
constexpr std::size_t kFreeRounds = 6;
constexpr std::size_t kMaxFree = 24;

struct Change {
  bool insert = false;
  VertexId vertex = kNoVertex;   // added (new numbering) or removed (old numbering)
  std::vector<VertexId> now_of;  // old vertex → new vertex (kNoVertex: removed)
};

// One destination added or removed, everything else where it was: the
// change, or nothing when it is another kind of change.
std::optional<Change> one_destination(const CfPoints& points, const ConstrainedForest& before,
                                      const std::vector<VertexId>& previous_of) {
  const std::size_t m = points.depots.size(), nv = points.size();
  if (before.terminal_of.size() != m || before.w1.size() != before.edges.size() ||
      previous_of.size() != nv) {
    return std::nullopt;
  }
  const std::size_t old_nv = before.edges.size() + m;
  Change c;
  c.now_of.assign(old_nv, kNoVertex);
  for (VertexId v = 0; v < 2 * m; ++v) {
    if (previous_of[v] != v) return std::nullopt;
    c.now_of[v] = v;
  }
  VertexId last = 2 * m;  // destinations keep their order
  std::size_t mapped = 0;
  for (VertexId v = 2 * m; v < nv; ++v) {
    const VertexId o = previous_of[v];
    if (o == kNoVertex) {
      if (c.vertex != kNoVertex) return std::nullopt;
      c.vertex = v;
      continue;
    }
    if (o < last || o >= old_nv || (mapped > 0 && o == last)) return std::nullopt;
    c.now_of[o] = v, last = o, ++mapped;
  }
  if (nv == old_nv + 1 && c.vertex != kNoVertex && mapped + 2 * m == old_nv) {
    c.insert = true;
    return c;
  }
  if (nv + 1 == old_nv && c.vertex == kNoVertex && mapped + 2 * m == nv) {
    for (VertexId o = 2 * m; o < old_nv; ++o) {
      if (c.now_of[o] == kNoVertex) c.vertex = o;
    }
    return c;
  }
  return std::nullopt;
}

// The forest of edges `edges` with splits `w1`, sorted, summed, with each
// depot's terminal. The previous edges come first, still in edge order
// (renumbering is monotone and keeps their lengths), the few new ones
// last: the sorted prefix is merged with the rest sorted, O(N + k log k).
ConstrainedForest finish(const CfPoints& p, std::vector<Edge> edges, std::vector<std::int64_t> w1,
                         double scale) {
  const std::size_t n = edges.size();
  const auto sorted_end = static_cast<std::size_t>(
      std::is_sorted_until(edges.begin(), edges.end(), edge_less) - edges.begin());
  std::vector<std::size_t> tail(n - sorted_end);
  std::iota(tail.begin(), tail.end(), sorted_end);
  const auto less = [&](std::size_t x, std::size_t y) { return edge_less(edges[x], edges[y]); };
  std::sort(tail.begin(), tail.end(), less);
  ConstrainedForest f;
  f.scale = scale;
  f.edges.reserve(n), f.w1.reserve(n);
  // A stable merge: on ties the sorted prefix's edge first.
  std::size_t i = 0, j = 0;
  while (i < sorted_end || j < tail.size()) {
    const bool from_tail = i == sorted_end || (j < tail.size() && less(tail[j], i));
    const std::size_t at = from_tail ? tail[j++] : i++;
    f.edges.push_back(edges[at]);
    f.w1.push_back(w1[at]);
    f.weight += edges[at].w;
    f.units += cf_units(p.at(edges[at].u), p.at(edges[at].v), scale);
  }
  detail::cf_assign_terminals(p, f);
  return f;
}

// x, hung from its nearest point (the last of `edges`), may be a better
// way between points of its tree: its nearest points `near` in turn, as
// Chin and Houck insert into a spanning tree — the edge to z joins when it
// is lighter than the heaviest edge on the tree path from x to z, which
// leaves (points of other trees are left to the full repair). x is new:
// its one edge is the last of `edges`. `tree`, when given, is each other
// point's tree (the kept index's): only x's tree then goes into the
// adjacency, the one part of the forest the swaps can reach. Returns the
// indices of x's edges.
std::vector<std::size_t> hub_swaps(const CfPoints& p, VertexId x, const std::vector<Edge>& near,
                                   std::vector<Edge>& edges, std::vector<std::int64_t>& w1,
                                   const std::vector<std::uint32_t>* tree) {
  const std::size_t k = near.size(), entry = edges.size();
  const VertexId parent = near.front().u == x ? near.front().v : near.front().u;
  const std::uint32_t own =
      tree != nullptr && parent < tree->size() ? (*tree)[parent] : CfLocalIndex::kNoTree;
  // The adjacency (CSR) of x's tree but x (of the whole forest without
  // `tree`); edges that leave are marked, and the few that join are all at
  // x (listed apart).
  std::vector<std::size_t> scope;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    if (own == CfLocalIndex::kNoTree || (*tree)[edges[i].u] == own) scope.push_back(i);
  }
  std::vector<std::size_t> start(p.size() + 1, 0), item(2 * scope.size());
  for (std::size_t i : scope)
    ++start[edges[i].u + 1], ++start[edges[i].v + 1];
  for (std::size_t v = 0; v < p.size(); ++v)
    start[v + 1] += start[v];
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i : scope)
    item[fill[edges[i].u]++] = i, item[fill[edges[i].v]++] = i;
  std::vector<char> gone(edges.size(), 0);
  std::vector<std::size_t> joined{edges.size() - 1};  // edges at x
  auto for_each_at = [&](VertexId v, auto&& f) {
    for (std::size_t t = start[v]; t < start[v + 1]; ++t) {
      if (!gone[item[t]]) f(item[t]);
    }
    for (std::size_t id : joined) {
      if (edges[id].u == v || edges[id].v == v) f(id);
    }
  };
  // x's tree rooted at x (each point's edge toward x), walked once and
  // again only after a swap: the path from x to a candidate is then read
  // by climbing (a tree has one path between two points).
  std::vector<std::size_t> via(p.size(), kNoEdge);
  std::vector<std::uint32_t> seen(p.size(), 0);
  std::vector<VertexId> stack;
  std::uint32_t round = 0;
  const auto root_at_x = [&] {
    ++round;
    stack.assign(1, x);
    seen[x] = round;
    while (!stack.empty()) {
      const VertexId v = stack.back();
      stack.pop_back();
      for_each_at(v, [&](std::size_t id) {
        const VertexId w = edges[id].u == v ? edges[id].v : edges[id].u;
        if (seen[w] != round) seen[w] = round, via[w] = id, stack.push_back(w);
      });
    }
  };
  root_at_x();
  for (std::size_t c = 1; c < k; ++c) {
    const VertexId z = near[c].u == x ? near[c].v : near[c].u;
    if (seen[z] != round) continue;  // another tree
    std::size_t heaviest = kNoEdge;
    for (VertexId v = z; v != x;) {
      const std::size_t id = via[v];
      if (heaviest == kNoEdge || edge_less(edges[heaviest], edges[id])) heaviest = id;
      v = edges[id].u == v ? edges[id].v : edges[id].u;
    }
    if (!edge_less(near[c], edges[heaviest])) continue;
    // The slot of the edge that leaves takes the one that joins.
    gone[heaviest] = 1;
    const auto was = std::find(joined.begin(), joined.end(), heaviest);
    if (was != joined.end()) joined.erase(was);
    edges.push_back(near[c]), w1.push_back(0), gone.push_back(0);
    joined.push_back(edges.size() - 1);
    root_at_x();
  }
  if (edges.size() == entry) return joined;  // no swap: x a leaf on its edge, every slot kept
  // The edges that left go; the slots of the others are renumbered.
  std::vector<Edge> kept;
  std::vector<std::int64_t> kept_w1;
  std::vector<std::size_t> at_x;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (gone[i]) continue;
    if (edges[i].u == x || edges[i].v == x) at_x.push_back(kept.size());
    kept.push_back(edges[i]), kept_w1.push_back(w1[i]);
  }
  edges = std::move(kept), w1 = std::move(kept_w1);
  return at_x;
}

// The new edges' splits, and where the old splits beside them stand in the
// way, those old edges' splits too (a few rounds, each freeing the edges
// that carried the maxima of a pair that failed whatever the new splits, or
// of the pairs whose bounds contradict each other). Each round is the exact
// local certificate of its own set of free edges.
bool certify(const CfPoints& p, const detail::CfLocalGeometry& g, const std::vector<Edge>& edges,
             std::vector<std::int64_t>& w1, std::vector<std::size_t> fresh, double scale,
             CfLocalIndex& index, std::uint32_t changed_tree, CfStats& st) {
  for (std::size_t round = 0; round < kFreeRounds; ++round) {
    std::vector<std::size_t> blame;
    bool infeasible = false;
    if (detail::cf_split_new_edges(p, g, edges, w1, fresh, scale, kMaxSources, st.pairs_checked,
                                   index, changed_tree, &blame, &infeasible)) {
      return true;
    }
    std::size_t grew = 0;
    for (std::size_t id : blame) {
      if (std::find(fresh.begin(), fresh.end(), id) == fresh.end()) fresh.push_back(id), ++grew;
    }
    st.freed += grew;
    if (infeasible) st.freed_by_cycle += grew;
    if (grew == 0 || fresh.size() > kMaxFree) return false;
  }
  return false;
}

// x added: hung from its nearest point, then joined to more of its nearest
// points of the same tree where that makes the tree lighter (hub_swaps; no
// swap leaves x a leaf — the one way every pair at x can be certified with
// x a leaf, its edge lying on both its paths — and a swap means the leaf
// was not even its tree's minimum).
std::optional<ConstrainedForest> add_step(const CfPoints& p, VertexId x, std::vector<Edge> edges,
                                          std::vector<std::int64_t> w1, double scale,
                                          CfLocalIndex& index, CfStats& st) {
  // x's nearest points by squared distance, then in edge order.
  std::vector<std::pair<double, VertexId>> by_d2;
  by_d2.reserve(p.size());
  const Point at = p.at(x);
  for (VertexId v = 0; v < p.size(); ++v) {
    if (v != x) by_d2.emplace_back(squared_distance(at, p.at(v)), v);
  }
  if (by_d2.empty()) return std::nullopt;
  const std::size_t k = std::min(kHubCandidates, by_d2.size());
  std::partial_sort(by_d2.begin(), by_d2.begin() + static_cast<std::ptrdiff_t>(k), by_d2.end());
  std::vector<Edge> near;
  for (std::size_t i = 0; i < k; ++i)
    near.push_back(make_edge(x, by_d2[i].second, distance(at, p.at(by_d2[i].second))));
  std::sort(near.begin(), near.end(), edge_less);
  edges.push_back(near.front()), w1.push_back(0);
  const std::vector<std::size_t> at_x =
      hub_swaps(p, x, near, edges, w1, index.valid ? &index.tree : nullptr);
  const detail::CfLocalGeometry geometry(p);
  if (!certify(p, geometry, edges, w1, at_x, scale, index, CfLocalIndex::kNoTree, st)) {
    return std::nullopt;
  }
  st.local = at_x.size() == 1 ? CfLocal::leaf_added : CfLocal::hub_added;
  return finish(p, std::move(edges), std::move(w1), scale);
}

}  // namespace

std::optional<ConstrainedForest> constrained_forest_local(const CfPoints& points,
                                                          const ConstrainedForest& before,
                                                          const std::vector<VertexId>& previous_of,
                                                          CfStats* stats) {
  CfLocalIndex index;  // none kept: every tree is indexed
  return constrained_forest_local(points, before, previous_of, index, stats);
}

std::optional<ConstrainedForest> constrained_forest_local(const CfPoints& points,
                                                          const ConstrainedForest& before,
                                                          const std::vector<VertexId>& previous_of,
                                                          CfLocalIndex& index, CfStats* stats) {
  detail::check_cf_points(points);
  CfStats local;
  CfStats& st = stats ? *stats : local;
  st = {};
  const bool kept = index.indexes(before, before.edges.size() + points.depots.size());
  index.valid = false;  // until the step has indexed its forest
  // Whatever throws midway (memory) leaves the index marked unusable.
  struct InvalidOnThrow {
    CfLocalIndex& index;
    int was = std::uncaught_exceptions();
    ~InvalidOnThrow() {
      if (std::uncaught_exceptions() > was) index.valid = false;
    }
  } guard{index};
  const double scale = cf_scale(points);
  if (scale != before.scale) return std::nullopt;  // every integer weight changes
  const auto change = one_destination(points, before, previous_of);
  if (!change) return std::nullopt;
  // The kept index in the new numbering; the tree the removed point was in
  // is indexed again with the trees of the new edges.
  std::uint32_t changed_tree = CfLocalIndex::kNoTree;
  if (kept) {
    if (!change->insert) changed_tree = index.tree[change->vertex];
    detail::cf_renumber_index(index, change->now_of, change->insert ? change->vertex : kNoVertex,
                              points.size());
    index.valid = true;  // renumbered: the untouched trees' entries hold
  }
  auto done = [&](std::optional<ConstrainedForest> f) {
    if (f && index.valid) {
      index.units = f->units;
      index.edges = f->edges.size();
    } else {
      index.valid = false;
    }
    return f;
  };
  // The previous edges in the new numbering, with their splits.
  std::vector<Edge> edges;
  std::vector<std::int64_t> w1;
  std::vector<VertexId> around;  // the removed vertex's neighbours (new numbering)
  for (std::size_t i = 0; i < before.edges.size(); ++i) {
    const Edge& e = before.edges[i];
    const VertexId a = change->now_of[e.u], b = change->now_of[e.v];
    if (a == kNoVertex || b == kNoVertex) {
      around.push_back(a == kNoVertex ? b : a);
      continue;
    }
    edges.push_back(Edge{a, b, e.w}), w1.push_back(before.w1[i]);
  }
  if (change->insert) return done(add_step(points, change->vertex, edges, w1, scale, index, st));
  if (around.size() == 1) {
    // A leaf removed: every remaining pair keeps its paths and splits; its
    // tree is indexed again without it.
    std::vector<char> in_tree(points.depots.size(), 0);
    if (changed_tree < in_tree.size()) in_tree[changed_tree] = 1;
    detail::CfTrees trees;
    detail::cf_index_trees(points, edges, w1, {}, scale, in_tree, !kept, index, trees);
    st.local = CfLocal::leaf_removed;
    return done(finish(points, std::move(edges), std::move(w1), scale));
  }
  // Its tree falls in pieces, joined again by their lightest pairs.
  const detail::CfLocalGeometry geometry(points);
  const std::vector<Edge> joins = detail::cf_rejoin(points, geometry, edges, around);
  if (joins.size() + 1 != around.size() || joins.size() > kMaxFree) return done(std::nullopt);
  std::vector<std::size_t> at_joins;
  for (const Edge& e : joins) {
    at_joins.push_back(edges.size());
    edges.push_back(e), w1.push_back(0);
  }
  if (!certify(points, geometry, edges, w1, at_joins, scale, index, changed_tree, st)) {
    return done(std::nullopt);
  }
  st.local = CfLocal::reconnected;
  return done(finish(points, std::move(edges), std::move(w1), scale));
}

}  // namespace uavroute
