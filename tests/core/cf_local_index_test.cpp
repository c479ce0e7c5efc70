// CfLocalIndex built from scratch (cf_local_index) against the index by
// definition (tests/core/cf_index_oracle.hpp) on CF's optimal forests:
// random instances, and degenerate ones (a UAV whose tree is its edge to a
// site alone, a depot on its site, points on one another, one UAV).
#include <catch2/catch.hpp>

#include <random>

#include "core/cf_local_index.hpp"
#include "core/constrained_forest.hpp"
#include "tests/core/cf_index_oracle.hpp"

using namespace uavroute;

namespace {

CfPoints random_points(std::mt19937_64& rng, std::size_t m, std::size_t n, double side) {
  std::uniform_real_distribution<double> c(0.0, side);
  CfPoints p;
  for (std::size_t i = 0; i < m; ++i) {
    p.depots.push_back({c(rng), c(rng)});
    p.terminals.push_back({c(rng), c(rng)});
  }
  for (std::size_t i = 0; i < n; ++i)
    p.destinations.push_back({c(rng), c(rng)});
  return p;
}

}  // namespace

TEST_CASE("cf_local_index: every point's paths and maxima as defined, on random forests",
          "[cf][oracle]") {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    std::mt19937_64 rng(seed);
    const std::size_t m = 1 + seed % 5, n = seed * 9;
    const CfPoints p = random_points(rng, m, n, 1000.0);
    const ConstrainedForest f = constrained_forest(p);
    INFO("seed " << seed << ", " << m << " UAVs, " << n << " destinations");
    cf_test::require_index_of(p, f, cf_local_index(p, f));
  }
}

TEST_CASE("cf_local_index: degenerate forests as defined", "[cf][oracle]") {
  SECTION("a UAV whose tree is its edge to a site alone") {
    CfPoints p;
    p.depots = {{0, 0}, {5000, 5000}};
    p.terminals = {{10, 0}, {5000, 5010}};
    p.destinations = {{20, 5}, {30, -5}, {15, 12}};
    const ConstrainedForest f = constrained_forest(p);
    cf_test::require_index_of(p, f, cf_local_index(p, f));
  }
  SECTION("a depot on its site, and destinations on one another") {
    CfPoints p;
    p.depots = {{0, 0}, {300, 0}};
    p.terminals = {{0, 0}, {300, 40}};
    p.destinations = {{100, 100}, {100, 100}, {100, 100}, {250, 20}, {250, 20}};
    const ConstrainedForest f = constrained_forest(p);
    cf_test::require_index_of(p, f, cf_local_index(p, f));
  }
  SECTION("one UAV, no destination") {
    CfPoints p;
    p.depots = {{0, 0}};
    p.terminals = {{70, 10}};
    const ConstrainedForest f = constrained_forest(p);
    cf_test::require_index_of(p, f, cf_local_index(p, f));
  }
}
