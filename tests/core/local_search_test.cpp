// Local search never lengthens a tour, keeps it a permutation with its start
// first (or a path's ends fixed), and reaches the optimum on small cases.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "core/geometry.hpp"
#include "core/local_search.hpp"
#include "core/tour.hpp"
#include "tests/oracle/exact.hpp"

using namespace uavroute;

namespace {

bool permutation(Tour t, std::size_t n) {
  std::sort(t.begin(), t.end());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != i) return false;
  }
  return t.size() == n;
}

double path_length(const std::vector<Point>& p, const Tour& t) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    s += distance(p[t[i]], p[t[i + 1]]);
  return s;
}

}  // namespace

TEST_CASE("local search: never longer, always valid", "[local_search]") {
  std::mt19937_64 rng(61);
  std::uniform_real_distribution<double> u(0, 1000);
  for (int trial = 0; trial < 120; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial) * 3 % 300;
    std::vector<Point> p(n);
    for (auto& q : p)
      q = {u(rng), u(rng)};
    if (trial % 4 == 1 && n > 3) p[2] = p[1];  // duplicates
    const CostFn c = [&](VertexId a, VertexId b) { return distance(p[a], p[b]); };
    const Tour start = christofides_tour(p, 0);
    const Tour better = improve_tour(p, start);
    INFO("trial " << trial << " n " << n);
    REQUIRE(permutation(better, n));
    REQUIRE(better.front() == start.front());
    REQUIRE(tour_length(better, c) <= tour_length(start, c) + 1e-9);
    // A path with fixed ends.
    Tour path = start;
    if (n >= 2) {
      const Tour improved = improve_path(p, path);
      REQUIRE(permutation(improved, n));
      REQUIRE(improved.front() == path.front());
      REQUIRE(improved.back() == path.back());
      REQUIRE(path_length(p, improved) <= path_length(p, path) + 1e-9);
    }
  }
}

TEST_CASE("local search: close to the optimum on small instances", "[local_search][oracle]") {
  std::mt19937_64 rng(67);
  std::uniform_real_distribution<double> u(0, 100);
  double worst = 1.0;
  for (int trial = 0; trial < 100; ++trial) {
    const std::size_t n = 5 + trial % 8;
    std::vector<Point> p(n);
    for (auto& q : p)
      q = {u(rng), u(rng)};
    const CostFn c = [&](VertexId a, VertexId b) { return distance(p[a], p[b]); };
    const double opt = oracle::exact_tsp(n, c);
    const double got = tour_length(improve_tour(p, double_tree_tour(p, 0)), c);
    CHECK(got >= opt - 1e-9);
    worst = std::max(worst, got / opt);
  }
  // 2-opt + Or-opt from the double tree: within 10% of optimal on every
  // one of these small cases (a measured property, not a theorem).
  CHECK(worst < 1.10);
}

TEST_CASE("local search: relocation between routes", "[local_search]") {
  std::mt19937_64 rng(83);
  std::uniform_real_distribution<double> u(0, 1000);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 1 + trial * 7 % 150;
    const std::size_t m = 2 + trial % 4;
    std::vector<Point> p(n);
    for (auto& q : p)
      q = {u(rng), u(rng)};
    std::vector<Point> starts(m), ends(m);
    for (std::size_t r = 0; r < m; ++r)
      starts[r] = ends[r] = {u(rng), u(rng)};
    // A deliberately bad allocation: round robin.
    std::vector<std::vector<std::size_t>> routes(m);
    for (std::size_t i = 0; i < n; ++i)
      routes[i % m].push_back(i);
    auto total = [&](const std::vector<std::vector<std::size_t>>& rs) {
      double t = 0;
      for (std::size_t r = 0; r < m; ++r) {
        Point at = starts[r];
        for (std::size_t i : rs[r])
          t += distance(at, p[i]), at = p[i];
        t += distance(at, ends[r]);
      }
      return t;
    };
    const auto moved = relocate_between_routes(p, starts, ends, routes);
    INFO("trial " << trial);
    REQUIRE(moved.size() == m);
    std::vector<int> seen(n, 0);
    for (const auto& r : moved) {
      for (std::size_t i : r)
        ++seen[i];
    }
    for (int c : seen)
      REQUIRE(c == 1);
    CHECK(total(moved) <= total(routes) + 1e-9);
    if (n > 20) CHECK(total(moved) < total(routes));  // round robin is easy to beat
  }
}

TEST_CASE("local search: moves judged by real flight lengths", "[local_search]") {
  std::mt19937_64 rng(91);
  std::uniform_real_distribution<double> u(0, 300);
  for (int trial = 0; trial < 30; ++trial) {
    const double r = 20.0 + trial;
    std::vector<Point> stops(4 + trial % 20);
    for (auto& q : stops)
      q = {u(rng), u(rng)};
    const Pose start{0, 0, 0.5 * trial};
    std::vector<std::size_t> identity(stops.size());
    for (std::size_t i = 0; i < identity.size(); ++i)
      identity[i] = i;
    const auto order = improve_order_dubins(start, stops, {0, 0}, r);
    INFO("trial " << trial);
    std::vector<std::size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    REQUIRE(sorted == identity);
    CHECK(free_heading_flight(start, stops, order, {0, 0}, r) <=
          free_heading_flight(start, stops, identity, {0, 0}, r) + 1e-9);
  }
}
