// The local step's reconnection of a removed point's pieces
// (docs/incremental.md, "The local certificate"): Kruskal over the pieces'
// lightest pairs.
#include <algorithm>
#include <numeric>

#include "core/cf_internal.hpp"
#include "core/cf_local_trees.hpp"
#include "core/geometry.hpp"

namespace uavroute::detail {

namespace {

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
// tree): from each point outwards ring by ring of the grid (g), stopping
// once the rings left lie farther than the best pair so far.
Edge lightest_to_rest(const CfPoints& p, const CfLocalGeometry& g,
                      const std::vector<VertexId>& from, const std::vector<int>& label) {
  Edge best{kNoVertex, kNoVertex, 0.0};
  double best2 = 0.0;
  for (VertexId a : from) {
    const Point pa = g.at[a];
    g.each_by_rings(
        pa,
        [&](VertexId b) {
          if (label[b] < 0) consider_pair(p, a, b, pa, g.at[b], best, best2);
        },
        [&](double gap) { return best.u != kNoVertex && gap * gap > best2; });
  }
  return best;
}

}  // namespace

// A removed vertex's tree in pieces (one per neighbour in `around`):
// Kruskal over the pieces' lightest pairs, each piece also offered its
// lightest pair to a point of another tree when it holds neither depot nor
// terminal; a join is taken when the group it makes holds at most one
// depot and one terminal and, if joined to another tree, neither. Returns
// the joins (one fewer than the pieces when it succeeds). O(the tree's
// size squared) besides the CSR adjacency, O(N).
std::vector<Edge> cf_rejoin(const CfPoints& p, const CfLocalGeometry& g,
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

}  // namespace uavroute::detail
