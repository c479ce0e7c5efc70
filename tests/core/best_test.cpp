// solve_best: valid, never worse than the chapter's routes, and its lower
// bound below the exact optimum (so the reported gap is certified).
#include <catch2/catch.hpp>

#include <random>

#include "core/best.hpp"
#include "core/rap.hpp"
#include "tests/core/fixtures.hpp"
#include "tests/oracle/exact.hpp"
#include "tests/oracle/fleet.hpp"

using namespace uavroute;
using test::check_valid;
using test::random_problem;

TEST_CASE("routing: best is valid and never worse than the chapter's routes", "[routing][best]") {
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> rr(5.0, 60.0);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t m = 1 + trial % 3;
    const std::size_t n = static_cast<std::size_t>(trial % 9);
    Problem p = random_problem(rng, m, n, trial % 3);
    for (auto& u : p.uavs)
      u.turn_radius = trial % 5 == 0 ? 0.0 : rr(rng);
    BestOptions o;
    o.time_limit = 0.0;  // a fixed iteration count: the same routes in every run
    o.iterations = 300;
    const Solution best = solve_best(p, o);
    INFO("trial " << trial);
    check_valid(p, best);
    const Solution chapter = m == 1 ? solve_alternating(p) : solve_mva(p);
    CHECK(best.cost <= chapter.cost + 1e-9);
    // The Euclidean optimum (every UAV back home, any number of them
    // flying) is below every Dubins route, so a certified bound is below it.
    const double euclid_opt =
        oracle::min_over(oracle::cover_table(oracle::closed_tours_per_uav(p), n).back(), m);
    CHECK(best.lower_bound <= euclid_opt + 1e-9);
    CHECK(best.lower_bound >= 0.0);
    if (trial % 5 == 0) CHECK(best.cost >= euclid_opt - 1e-9);  // straight legs: no shortcut
  }
}
