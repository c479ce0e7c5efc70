// Minimum spanning trees.
//
// Two algorithms that return the same tree:
//  - prim_mst: dense Prim over a cost callback, O(n²) time and O(n) memory;
//    the costs are computed on the fly, so no n×n matrix ever exists. It
//    serves Euclidean points, Dubins costs and tests' hand-made graphs.
//  - euclidean_mst: O(n log n) for points in the plane. The Euclidean MST is
//    a subgraph of the Delaunay triangulation (CGAL), so Kruskal runs on its
//    O(n) edges only.
// Ties are broken by a fixed total order on edges — (weight, smaller end,
// larger end) — under which the MST is unique: both algorithms then return
// the same edge set, not merely the same weight.
//
// Degenerate cases: n = 0 or 1 gives no edges; duplicate points are joined
// by zero-weight edges; collinear points (a degenerate triangulation) work.
// A cost callback must be symmetric and finite.
//
// Usage:
//   auto tree = euclidean_mst(points);             // tree.edges, tree.weight
//   auto same = prim_mst(points.size(), [&](VertexId i, VertexId j) {
//     return distance(points[i], points[j]); });
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/types.hpp"

namespace uavroute {

struct Edge {
  VertexId u;  // the smaller end
  VertexId v;  // the larger end
  Length w;
  friend bool operator==(const Edge&, const Edge&) = default;
};

/// The fixed total order on edges used to break ties.
inline bool edge_less(const Edge& a, const Edge& b) {
  if (a.w != b.w) return a.w < b.w;
  if (a.u != b.u) return a.u < b.u;
  return a.v < b.v;
}

/// An edge with its ends ordered (u < v).
inline Edge make_edge(VertexId a, VertexId b, Length w) {
  return a < b ? Edge{a, b, w} : Edge{b, a, w};
}

struct SpanningTree {
  std::vector<Edge> edges;  // sorted by edge_less
  Length weight = 0.0;
};

using CostFn = std::function<Length(VertexId, VertexId)>;

/// Sorts the edges by edge_less and sums their weights.
SpanningTree make_tree(std::vector<Edge> edges);

/// Dense Prim. `cost(i, j)` is any callable; it is a template so that the
/// n²/2 cost evaluations are inlined rather than called through a pointer.
template <typename Cost>
SpanningTree prim_mst(std::size_t n, Cost&& cost) {
  if (n <= 1) return {};
  std::vector<Edge> out;
  out.reserve(n - 1);
  // open[k] is a vertex still outside the tree and key[k] the lightest known
  // edge from the tree to it (in edge_less order). Joined vertices are
  // swapped out of both, so the scan touches only what is left, in order.
  std::vector<VertexId> open(n - 1);
  std::vector<Edge> key(n - 1);
  for (VertexId v = 1; v < n; ++v) {
    open[v - 1] = v;
    key[v - 1] = Edge{kNoVertex, kNoVertex, std::numeric_limits<Length>::infinity()};
  }
  VertexId current = 0;
  while (!open.empty()) {
    std::size_t next = 0;
    for (std::size_t k = 0; k < open.size(); ++k) {
      const VertexId v = open[k];
      const Length w = cost(current, v);
      if (w != w) throw Error(Errc::invalid_argument, "cost", "the cost callback returned NaN");
      // Weights decide almost always; the ends break exact ties.
      if (w < key[k].w || (w == key[k].w && edge_less(make_edge(current, v, w), key[k]))) {
        key[k] = make_edge(current, v, w);
      }
      if (key[k].w < key[next].w || (key[k].w == key[next].w && edge_less(key[k], key[next]))) {
        next = k;
      }
    }
    out.push_back(key[next]);
    current = open[next];
    open[next] = open.back();
    key[next] = key.back();
    open.pop_back();
    key.pop_back();
  }
  return make_tree(std::move(out));
}

SpanningTree euclidean_mst(const std::vector<Point>& points);

/// The edges of the Delaunay triangulation of `points` (duplicates joined by
/// zero-length edges to their first copy), with Euclidean weights.
std::vector<Edge> delaunay_edges(const std::vector<Point>& points);

/// Kruskal over a given edge list: the minimum spanning forest of that
/// graph on n vertices. O(m log m).
SpanningTree kruskal_mst(std::size_t n, std::vector<Edge> edges);

}  // namespace uavroute
