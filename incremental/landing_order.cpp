// CF's order for one tree of the forest (the fallback a change re-flies),
// walked on the tree's own points: what core's cf_routes walks for that
// depot, without an instance of the whole forest (docs/incremental.md,
// "A local change in O(what it touched)").
#include <algorithm>

#include "core/tour.hpp"
#include "incremental/landing.hpp"

namespace uavroute {

Route landing_order(const CfPoints& points, const ConstrainedForest& forest,
                    const ForestAdjacency& adjacency, std::size_t depot) {
  const std::size_t m = points.depots.size();
  // The tree's points numbered in their order (the depot, its terminal,
  // the destinations ascending), as cf_routes numbers an instance of one
  // depot: a monotone renumbering, so every comparison of two points and
  // every edge's order is the one cf_routes sees.
  std::vector<VertexId> at = landing_tree(adjacency, static_cast<VertexId>(depot));
  std::sort(at.begin(), at.end());
  const std::size_t n = at.size();
  // Instance vertex → tree vertex: a flat table, O(N) to fill with "none",
  // then O(1) per look-up (a binary search of `at` was O(log T)).
  std::vector<VertexId> local_of(points.size(), kNoVertex);
  for (std::size_t i = 0; i < n; ++i)
    local_of[at[i]] = static_cast<VertexId>(i);
  auto local = [&](VertexId v) { return local_of[v]; };
  // The tree's adjacency (neighbour, forest edge) in edge order.
  std::vector<std::size_t> start(n + 1, 0);
  std::vector<std::pair<VertexId, std::size_t>> item;
  item.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t t = adjacency.start[at[i]]; t < adjacency.start[at[i] + 1]; ++t)
      item.emplace_back(local(adjacency.item[t]), adjacency.edge[t]);
    start[i + 1] = item.size();
  }
  // As core's route_through_tree: parents from the depot (to find the
  // terminal and the path to it), the points in the order they are taken.
  std::vector<VertexId> parent(n, kNoVertex), members;
  std::vector<char> seen(n, 0), on_path(n, 0);  // on_path[v]: v's parent edge
  std::vector<VertexId> stack{0};
  seen[0] = 1;
  VertexId term = kNoVertex;
  while (!stack.empty()) {
    const VertexId v = stack.back();
    stack.pop_back();
    members.push_back(v);
    if (at[v] >= m && at[v] < 2 * m) term = v;
    for (std::size_t t = start[v]; t < start[v + 1]; ++t) {
      const VertexId w = item[t].first;
      if (seen[w]) continue;
      seen[w] = 1, parent[w] = v;
      stack.push_back(w);
    }
  }
  Route r;
  r.uav = depot;
  r.terminal = forest.terminal_of[depot];
  if (term == kNoVertex) return r;  // no constrained forest: nothing to walk
  for (VertexId v = term; v != 0; v = parent[v])
    on_path[v] = 1;
  // The tree doubled, less one copy of each edge on the depot–terminal
  // path: an Euler trail from the depot to the terminal, walked, shortcut.
  std::vector<Edge> trail;
  trail.reserve(2 * n);
  for (VertexId v : members) {
    for (std::size_t t = start[v]; t < start[v + 1]; ++t) {
      const auto [w, id] = item[t];
      if (v >= w) continue;
      const Edge& e = forest.edges[id];
      const Edge here{local(e.u), local(e.v), e.w};
      trail.push_back(here);
      const bool path = (on_path[w] && parent[w] == v) || (on_path[v] && parent[v] == w);
      if (!path) trail.push_back(here);
    }
  }
  for (VertexId v : euler_shortcut(n, trail, 0)) {
    if (at[v] >= 2 * m) r.sequence.push_back(at[v] - 2 * m);
  }
  return r;
}

}  // namespace uavroute
