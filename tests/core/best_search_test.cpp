// The best pipeline on Problems: valid routes, never worse than the
// chapter's algorithms, a bound at least the forest weight and at most the
// exact optimum, and errors named.
#include <catch2/catch.hpp>

#include <random>

#include "core/best_search.hpp"
#include "core/error.hpp"
#include "core/routing.hpp"
#include "tests/oracle/fleet_exact.hpp"

using namespace uavroute;

namespace {

Problem random_problem(std::mt19937_64& rng, std::size_t m, std::size_t n, double radius,
                       bool homes) {
  std::uniform_real_distribution<double> u(0.0, 500.0), h(0.0, 6.28);
  Problem p;
  for (std::size_t k = 0; k < m; ++k) {
    Uav uav{"u" + std::to_string(k), {u(rng), u(rng), h(rng)}, radius, 0.0, std::nullopt};
    if (homes) uav.home = Pose{u(rng), u(rng), 0.0};
    p.uavs.push_back(uav);
  }
  for (std::size_t k = 0; k < n; ++k)
    p.destinations.push_back({"d" + std::to_string(k), {u(rng), u(rng)}});
  return p;
}

}  // namespace

TEST_CASE("best search: valid, never worse than the chapter, bound certified", "[best]") {
  std::mt19937_64 rng(97);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t m = 1 + trial % 3, n = static_cast<std::size_t>(trial) % 10;
    const double radius = trial % 4 == 0 ? 0.0 : 20.0;
    const Problem p = random_problem(rng, m, n, radius, false);
    BestSearchOptions o;
    o.time_limit = 0.0;
    o.iterations = 200;
    const Solution best = best_search(p, o);
    INFO("trial " << trial);
    std::vector<int> seen(n, 0);
    double total = 0.0;
    for (const Route& r : best.routes) {
      REQUIRE(r.legs.size() == r.sequence.size() + 1);
      for (std::size_t d : r.sequence)
        ++seen[d];
      total += r.length;
    }
    for (int s : seen)
      REQUIRE(s == 1);
    REQUIRE(best.cost == Approx(total).epsilon(1e-12));
    const Solution chapter = m == 1 ? solve_alternating(p) : solve_mva(p);
    REQUIRE(best.cost <= chapter.cost + 1e-9 * std::max(1.0, chapter.cost));
    REQUIRE(best.lower_bound >= solve_mva(p).lower_bound - 1e-9);
    std::vector<Point> dests, starts;
    for (const auto& d : p.destinations)
      dests.push_back(d.at);
    for (const auto& u : p.uavs)
      starts.push_back(u.pose.point());
    // Dubins lengths are at least the straight ones: the straight optimum
    // bounds every plan.
    REQUIRE(best.lower_bound <= oracle::exact_fleet(dests, starts, starts) + 1e-9);
  }
}

TEST_CASE("best search: bad options are named", "[best][errors]") {
  std::mt19937_64 rng(101);
  const Problem p = random_problem(rng, 2, 5, 0.0, false);
  BestSearchOptions o;
  o.time_limit = -1.0;
  CHECK_THROWS_WITH(best_search(p, o), Catch::Contains("time_limit"));
  o.time_limit = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(best_search(p, o), Catch::Contains("time_limit"));
  o.time_limit = 1.0;
  o.headings = 0;
  CHECK_THROWS_WITH(best_search(p, o), Catch::Contains("headings"));
  CHECK_THROWS_WITH(best_search(Problem{}, {}), Catch::Contains("uavs"));
}
