// Minimum spanning trees: Prim over a callback, Kruskal over all edges and
// the Delaunay-based geometric MST must return the same edge set.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/mst.hpp"
#include "tests/stream_length.hpp"

using namespace uavroute;
using uavroute::test::stream_length;

namespace {

SpanningTree prim_of(const std::vector<Point>& p) {
  // The same expression as delaunay_edges' weights, so equal trees have
  // bit-identical weights.
  return prim_mst(p.size(), [&](VertexId i, VertexId j) { return distance(p[i], p[j]); });
}

// The oracle: Kruskal over the complete graph.
SpanningTree complete_kruskal(const std::vector<Point>& p) {
  std::vector<Edge> all;
  for (VertexId i = 0; i < p.size(); ++i) {
    for (VertexId j = i + 1; j < p.size(); ++j)
      all.push_back({i, j, distance(p[i], p[j])});
  }
  return kruskal_mst(p.size(), all);
}

std::vector<Point> random_points(std::mt19937_64& rng, std::size_t n, double side) {
  std::uniform_real_distribution<double> u(0.0, side);
  std::vector<Point> p(n);
  for (auto& q : p)
    q = {u(rng), u(rng)};
  return p;
}

}  // namespace

TEST_CASE("mst: edge cases", "[mst]") {
  CHECK(euclidean_mst({}).edges.empty());
  CHECK(prim_of({}).edges.empty());
  CHECK(euclidean_mst({{1, 2}}).edges.empty());
  CHECK(euclidean_mst({{1, 2}}).weight == 0.0);
  // Two points: one edge.
  const auto two = euclidean_mst({{0, 0}, {3, 4}});
  REQUIRE(two.edges.size() == 1);
  CHECK(two.weight == Approx(5.0));
  // Three identical points: two zero edges from the first copy.
  const auto same = euclidean_mst({{1, 1}, {1, 1}, {1, 1}});
  REQUIRE(same.edges.size() == 2);
  CHECK(same.edges[0] == Edge{0, 1, 0.0});
  CHECK(same.edges[1] == Edge{0, 2, 0.0});
  CHECK(prim_of({{1, 1}, {1, 1}, {1, 1}}).edges == same.edges);
  // Non-finite points are named.
  try {
    euclidean_mst({{0, 0}, {std::nan(""), 1}});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Errc::non_finite);
    CHECK(e.field() == "points[1].x");
  }
}

TEST_CASE("mst: a NaN cost is a named error", "[mst]") {
  try {
    prim_mst(3, [](VertexId i, VertexId j) { return i + j == 3 ? std::nan("") : 1.0; });
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Errc::invalid_argument);
    CHECK(e.field() == "cost");
  }
}

TEST_CASE("mst: Kruskal rejects edges outside the graph", "[mst]") {
  try {
    kruskal_mst(3, {{0, 1, 1.0}, {1, 3, 2.0}});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Errc::invalid_argument);
    CHECK(e.field() == "edges[1]");
  }
}

TEST_CASE("mst: a hand-drawn graph", "[mst]") {
  //   0 --1-- 1
  //   |     / |
  //   4   2   3
  //   | /     |
  //   3 --5-- 2        MST: 0-1 (1), 1-3 (2), 1-2 (3): weight 6
  const double w[4][4] = {{0, 1, 9, 4}, {1, 0, 3, 2}, {9, 3, 0, 5}, {4, 2, 5, 0}};
  const auto t = prim_mst(4, [&](VertexId i, VertexId j) { return w[i][j]; });
  CHECK(t.weight == 6.0);
  CHECK(t.edges == std::vector<Edge>{{0, 1, 1}, {1, 3, 2}, {1, 2, 3}});
}

TEST_CASE("mst: three algorithms agree on small sets", "[mst][oracle]") {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 2 + trial % 40;
    auto p = random_points(rng, n, trial % 3 == 0 ? 5.0 : 1000.0);
    if (trial % 5 == 0) p[n / 2] = p[0];  // a duplicate
    if (trial % 7 == 0) {
      for (std::size_t i = 0; i < n; ++i)
        p[i] = {static_cast<double>(i % 5), 2.0 * (i % 5)};
    }
    const auto oracle = complete_kruskal(p);
    INFO("trial " << trial << " n " << n);
    CHECK(prim_of(p).edges == oracle.edges);
    CHECK(euclidean_mst(p).edges == oracle.edges);
  }
}

TEST_CASE("mst: grids, circles and lines (ties everywhere)", "[mst][oracle]") {
  std::vector<Point> grid;
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < 12; ++j)
      grid.push_back({static_cast<double>(i), static_cast<double>(j)});
  }
  CHECK(euclidean_mst(grid).edges == complete_kruskal(grid).edges);
  CHECK(euclidean_mst(grid).weight == Approx(143.0));
  std::vector<Point> circle;
  for (int k = 0; k < 64; ++k)
    circle.push_back({std::cos(kTwoPi * k / 64), std::sin(kTwoPi * k / 64)});
  CHECK(euclidean_mst(circle).edges == complete_kruskal(circle).edges);
  std::vector<Point> line;
  for (int k = 0; k < 50; ++k)
    line.push_back({3.0 * k, -2.0 * k});
  CHECK(euclidean_mst(line).edges == complete_kruskal(line).edges);
}

static void prim_agrees_with_geometric(std::size_t n) {
  std::mt19937_64 rng(99 + n);
  {
    const auto p = random_points(rng, n, 10000.0);
    const auto geo = euclidean_mst(p);
    const auto prim = prim_of(p);
    INFO("n " << n);
    REQUIRE(geo.edges.size() == n - 1);
    CHECK(geo.edges == prim.edges);
    CHECK(geo.weight == Approx(prim.weight).epsilon(1e-12));
  }
}

TEST_CASE("mst: Prim and the geometric MST agree on 1,000 and 20,000 points", "[mst]") {
  prim_agrees_with_geometric(1000);
  prim_agrees_with_geometric(stream_length(std::size_t{20000}));
}

TEST_CASE("mst: Prim and the geometric MST agree on 100,000 points", "[mst][large]") {
  // 5·10⁹ distance evaluations for Prim: the callback is the plain
  // expression so that it inlines (random points have no exact ties, so the
  // edge sets agree although the weights may differ in the last bit).
  std::mt19937_64 rng(7);
  const auto p = random_points(rng, 100000, 10000.0);
  const auto geo = euclidean_mst(p);
  const auto prim = prim_mst(p.size(), [&](VertexId i, VertexId j) {
    const double dx = p[i].x - p[j].x;
    const double dy = p[i].y - p[j].y;
    return std::sqrt(dx * dx + dy * dy);
  });
  REQUIRE(geo.edges.size() == p.size() - 1);
  REQUIRE(prim.edges.size() == p.size() - 1);
  // Compare as sets of (u, v): last-bit weight differences may reorder.
  auto ends = [](const std::vector<Edge>& edges) {
    std::vector<std::pair<VertexId, VertexId>> out;
    for (const Edge& e : edges)
      out.emplace_back(e.u, e.v);
    std::sort(out.begin(), out.end());
    return out;
  };
  CHECK(ends(geo.edges) == ends(prim.edges));
  CHECK(geo.weight == Approx(prim.weight).epsilon(1e-12));
}
