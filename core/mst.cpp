#include "core/mst.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

namespace uavroute {

namespace {

// Union-find with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), VertexId{0});
  }
  VertexId find(VertexId x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  bool unite(VertexId a, VertexId b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return true;
  }

 private:
  std::vector<VertexId> parent_;
  std::vector<std::size_t> size_;
};

}  // namespace

SpanningTree make_tree(std::vector<Edge> edges) {
  std::sort(edges.begin(), edges.end(), edge_less);
  SpanningTree t;
  for (const Edge& e : edges)
    t.weight += e.w;
  t.edges = std::move(edges);
  return t;
}

SpanningTree kruskal_mst(std::size_t n, std::vector<Edge> edges) {
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Edge& e = edges[k];
    if (e.u >= n || e.v >= n) {
      throw Error(Errc::invalid_argument, "edges[" + std::to_string(k) + "]",
                  "names a vertex outside 0.." + std::to_string(n == 0 ? 0 : n - 1));
    }
    if (e.w != e.w)
      throw Error(Errc::invalid_argument, "edges[" + std::to_string(k) + "].w", "is NaN");
  }
  std::sort(edges.begin(), edges.end(), edge_less);
  DisjointSets sets(n);
  std::vector<Edge> out;
  for (const Edge& e : edges) {
    // Adding this edge cannot make a cycle: its ends are in different trees.
    if (sets.unite(e.u, e.v)) out.push_back(e);
  }
  return make_tree(std::move(out));
}

SpanningTree euclidean_mst(const std::vector<Point>& points) {
  return kruskal_mst(points.size(), delaunay_edges(points));
}

}  // namespace uavroute
