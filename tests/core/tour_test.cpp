// Single-vehicle tours and the Held–Karp bound against exact optima.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/held_karp.hpp"
#include "core/tour.hpp"
#include "tests/oracle/exact.hpp"

using namespace uavroute;

namespace {

bool is_tour(const Tour& t, std::size_t n, VertexId start) {
  if (t.size() != n) return false;
  if (n > 0 && t.front() != start) return false;
  Tour s = t;
  std::sort(s.begin(), s.end());
  for (std::size_t i = 0; i < n; ++i) {
    if (s[i] != i) return false;
  }
  return true;
}

// Random points, with some instances made of duplicates or collinear points.
std::vector<Point> instance(std::mt19937_64& rng, std::size_t n, int kind) {
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<Point> p(n);
  for (auto& q : p)
    q = {u(rng), u(rng)};
  if (kind == 1 && n > 2) p[1] = p[n - 1] = p[0];
  if (kind == 2) {
    for (auto& q : p)
      q = {q.x, 0.5 * q.x + 3.0};
  }
  return p;
}

}  // namespace

TEST_CASE("tours: edge cases", "[tour]") {
  CHECK(double_tree_tour(std::vector<Point>{}).empty());
  CHECK(christofides_tour(std::vector<Point>{}).empty());
  CHECK(double_tree_tour(std::vector<Point>{{4, 4}}) == Tour{0});
  CHECK(christofides_tour(std::vector<Point>{{4, 4}, {5, 5}}, 1) == Tour{1, 0});
  try {
    double_tree_tour(std::vector<Point>{{0, 0}, {1, 1}}, 5);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.field() == "start");
  }
  // A square: every method finds the perimeter.
  const std::vector<Point> sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const CostFn c = [&](VertexId a, VertexId b) { return distance(sq[a], sq[b]); };
  CHECK(tour_length(christofides_tour(sq), c) == Approx(4.0));
  CHECK(tour_length(double_tree_tour(sq), c) == Approx(4.0));
  CHECK(held_karp_bound(4, c, 4.0).bound == Approx(4.0).epsilon(1e-6));
}

TEST_CASE("tours: factors against the exact optimum", "[tour][oracle]") {
  std::mt19937_64 rng(23);
  double worst_dt = 0.0;
  double worst_ch = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + trial % 11;
    const auto p = instance(rng, n, trial % 3);
    const CostFn c = [&](VertexId a, VertexId b) { return distance(p[a], p[b]); };
    const VertexId start = static_cast<VertexId>(trial) % n;
    const Length opt = oracle::exact_tsp(n, c);
    const Tour dt = double_tree_tour(p, start);
    const Tour ch = christofides_tour(p, start);
    const Tour ch_dense = christofides_tour(n, c, start);
    INFO("trial " << trial << " n " << n);
    REQUIRE(is_tour(dt, n, start));
    REQUIRE(is_tour(ch, n, start));
    REQUIRE(is_tour(ch_dense, n, start));
    // The callback and point versions build the same tree, hence the same tour.
    CHECK(double_tree_tour(n, c, start) == dt);
    const double tol = 1e-9 * (1.0 + opt);
    CHECK(tour_length(dt, c) <= 2.0 * opt + tol);
    CHECK(tour_length(ch, c) <= 1.5 * opt + tol);
    CHECK(tour_length(ch_dense, c) <= 1.5 * opt + tol);
    const auto hk = held_karp_bound(n, c, tour_length(ch, c));
    CHECK(hk.bound <= opt + tol);
    CHECK(hk.bound >= 0.0);
    if (opt > 0) {
      worst_dt = std::max(worst_dt, tour_length(dt, c) / opt);
      worst_ch = std::max(worst_ch, tour_length(ch, c) / opt);
    }
  }
  // The factors are worst cases: on random points both do much better.
  CHECK(worst_ch < 1.5);
  CHECK(worst_dt < 2.0);
}

TEST_CASE("tours: a non-Euclidean metric through the callback", "[tour][oracle]") {
  // Shortest-path distances of a random weighted graph are a metric.
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(1.0, 10.0);
  for (int trial = 0; trial < 50; ++trial) {
    const std::size_t n = 3 + trial % 9;
    std::vector<std::vector<double>> d(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j)
        d[i][j] = d[j][i] = u(rng);
    }
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j)
          d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
      }
    }
    const CostFn c = [&](VertexId a, VertexId b) { return d[a][b]; };
    const Length opt = oracle::exact_tsp(n, c);
    INFO("trial " << trial);
    CHECK(tour_length(double_tree_tour(n, c), c) <= 2.0 * opt + 1e-9);
    CHECK(tour_length(christofides_tour(n, c), c) <= 1.5 * opt + 1e-9);
    CHECK(held_karp_bound(n, c, tour_length(christofides_tour(n, c), c)).bound <= opt + 1e-9);
  }
}

TEST_CASE("matching: sparse candidates agree with the complete graph", "[tour][matching]") {
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = 2 * (1 + trial % 12);
    const auto p = instance(rng, n, 0);
    const CostFn c = [&](VertexId a, VertexId b) { return distance(p[a], p[b]); };
    std::vector<VertexId> all(n);
    for (VertexId v = 0; v < n; ++v)
      all[v] = v;
    auto weight = [](const std::vector<Edge>& m) {
      double w = 0;
      for (const auto& e : m)
        w += e.w;
      return w;
    };
    const auto dense = min_perfect_matching(all, c);
    // Brute force for small n: the best of all perfect matchings.
    if (n <= 10) {
      std::function<double(std::vector<VertexId>)> best = [&](std::vector<VertexId> left) {
        if (left.empty()) return 0.0;
        double b = 1e300;
        for (std::size_t j = 1; j < left.size(); ++j) {
          std::vector<VertexId> rest;
          for (std::size_t t = 1; t < left.size(); ++t) {
            if (t != j) rest.push_back(left[t]);
          }
          b = std::min(b, c(left[0], left[j]) + best(rest));
        }
        return b;
      };
      CHECK(weight(dense) == Approx(best(all)).epsilon(1e-9));
    }
    // A candidate graph with no perfect matching (a star) falls back to dense.
    std::vector<Edge> star;
    for (VertexId v = 1; v < n; ++v)
      star.push_back(make_edge(0, v, c(0, v)));
    CHECK(weight(min_perfect_matching(all, c, star)) == Approx(weight(dense)).epsilon(1e-9));
    CHECK(dense.size() == n / 2);
  }
}
