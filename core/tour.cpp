#include "core/tour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

Length tour_length(const Tour& tour, const CostFn& cost) {
  Length total = 0.0;
  for (std::size_t i = 0; i + 1 < tour.size(); ++i)
    total += cost(tour[i], tour[i + 1]);
  if (tour.size() > 1) total += cost(tour.back(), tour.front());
  return total;
}

namespace {

void check_start(std::size_t n, VertexId start) {
  if (n > 0 && start >= n) {
    throw Error(Errc::invalid_argument, "start", "is not a vertex of the graph");
  }
}

std::vector<std::vector<VertexId>> adjacency(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<std::vector<VertexId>> adj(n);
  for (const Edge& e : edges) {
    adj[e.u].push_back(e.v);
    adj[e.v].push_back(e.u);
  }
  for (auto& a : adj)
    std::sort(a.begin(), a.end());
  return adj;
}

}  // namespace

Tour tree_preorder(std::size_t n, const std::vector<Edge>& edges, VertexId root) {
  if (n == 0) return {};
  const auto adj = adjacency(n, edges);
  Tour order;
  order.reserve(n);
  std::vector<char> seen(n, 0);
  // An explicit stack: trees from real missions are deep chains.
  std::vector<std::pair<VertexId, std::size_t>> stack{{root, 0}};
  seen[root] = 1;
  order.push_back(root);
  while (!stack.empty()) {
    auto& [v, next] = stack.back();
    if (next == adj[v].size()) {
      stack.pop_back();
      continue;
    }
    const VertexId w = adj[v][next++];
    if (seen[w]) continue;
    seen[w] = 1;
    order.push_back(w);
    stack.emplace_back(w, 0);
  }
  return order;
}

Tour euler_shortcut(std::size_t n, const std::vector<Edge>& edges, VertexId start) {
  if (n == 0) return {};
  // Hierholzer's algorithm over edge ids, so parallel edges stay distinct.
  // The adjacency is flat (CSR), each vertex's list in edge order (u's
  // side before v's for each edge, as pushing to per-vertex lists gives).
  std::vector<std::size_t> begin(n + 1, 0);
  for (const Edge& e : edges)
    ++begin[e.u + 1], ++begin[e.v + 1];
  for (std::size_t v = 0; v < n; ++v)
    begin[v + 1] += begin[v];
  std::vector<std::pair<VertexId, std::size_t>> adj(2 * edges.size());
  std::vector<std::size_t> cursor(begin.begin(), begin.end() - 1);
  for (std::size_t id = 0; id < edges.size(); ++id) {
    adj[cursor[edges[id].u]++] = {edges[id].v, id};
    adj[cursor[edges[id].v]++] = {edges[id].u, id};
  }
  std::copy(begin.begin(), begin.end() - 1, cursor.begin());
  std::vector<char> used(edges.size(), 0);
  std::vector<VertexId> stack{start};
  std::vector<VertexId> circuit;
  circuit.reserve(edges.size() + 1);
  while (!stack.empty()) {
    const VertexId v = stack.back();
    std::size_t& c = cursor[v];
    while (c < begin[v + 1] && used[adj[c].second])
      ++c;
    if (c == begin[v + 1]) {
      circuit.push_back(v);
      stack.pop_back();
    } else {
      used[adj[c].second] = 1;
      stack.push_back(adj[c].first);
    }
  }
  std::reverse(circuit.begin(), circuit.end());
  Tour tour;
  std::vector<char> seen(n, 0);
  for (VertexId v : circuit) {
    if (!seen[v]) {
      seen[v] = 1;
      tour.push_back(v);
    }
  }
  return tour;
}

Tour double_tree_tour(std::size_t n, const CostFn& cost, VertexId start) {
  check_start(n, start);
  return tree_preorder(n, prim_mst(n, cost).edges, start);
}

Tour double_tree_tour(const std::vector<Point>& points, VertexId start) {
  check_start(points.size(), start);
  return tree_preorder(points.size(), euclidean_mst(points).edges, start);
}

namespace {

std::vector<VertexId> odd_vertices(std::size_t n, const std::vector<Edge>& tree) {
  std::vector<int> degree(n, 0);
  for (const Edge& e : tree) {
    ++degree[e.u];
    ++degree[e.v];
  }
  std::vector<VertexId> odd;
  for (VertexId v = 0; v < n; ++v) {
    if (degree[v] % 2 != 0) odd.push_back(v);
  }
  return odd;
}

Tour christofides_from(std::size_t n, std::vector<Edge> tree, const std::vector<Edge>& matching,
                       VertexId start) {
  tree.insert(tree.end(), matching.begin(), matching.end());
  return euler_shortcut(n, tree, start);
}

}  // namespace

Tour christofides_tour(std::size_t n, const CostFn& cost, VertexId start) {
  check_start(n, start);
  if (n <= 2) return double_tree_tour(n, cost, start);
  auto tree = prim_mst(n, cost).edges;
  const auto matching = min_perfect_matching(odd_vertices(n, tree), cost);
  return christofides_from(n, std::move(tree), matching, start);
}

Tour christofides_tour(const std::vector<Point>& points, VertexId start) {
  const std::size_t n = points.size();
  check_start(n, start);
  if (n <= 2) return double_tree_tour(points, start);
  auto tree = euclidean_mst(points).edges;
  const auto matching = min_perfect_matching_points(points, odd_vertices(n, tree));
  return christofides_from(n, std::move(tree), matching, start);
}

Tour christofides_tour_sparse(const std::vector<Point>& points, VertexId start) {
  const std::size_t n = points.size();
  check_start(n, start);
  if (n <= 2) return double_tree_tour(points, start);
  auto tree = euclidean_mst(points).edges;
  const auto odd = odd_vertices(n, tree);
  const CostFn cost = [&](VertexId a, VertexId b) { return distance(points[a], points[b]); };
  const auto matching = min_perfect_matching(odd, cost, matching_candidates(points, odd));
  return christofides_from(n, std::move(tree), matching, start);
}

}  // namespace uavroute
