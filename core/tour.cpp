#include "core/tour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/lemon_matching.hpp"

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
  std::vector<std::vector<std::pair<VertexId, std::size_t>>> adj(n);
  for (std::size_t id = 0; id < edges.size(); ++id) {
    adj[edges[id].u].emplace_back(edges[id].v, id);
    adj[edges[id].v].emplace_back(edges[id].u, id);
  }
  std::vector<char> used(edges.size(), 0);
  std::vector<std::size_t> cursor(n, 0);
  std::vector<VertexId> stack{start};
  std::vector<VertexId> circuit;
  while (!stack.empty()) {
    const VertexId v = stack.back();
    auto& c = cursor[v];
    while (c < adj[v].size() && used[adj[v][c].second])
      ++c;
    if (c == adj[v].size()) {
      circuit.push_back(v);
      stack.pop_back();
    } else {
      used[adj[v][c].second] = 1;
      stack.push_back(adj[v][c].first);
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

std::vector<Edge> min_perfect_matching(const std::vector<VertexId>& vertices, const CostFn& cost,
                                       const std::vector<Edge>& candidates) {
  const std::size_t k = vertices.size();
  if (k % 2 != 0) {
    throw Error(Errc::invalid_argument, "vertices", "a perfect matching needs an even count");
  }
  if (k == 0) return {};
  // LEMON maximises; weights are scaled to integers (exact arithmetic in the
  // blossom algorithm) as M − cost, so every perfect matching gains the same
  // k/2 · M and the maximum is the cheapest.
  auto solve = [&](const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                   std::vector<Edge>& out) {
    double max_cost = 0.0;
    std::vector<double> costs(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      costs[i] = cost(vertices[pairs[i].first], vertices[pairs[i].second]);
      max_cost = std::max(max_cost, costs[i]);
    }
    const double scale = max_cost > 0.0 ? 1e12 / max_cost : 1.0;
    std::vector<std::int64_t> weights(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      weights[i] = static_cast<std::int64_t>(std::llround((max_cost - costs[i]) * scale)) + 1;
    }
    std::vector<char> matched;
    if (!detail::lemon_max_weight_perfect_matching(k, pairs, weights, matched)) return false;
    out.clear();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (matched[i]) {
        out.push_back(make_edge(vertices[pairs[i].first], vertices[pairs[i].second], costs[i]));
      }
    }
    return true;
  };
  std::vector<Edge> out;
  if (!candidates.empty()) {
    // Map vertex ids to positions among `vertices`.
    std::vector<std::pair<VertexId, std::size_t>> pos(k);
    for (std::size_t i = 0; i < k; ++i)
      pos[i] = {vertices[i], i};
    std::sort(pos.begin(), pos.end());
    auto index_of = [&](VertexId v) {
      const auto it = std::lower_bound(pos.begin(), pos.end(), std::make_pair(v, std::size_t{0}));
      return it != pos.end() && it->first == v ? it->second : k;
    };
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (const Edge& e : candidates) {
      const std::size_t a = index_of(e.u);
      const std::size_t b = index_of(e.v);
      if (a < k && b < k && a != b) pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    if (solve(pairs, out)) return out;
  }
  // Fallback: the complete graph always has a perfect matching.
  std::vector<std::pair<std::size_t, std::size_t>> all;
  all.reserve(k * (k - 1) / 2);
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = a + 1; b < k; ++b)
      all.emplace_back(a, b);
  }
  solve(all, out);
  return out;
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
  const auto odd = odd_vertices(n, tree);
  // Candidates: Delaunay edges among the odd vertices, and each one's 10
  // nearest odd neighbours (a brute-force scan, O(k²) distances, no matrix).
  std::vector<Point> odd_points(odd.size());
  for (std::size_t i = 0; i < odd.size(); ++i)
    odd_points[i] = points[odd[i]];
  std::vector<Edge> candidates;
  for (const Edge& e : delaunay_edges(odd_points)) {
    candidates.push_back(make_edge(odd[e.u], odd[e.v], e.w));
  }
  constexpr std::size_t kNeighbours = 10;
  std::vector<std::pair<double, std::size_t>> near;
  for (std::size_t i = 0; i < odd.size(); ++i) {
    near.clear();
    for (std::size_t j = 0; j < odd.size(); ++j) {
      if (j != i) near.emplace_back(squared_distance(odd_points[i], odd_points[j]), j);
    }
    const std::size_t keep = std::min(kNeighbours, near.size());
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end());
    for (std::size_t t = 0; t < keep; ++t) {
      candidates.push_back(make_edge(odd[i], odd[near[t].second], std::sqrt(near[t].first)));
    }
  }
  const CostFn cost = [&](VertexId a, VertexId b) { return distance(points[a], points[b]); };
  const auto matching = min_perfect_matching(odd, cost, candidates);
  return christofides_from(n, std::move(tree), matching, start);
}

}  // namespace uavroute
