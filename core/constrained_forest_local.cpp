// constrained_forest_local: one destination added or removed, the forest
// repaired where the change happened and certified against the pairs the
// change can have affected (docs/incremental.md, "The local certificate").
#include <algorithm>
#include <numeric>

#include "core/cf_internal.hpp"
#include "core/constrained_forest.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {

using detail::cf_find;

// The sources the local certificate may take (points below the new edge in
// either tree) before the change counts as not local.
constexpr std::size_t kMaxSources = 256;
// The nearest points an added destination may connect to.
constexpr std::size_t kHubCandidates = 8;
constexpr std::size_t kNoEdge = static_cast<std::size_t>(-1);
// Rounds of freeing old splits, and the most edges free at once.
constexpr std::size_t kFreeRounds = 6;
constexpr std::size_t kMaxFree = 16;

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
  std::vector<std::size_t> order(edges.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto less = [&](std::size_t x, std::size_t y) { return edge_less(edges[x], edges[y]); };
  const auto sorted_end = std::is_sorted_until(order.begin(), order.end(), less);
  std::sort(sorted_end, order.end(), less);
  std::inplace_merge(order.begin(), sorted_end, order.end(), less);
  ConstrainedForest f;
  f.scale = scale;
  for (std::size_t i : order) {
    f.edges.push_back(edges[i]);
    f.w1.push_back(w1[i]);
    f.weight += edges[i].w;
    f.units += cf_units(p.at(edges[i].u), p.at(edges[i].v), scale);
  }
  detail::cf_assign_terminals(p, f);
  return f;
}

// The vertices reached from `from` over the forest `edges` without passing
// through a vertex whose `label` is set, each labelled `mark` (a piece of a
// tree that lost a vertex: O(its size), from the CSR adjacency `start`,
// `item`).
std::vector<VertexId> piece_of(const std::vector<std::size_t>& start,
                               const std::vector<VertexId>& item, VertexId from,
                               std::vector<int>& label, int mark) {
  std::vector<VertexId> members{from};
  label[from] = mark;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const VertexId v = members[i];
    for (std::size_t t = start[v]; t < start[v + 1]; ++t) {
      const VertexId w = item[t];
      if (label[w] < 0) label[w] = mark, members.push_back(w);
    }
  }
  return members;
}

// Whether candidate pair (a, b) is lighter than `best` (ties by
// edge_less), skipping loops; best2 is best's squared length.
void consider_pair(const CfPoints& p, VertexId a, VertexId b, Point pa, Point pb, Edge& best,
                   double& best2) {
  const double d2 = squared_distance(pa, pb);
  if (best.u != kNoVertex && d2 > best2) return;
  if (detail::cf_loop(p, a, b)) return;
  const Edge e = make_edge(a, b, distance(pa, pb));
  if (best.u == kNoVertex || edge_less(e, best)) best = e, best2 = d2;
}

// The lightest pair with one end in `from` and the other in `to` (ties by
// edge_less): the edge that joins two pieces again. O(|from| · |to|).
Edge lightest_between(const CfPoints& p, const std::vector<VertexId>& from,
                      const std::vector<VertexId>& to) {
  Edge best{kNoVertex, kNoVertex, 0.0};
  double best2 = 0.0;
  for (VertexId a : from) {
    const Point pa = p.at(a);
    for (VertexId b : to)
      consider_pair(p, a, b, pa, p.at(b), best, best2);
  }
  return best;
}

// The lightest pair from `from` to a point with no label (of another
// tree): from each point outwards in x order (g.by_x), stopping on either
// side once the gap in x alone is longer than the best pair so far.
Edge lightest_to_rest(const CfPoints& p, const detail::CfLocalGeometry& g,
                      const std::vector<VertexId>& from, const std::vector<int>& label) {
  Edge best{kNoVertex, kNoVertex, 0.0};
  double best2 = 0.0;
  std::vector<std::size_t> rank(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Point pa = g.at[from[i]];
    const auto at = std::lower_bound(g.xs.begin(), g.xs.end(), pa.x);
    const auto mid = static_cast<std::size_t>(at - g.xs.begin());
    auto far = [&](std::size_t k) {
      const double dx = g.xs[k] - pa.x;
      return best.u != kNoVertex && dx * dx > best2;
    };
    for (std::size_t k = mid; k < g.xs.size() && !far(k); ++k) {
      const VertexId b = g.by_x[k];
      if (label[b] < 0) consider_pair(p, from[i], b, pa, g.at[b], best, best2);
    }
    for (std::size_t k = mid; k-- > 0 && !far(k);) {
      const VertexId b = g.by_x[k];
      if (label[b] < 0) consider_pair(p, from[i], b, pa, g.at[b], best, best2);
    }
  }
  return best;
}

// A removed vertex's tree in pieces (one per neighbour in `around`):
// Kruskal over the pieces' lightest pairs, each piece also offered its
// lightest pair to a point of another tree when it holds neither depot nor
// terminal; a join is taken when the group it makes holds at most one
// depot and one terminal and, if joined to another tree, neither. Returns
// the joins (one fewer than the pieces when it succeeds). O(the tree's
// size squared) besides the CSR adjacency, O(N).
std::vector<Edge> rejoin(const CfPoints& p, const detail::CfLocalGeometry& g,
                         const std::vector<Edge>& edges, const std::vector<VertexId>& around) {
  const std::size_t m = p.depots.size(), d = around.size(), outside = d;
  std::vector<std::size_t> start(p.size() + 1, 0);
  for (const Edge& e : edges)
    ++start[e.u + 1], ++start[e.v + 1];
  for (std::size_t v = 0; v < p.size(); ++v)
    start[v + 1] += start[v];
  std::vector<VertexId> item(2 * edges.size());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (const Edge& e : edges)
    item[fill[e.u]++] = e.v, item[fill[e.v]++] = e.u;
  std::vector<int> label(p.size(), -1);
  std::vector<std::vector<VertexId>> piece;
  std::vector<int> depots(d + 1, 0), terminals(d + 1, 0);
  for (std::size_t i = 0; i < d; ++i) {
    piece.push_back(piece_of(start, item, around[i], label, static_cast<int>(i)));
    for (VertexId v : piece[i]) {
      depots[i] += v < m ? 1 : 0;
      terminals[i] += (v >= m && v < 2 * m) ? 1 : 0;
    }
  }
  struct Join {
    Edge e;
    std::size_t a, b;
  };
  std::vector<Join> offers;
  for (std::size_t i = 0; i < d; ++i) {
    for (std::size_t j = i + 1; j < d; ++j)
      offers.push_back({lightest_between(p, piece[i], piece[j]), i, j});
    if (depots[i] == 0 && terminals[i] == 0)
      offers.push_back({lightest_to_rest(p, g, piece[i], label), i, outside});
  }
  std::sort(offers.begin(), offers.end(),
            [](const Join& x, const Join& y) { return edge_less(x.e, y.e); });
  std::vector<std::size_t> group(d + 1);
  std::iota(group.begin(), group.end(), std::size_t{0});
  std::vector<char> attached(d + 1, 0);
  attached[outside] = 1;
  std::vector<Edge> out;
  for (const Join& j : offers) {
    if (j.e.u == kNoVertex) continue;
    const std::size_t a = cf_find(group, j.a), b = cf_find(group, j.b);
    if (a == b || (attached[a] && attached[b])) continue;
    const int dep = depots[a] + depots[b], term = terminals[a] + terminals[b];
    if (dep > 1 || term > 1 || ((attached[a] || attached[b]) && dep + term > 0)) continue;
    group[a] = b;
    depots[b] = dep, terminals[b] = term, attached[b] = attached[a] || attached[b];
    out.push_back(j.e);
  }
  return out;
}

// x, hung from its nearest point (the last of `edges`), may be a better
// way between points of its tree: its nearest points `near` in turn, as
// Chin and Houck insert into a spanning tree — the edge to z joins when it
// is lighter than the heaviest edge on the tree path from x to z, which
// leaves (points of other trees are left to the full repair). Returns the
// indices of x's edges.
std::vector<std::size_t> hub_swaps(const CfPoints& p, VertexId x, const std::vector<Edge>& near,
                                   std::vector<Edge>& edges, std::vector<std::int64_t>& w1) {
  const std::size_t k = near.size();
  // The forest's adjacency (CSR); edges that leave are marked, and the few
  // that join are all at x (listed apart).
  std::vector<std::size_t> start(p.size() + 1, 0), item(2 * edges.size());
  for (const Edge& e : edges)
    ++start[e.u + 1], ++start[e.v + 1];
  for (std::size_t v = 0; v < p.size(); ++v)
    start[v + 1] += start[v];
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < edges.size(); ++i)
    item[fill[edges[i].u]++] = i, item[fill[edges[i].v]++] = i;
  std::vector<char> gone(edges.size(), 0);
  std::vector<std::size_t> joined;  // edges at x
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (edges[i].u == x || edges[i].v == x) joined.push_back(i);
  }
  auto for_each_at = [&](VertexId v, auto&& f) {
    for (std::size_t t = start[v]; t < start[v + 1]; ++t) {
      if (!gone[item[t]]) f(item[t]);
    }
    for (std::size_t id : joined) {
      if (edges[id].u == v || edges[id].v == v) f(id);
    }
  };
  std::vector<std::size_t> via(p.size(), kNoEdge);
  std::vector<std::uint32_t> seen(p.size(), 0);
  std::vector<VertexId> stack;
  for (std::size_t c = 1; c < k; ++c) {
    const VertexId z = near[c].u == x ? near[c].v : near[c].u;
    const auto round = static_cast<std::uint32_t>(c);
    stack.assign(1, x);
    seen[x] = round;
    while (!stack.empty() && seen[z] != round) {
      const VertexId v = stack.back();
      stack.pop_back();
      for_each_at(v, [&](std::size_t id) {
        const VertexId w = edges[id].u == v ? edges[id].v : edges[id].u;
        if (seen[w] != round) seen[w] = round, via[w] = id, stack.push_back(w);
      });
    }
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
  }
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

// The new edges' splits, and where the old splits beside them make a pair
// fail, those old edges' splits too (a few rounds, each freeing the edges
// that carried the failing pair's maxima). Each round is the exact local
// certificate of its own set of free edges.
bool certify(const CfPoints& p, const detail::CfLocalGeometry& g, const std::vector<Edge>& edges,
             std::vector<std::int64_t>& w1, std::vector<std::size_t> fresh, double scale,
             std::size_t& checked) {
  for (std::size_t round = 0; round < kFreeRounds; ++round) {
    std::vector<std::size_t> blame;
    if (detail::cf_split_new_edges(p, g, edges, w1, fresh, scale, kMaxSources, checked, &blame)) {
      return true;
    }
    std::size_t grew = 0;
    for (std::size_t id : blame) {
      if (std::find(fresh.begin(), fresh.end(), id) == fresh.end()) fresh.push_back(id), ++grew;
    }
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
                                          std::vector<std::int64_t> w1, double scale, CfStats& st) {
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
  const std::vector<std::size_t> at_x = hub_swaps(p, x, near, edges, w1);
  const detail::CfLocalGeometry geometry(p);
  if (!certify(p, geometry, edges, w1, at_x, scale, st.pairs_checked)) return std::nullopt;
  st.local = at_x.size() == 1 ? CfLocal::leaf_added : CfLocal::hub_added;
  return finish(p, std::move(edges), std::move(w1), scale);
}

}  // namespace

std::optional<ConstrainedForest> constrained_forest_local(const CfPoints& points,
                                                          const ConstrainedForest& before,
                                                          const std::vector<VertexId>& previous_of,
                                                          CfStats* stats) {
  detail::check_cf_points(points);
  CfStats local;
  CfStats& st = stats ? *stats : local;
  st = {};
  const double scale = cf_scale(points);
  if (scale != before.scale) return std::nullopt;  // every integer weight changes
  const auto change = one_destination(points, before, previous_of);
  if (!change) return std::nullopt;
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
  if (change->insert) return add_step(points, change->vertex, edges, w1, scale, st);
  if (around.size() == 1) {
    // A leaf removed: every remaining pair keeps its paths and splits.
    st.local = CfLocal::leaf_removed;
    return finish(points, std::move(edges), std::move(w1), scale);
  }
  // Its tree falls in pieces, joined again by their lightest pairs.
  const detail::CfLocalGeometry geometry(points);
  const std::vector<Edge> joins = rejoin(points, geometry, edges, around);
  if (joins.size() + 1 != around.size() || joins.size() > kMaxFree) return std::nullopt;
  std::vector<std::size_t> at_joins;
  for (const Edge& e : joins) {
    at_joins.push_back(edges.size());
    edges.push_back(e), w1.push_back(0);
  }
  if (!certify(points, geometry, edges, w1, at_joins, scale, st.pairs_checked)) {
    return std::nullopt;
  }
  st.local = CfLocal::reconnected;
  return finish(points, std::move(edges), std::move(w1), scale);
}

}  // namespace uavroute
