// The optimiser as its callers use it: never worse than its start, every
// destination served exactly once, ranges kept, the same plan for the same
// seed and iteration count, a raised stop flag honoured, and close to the
// exact optimum on small fleets.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <random>

#include "core/optimiser.hpp"
#include "core/route_flight.hpp"
#include "tests/oracle/fleet_exact.hpp"
#include "tests/stream_length.hpp"

using namespace uavroute;
using uavroute::test::stream_length;

namespace {

struct Case {
  std::vector<SearchVehicle> vehicles;
  std::vector<Point> dests;
  StartPlan start;
};

Case random_case(std::mt19937_64& rng, std::size_t n, std::size_t m, double radius,
                 bool homes_differ, double side = 1000.0) {
  std::uniform_real_distribution<double> u(0.0, side), h(0.0, kTwoPi);
  Case c;
  for (std::size_t v = 0; v < m; ++v) {
    SearchVehicle x;
    x.start = {u(rng), u(rng), h(rng)};
    x.end = homes_differ ? Point{u(rng), u(rng)} : x.start.point();
    x.turn_radius = radius * (1.0 + 0.5 * static_cast<double>(v % 2));
    c.vehicles.push_back(x);
  }
  for (std::size_t i = 0; i < n; ++i)
    c.dests.push_back({u(rng), u(rng)});
  c.start.routes.resize(m);
  for (std::uint32_t d = 0; d < n; ++d)  // a poor start: destinations dealt round-robin
    c.start.routes[d % m].push_back(d);
  return c;
}

bool each_once(const OptimiserResult& r, std::size_t n) {
  std::vector<int> seen(n, 0);
  for (const Route& route : r.routes) {
    for (std::size_t d : route.sequence)
      ++seen[d];
  }
  return std::all_of(seen.begin(), seen.end(), [](int x) { return x == 1; });
}

double flown(const SearchInstance& inst, const OptimiserResult& r) {
  double s = 0.0;
  for (std::size_t v = 0; v < r.routes.size(); ++v) {
    std::vector<std::uint32_t> stops(r.routes[v].sequence.begin(), r.routes[v].sequence.end());
    s += fly_route(inst, v, stops, arrival_headings(r.routes[v])).length;
  }
  return s;
}

}  // namespace

TEST_CASE("optimiser: never worse than its start, each destination once", "[optimiser]") {
  std::mt19937_64 rng(61);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = static_cast<std::size_t>(trial) * 7 % 120;
    const std::size_t m = 1 + static_cast<std::size_t>(trial) % 5;
    const double radius = trial % 3 == 0 ? 0.0 : (trial % 3 == 1 ? 20.0 : 150.0);
    Case c = random_case(rng, n, m, radius, trial % 4 == 1);
    const SearchInstance inst(c.vehicles, c.dests);
    OptimiserOptions o;
    o.iterations = stream_length(300);
    o.time_limit = 0.0;
    o.seed = static_cast<std::uint64_t>(trial);
    const OptimiserResult r = optimise_plan(inst, c.start, o);
    INFO("trial " << trial << " n " << n << " m " << m << " r " << radius);
    REQUIRE(r.routes.size() == m);
    REQUIRE(each_once(r, n));
    REQUIRE(r.cost <= r.start_cost + 1e-9 * std::max(1.0, r.start_cost));
    // The reported legs are a real flight of the order: flying it again
    // through the same arrival headings gives the same length.
    REQUIRE(flown(inst, r) == Approx(r.cost).epsilon(1e-9));
  }
}

TEST_CASE("optimiser: the same seed and iterations give the same plan", "[optimiser]") {
  std::mt19937_64 rng(67);
  for (const std::size_t m : {1u, 4u}) {
    Case c = random_case(rng, 150, m, 0.0, false);
    const SearchInstance inst(c.vehicles, c.dests);
    OptimiserOptions o;
    o.iterations = 400;
    o.time_limit = 0.0;
    o.seed = 5;
    const OptimiserResult a = optimise_plan(inst, c.start, o);
    const OptimiserResult b = optimise_plan(inst, c.start, o);
    REQUIRE(a.routes.size() == b.routes.size());
    for (std::size_t v = 0; v < a.routes.size(); ++v)
      CHECK(a.routes[v].sequence == b.routes[v].sequence);
    CHECK(a.cost == b.cost);
    CHECK(a.iterations == 400);
  }
}

TEST_CASE("optimiser: ranges are never exceeded", "[optimiser]") {
  std::mt19937_64 rng(71);
  for (int trial = 0; trial < 20; ++trial) {
    // Straight and Dubins vehicles (whose flights are longer than the
    // straight lengths the search judges ranges by).
    Case c = random_case(rng, 60, 3, trial % 3 == 0 ? 40.0 : 0.0, trial % 2 == 0);
    // The start's own lengths as ranges: no route may get longer.
    const SearchInstance probe(c.vehicles, c.dests);
    for (std::size_t v = 0; v < 3; ++v)
      c.vehicles[v].max_length = fly_route(probe, v, c.start.routes[v]).length;
    const SearchInstance inst(c.vehicles, c.dests);
    OptimiserOptions o;
    o.iterations = stream_length(300);
    o.time_limit = 0.0;
    const OptimiserResult r = optimise_plan(inst, c.start, o);
    REQUIRE(each_once(r, 60));
    for (std::size_t v = 0; v < 3; ++v)
      REQUIRE(r.routes[v].length <= c.vehicles[v].max_length + 1e-9);
  }
}

TEST_CASE("optimiser: a raised stop flag ends it at once with a valid plan", "[optimiser]") {
  std::mt19937_64 rng(73);
  Case c = random_case(rng, 300, 3, 0.0, false);
  const SearchInstance inst(c.vehicles, c.dests);
  std::atomic<bool> stop{true};
  OptimiserOptions o;
  o.stop = &stop;
  o.time_limit = 60.0;
  const OptimiserResult r = optimise_plan(inst, c.start, o);
  CHECK(r.iterations == 0);
  CHECK(each_once(r, 300));
  CHECK(r.cost <= r.start_cost);
}

TEST_CASE("optimiser: destinations in no route are placed", "[optimiser]") {
  std::mt19937_64 rng(79);
  Case c = random_case(rng, 40, 3, 0.0, false);
  for (auto& route : c.start.routes)
    route.resize(route.size() / 2);  // half of them unplaced
  const SearchInstance inst(c.vehicles, c.dests);
  OptimiserOptions o;
  o.iterations = 50;
  o.time_limit = 0.0;
  const OptimiserResult r = optimise_plan(inst, c.start, o);
  CHECK(each_once(r, 40));
}

TEST_CASE("optimiser: at the exact optimum of small fleets", "[optimiser][oracle]") {
  std::mt19937_64 rng(83);
  int optimal = 0, cases = 0;
  double worst = 1.0;
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial) % 9;
    const std::size_t m = 1 + static_cast<std::size_t>(trial) % 3;
    Case c = random_case(rng, n, m, 0.0, trial % 2 == 0, 100.0);
    if (trial % 5 == 4) {  // one base for all: one UAV flying everything is optimal
      for (auto& v : c.vehicles)
        v.start = c.vehicles[0].start, v.end = c.vehicles[0].end;
    }
    const SearchInstance inst(c.vehicles, c.dests);
    std::vector<Point> starts, ends;
    for (const auto& v : c.vehicles)
      starts.push_back(v.start.point()), ends.push_back(v.end);
    const double opt = oracle::exact_fleet(c.dests, starts, ends);
    OptimiserOptions o;
    o.iterations = 500;
    o.time_limit = 0.0;
    const OptimiserResult r = optimise_plan(inst, c.start, o);
    REQUIRE(r.cost >= opt - 1e-9);
    worst = std::max(worst, r.cost / opt);
    ++cases;
    if (r.cost <= opt * (1 + 1e-9)) ++optimal;
  }
  // Measured on these instances: optimal on all but at most a few, and
  // never more than 2% above.
  CHECK(optimal >= cases - 3);
  CHECK(worst < 1.02);
}

TEST_CASE("optimiser: warm calls on a searched plan stay valid and never worse", "[optimiser]") {
  std::mt19937_64 rng(89);
  Case c = random_case(rng, 200, 4, 0.0, false);
  SearchInstanceOptions cheap;
  cheap.wide_neighbours = 0;  // what a caller repeating short searches would build
  const SearchInstance inst(c.vehicles, c.dests, Objective{}, cheap);
  OptimiserOptions o;
  o.iterations = 2000;
  o.time_limit = 0.0;
  OptimiserResult r = optimise_plan(inst, c.start, o);
  for (int call = 0; call < 10; ++call) {
    StartPlan next;
    next.routes.resize(4);
    for (const Route& route : r.routes)
      next.routes[route.uav].assign(route.sequence.begin(), route.sequence.end());
    OptimiserOptions warm;
    warm.warm = true;
    warm.iterations = 50;
    warm.time_limit = 0.0;
    warm.seed = static_cast<std::uint64_t>(call);
    const OptimiserResult again = optimise_plan(inst, next, warm);
    REQUIRE(each_once(again, 200));
    REQUIRE(again.start_cost == Approx(r.cost).epsilon(1e-12));
    REQUIRE(again.cost <= again.start_cost);
    r = again;
  }
}

TEST_CASE("optimiser: settled routes left in their order keep their flight", "[optimiser]") {
  // Dubins vehicles with arbitrary (poor) arrival headings and no search:
  // unsettled, the heading DP flies the orders shorter; settled, each route
  // is kept exactly as flown now.
  std::mt19937_64 rng(97);
  Case c = random_case(rng, 40, 3, 60.0, true);
  const SearchInstance inst(c.vehicles, c.dests);
  c.start.headings.resize(3);
  for (std::size_t v = 0; v < 3; ++v)
    c.start.headings[v].assign(c.start.routes[v].size(), 0.25);
  OptimiserOptions none;  // no sweep, no ruin and recreate: every order stays
  none.warm = true;
  none.iterations = 0;
  none.time_limit = 0.0;
  const OptimiserResult unsettled = optimise_plan(inst, c.start, none);
  c.start.settled.assign(3, 1);
  const OptimiserResult settled = optimise_plan(inst, c.start, none);
  for (std::size_t v = 0; v < 3; ++v) {
    const std::vector<std::size_t> order(c.start.routes[v].begin(), c.start.routes[v].end());
    REQUIRE(unsettled.routes[v].sequence == order);
  }
  REQUIRE(unsettled.cost < unsettled.start_cost);
  REQUIRE(settled.cost == unsettled.start_cost);
  for (std::size_t v = 0; v < 3; ++v) {
    const Route as_flown = fly_route(inst, v, c.start.routes[v], c.start.headings[v]);
    REQUIRE(settled.routes[v].length == as_flown.length);
    REQUIRE(arrival_headings(settled.routes[v]) == arrival_headings(as_flown));
  }
  // One route unsettled: only that one is flown again.
  c.start.settled[1] = 0;
  const OptimiserResult mixed = optimise_plan(inst, c.start, none);
  REQUIRE(mixed.routes[0].length == settled.routes[0].length);
  REQUIRE(mixed.routes[1].length == unsettled.routes[1].length);
  REQUIRE(mixed.routes[2].length == settled.routes[2].length);
}

TEST_CASE("optimiser: bad starts and options are named, nothing searched", "[optimiser][errors]") {
  std::mt19937_64 rng(97);
  Case c = random_case(rng, 10, 2, 0.0, false);
  const SearchInstance inst(c.vehicles, c.dests);
  StartPlan twice = c.start;
  twice.routes[1].push_back(twice.routes[0].front());
  CHECK_THROWS_WITH(optimise_plan(inst, twice), Catch::Contains("routes"));
  StartPlan outside = c.start;
  outside.routes[0].push_back(10);
  CHECK_THROWS_WITH(optimise_plan(inst, outside), Catch::Contains("routes"));
  StartPlan short_headings = c.start;
  short_headings.headings = {{0.0}, {}};
  CHECK_THROWS_WITH(optimise_plan(inst, short_headings), Catch::Contains("headings[0]"));
  StartPlan missing = c.start;
  missing.routes.pop_back();
  CHECK_THROWS_WITH(optimise_plan(inst, missing), Catch::Contains("routes"));
  OptimiserOptions o;
  o.time_limit = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(optimise_plan(inst, c.start, o), Catch::Contains("time_limit"));
  o.time_limit = 1.0;
  o.temperature = -1.0;
  CHECK_THROWS_WITH(optimise_plan(inst, c.start, o), Catch::Contains("temperature"));
  std::vector<SearchVehicle> bad = c.vehicles;
  bad[1].speed = 0.0;
  CHECK_THROWS_WITH(SearchInstance(bad, c.dests), Catch::Contains("vehicles[1].speed"));
  bad = c.vehicles;
  bad[0].max_length = -1.0;
  CHECK_THROWS_WITH(SearchInstance(bad, c.dests), Catch::Contains("vehicles[0].max_length"));
  std::vector<Point> dests = c.dests;
  dests[3].y = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(SearchInstance(c.vehicles, dests), Catch::Contains("destinations[3]"));
}
