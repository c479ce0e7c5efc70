// Missions that fly at most max_uavs = p UAVs: CT's tree maintained change
// by change against a from-scratch tree after every change (and solve_ct's
// inside verify), the cap kept by the served plan, its repairs and the
// optimiser, served <= CT's routes, the bound against the exact optimum of
// the capped problem on small instances, restarts, and bad caps refused
// naming the field.
#include <catch2/catch.hpp>

#include <limits>
#include <random>

#include "core/degree_constrained_mst.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/mst.hpp"
#include "incremental/mission.hpp"
#include "incremental/plan_search.hpp"
#include "tests/incremental/cap_stream.hpp"
#include "tests/oracle/fleet.hpp"

using namespace uavroute;
using namespace uavroute::cap_test;

namespace {

std::size_t flying(const Mission& m) {
  std::size_t n = 0;
  for (const auto& r : m.routes())
    n += r.sequence.empty() ? 0 : 1;
  return n;
}

// After every change: verify (CT's weight equals solve_ct's, the cached
// fallback routes are CT's flown afresh, served <= them, every destination
// once, the cap on served and fallback routes), the weight (and the orders,
// where no trees tie) equal a tree built here from scratch, and at most p
// routes have stops.
void check_cap(Mission& m, std::size_t p) {
  const VerifyReport r = m.verify();
  INFO(r.detail);
  REQUIRE(r.ok);
  REQUIRE(r.capped);
  REQUIRE(r.within_cap);
  REQUIRE_FALSE(r.replaced);
  REQUIRE(r.served_cost <= r.mva_cost + 1e-9 * std::max(1.0, r.mva_cost));
  REQUIRE(r.incremental_weight ==
          Approx(ct_from_scratch(m.snapshot(), p).weight).epsilon(1e-9).margin(1e-9));
  check_ct_differential(m, p);
  REQUIRE(flying(m) <= p);
  REQUIRE(m.flying() == flying(m));
  std::size_t covered = 0;
  for (const auto& route : m.routes())
    covered += route.sequence.size();
  REQUIRE(covered + m.unassigned_count() == m.destination_count());
}

}  // namespace

TEST_CASE("capped mission: CT's tree and the cap hold through a random stream of changes",
          "[cap][oracle]") {
  for (const std::size_t p : {1, 2, 3, 6, 9}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      INFO("p " << p << " seed " << seed);
      std::vector<std::string> ds, us;
      Mission m = capped_mission(p, 6, 25, seed * 31 + p, ds, us);
      REQUIRE(m.max_uavs() == p);
      check_cap(m, p);
      std::mt19937_64 rng(seed);
      int next_id = 1000;
      for (int step = 0; step < 60; ++step) {
        INFO("step " << step);
        random_change(m, rng, next_id, ds, us);
        check_cap(m, p);
        if (step % 15 == 14) {  // the optimiser keeps the cap too
          m.improve(5.0);
          check_cap(m, p);
        }
      }
    }
  }
}

TEST_CASE("capped mission: the cap binds, and a UAV that empties frees its slot", "[cap]") {
  // Two clusters far apart and three UAVs; with p = 1 one UAV serves both.
  CreateMission c;
  c.max_uavs = 1;
  c.uavs = {uav("a", 0, 0), uav("b", 5000, 0), uav("c", 0, 5000)};
  c.destinations = {{"a1", {100, 0}}, {"a2", {120, 40}}, {"b1", {5100, 0}}, {"b2", {5050, 60}}};
  Mission m;
  m.apply(c);
  check_cap(m, 1);
  REQUIRE(m.flying() == 1);
  // A destination next to an idle UAV goes to the flying one.
  m.add_destinations({{"c1", {0, 5100}}});
  check_cap(m, 1);
  REQUIRE(m.flying() == 1);
  // The flying UAV's destinations all visited: its slot is free, and the
  // next destination may go to whichever UAV fits it best.
  std::vector<std::string> left;
  for (const auto& r : m.routes())
    left.insert(left.end(), r.sequence.begin(), r.sequence.end());
  m.remove_destinations(left);
  check_cap(m, 1);
  REQUIRE(m.flying() == 0);
  m.add_destinations({{"c2", {10, 5050}}});
  check_cap(m, 1);
  REQUIRE(m.routes({"c"})[0].sequence == std::vector<std::string>{"c2"});
}

TEST_CASE("capped mission: a cap of at least the destinations is MVA's bound", "[cap][oracle]") {
  // With p >= n no tree is held back by the cap: CT's tree is the MVA
  // forest (UAVs contracted), the same weight as an uncapped twin's.
  std::vector<std::string> ds, us, ds2, us2;
  Mission capped = capped_mission(10000, 4, 30, 7, ds, us);
  CreateMission c;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> xy(0.0, 2000.0);
  for (std::size_t i = 0; i < 4; ++i)
    c.uavs.push_back(uav("u" + std::to_string(i), xy(rng), xy(rng)));
  for (std::size_t i = 0; i < 30; ++i)
    c.destinations.push_back({"s" + std::to_string(i), {xy(rng), xy(rng)}});
  Mission plain;
  plain.apply(c);
  check_cap(capped, 10000);
  REQUIRE(capped.lower_bound() == Approx(plain.lower_bound()).epsilon(1e-9));
}

TEST_CASE("capped mission: the bound is below the exact optimum with at most p UAVs",
          "[cap][oracle]") {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> xy(0.0, 1000.0);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t m = 1 + static_cast<std::size_t>(trial) % 3;
    const std::size_t n = 1 + static_cast<std::size_t>(trial) % 7;
    const std::size_t p = 1 + static_cast<std::size_t>(trial / 3) % m;
    CreateMission c;
    c.max_uavs = p;
    for (std::size_t i = 0; i < m; ++i)
      c.uavs.push_back(uav("u" + std::to_string(i), xy(rng), xy(rng), 0.0, 0.0));
    for (std::size_t i = 0; i < n; ++i)
      c.destinations.push_back({"d" + std::to_string(i), {xy(rng), xy(rng)}});
    Mission mission;
    mission.apply(c);
    INFO("trial " << trial << " m " << m << " n " << n << " p " << p);
    check_cap(mission, p);
    const Problem problem = mission.problem();
    const double opt =
        oracle::min_over(oracle::cover_table(oracle::closed_tours_per_uav(problem), n).back(), p);
    CHECK(mission.lower_bound() <= opt + 1e-9);
    CHECK(mission.cost() >= opt - 1e-6);  // straight legs: the served plan is a plan
    // CT's tree against every labelled tree with root degree <= p.
    const auto cost = [&](std::size_t a, std::size_t b) {
      if (a == n || b == n) {
        const Point d = c.destinations[a == n ? b : a].at;
        double best = std::numeric_limits<double>::infinity();
        for (const Uav& u : c.uavs)
          best = std::min(best, distance(u.pose.point(), d));
        return best;
      }
      return distance(c.destinations[a].at, c.destinations[b].at);
    };
    CHECK(mission.verify().incremental_weight ==
          Approx(oracle::lightest_tree_root_degree(n, cost, p)).epsilon(1e-9));
  }
}

TEST_CASE("capped mission: a restore rebuilds the same certificate and keeps the cap", "[cap]") {
  std::vector<std::string> ds, us;
  Mission m = capped_mission(2, 5, 40, 11, ds, us);
  std::mt19937_64 rng(5);
  int next_id = 2000;
  for (int step = 0; step < 30; ++step)
    random_change(m, rng, next_id, ds, us);
  const MissionSnapshot s = m.snapshot();
  REQUIRE(s.max_uavs == std::size_t{2});
  Mission again = Mission::restore(s, {});
  REQUIRE(again.max_uavs() == std::size_t{2});
  // CT's tree built at once and read once; the same tree as the live one.
  REQUIRE(again.ct_forest().stats().tree_reads == 1);
  REQUIRE(again.ct_forest().weight() == Approx(m.ct_forest().weight()).epsilon(1e-9));
  check_ct_differential(again, 2);
  REQUIRE(again.version() == m.version());
  REQUIRE(again.lower_bound() == Approx(m.lower_bound()).epsilon(1e-9));
  REQUIRE(again.mva_cost() == Approx(m.mva_cost()).epsilon(1e-9));
  check_cap(again, 2);
}

TEST_CASE("capped mission: verify checks the MVA forest's weight and CT's apart, ok only with both",
          "[cap]") {
  // A good capped mission passes both, each in its own field: the MVA
  // forest (maintained against rebuilt, as without a cap) and CT's tree
  // (incremental against solve_ct's); T >= W. No change can make one of
  // them fail alone, so each is failed alone in a copy of the report: ok
  // (verify_passed, what verify() sets ok from) fails and the failure is
  // named.
  std::vector<std::string> ds, us;
  Mission m = capped_mission(2, 5, 40, 3, ds, us);
  std::mt19937_64 rng(9);
  int next_id = 3000;
  for (int step = 0; step < 20; ++step)
    random_change(m, rng, next_id, ds, us);
  const VerifyReport r = m.verify();
  INFO(r.detail);
  REQUIRE(r.ok);
  REQUIRE(r.forest_weight_match);
  REQUIRE(r.ct_weight_match);
  REQUIRE(r.weight_match);
  REQUIRE(r.forest_weight == Approx(r.forest_rebuilt_weight).epsilon(1e-9));
  REQUIRE(r.incremental_weight == Approx(m.ct_forest().weight()).epsilon(1e-12));
  REQUIRE(r.forest_weight <= r.incremental_weight + 1e-9 * std::max(1.0, r.incremental_weight));
  REQUIRE(r.forest_weight < r.incremental_weight);  // the cap binds: 2 of 5 UAVs
  REQUIRE(verify_passed(r));
  REQUIRE(verify_failures(r).empty());
  VerifyReport forest_off = r;
  forest_off.forest_weight_match = false;
  CHECK_FALSE(verify_passed(forest_off));
  CHECK(verify_failures(forest_off).find("MVA forest") != std::string::npos);
  CHECK(verify_failures(forest_off).find("CT's tree") == std::string::npos);
  VerifyReport ct_off = r;
  ct_off.ct_weight_match = false;
  CHECK_FALSE(verify_passed(ct_off));
  CHECK(verify_failures(ct_off).find("CT's tree") != std::string::npos);
  CHECK(verify_failures(ct_off).find("MVA forest") == std::string::npos);
  // Without a cap there is no CT check; the MVA forest's is the certificate's.
  CreateMission c;
  c.uavs = {uav("a", 0, 0), uav("b", 900, 0)};
  c.destinations = {{"p", {100, 50}}, {"q", {800, 40}}, {"r", {450, 300}}};
  Mission plain;
  plain.apply(c);
  const VerifyReport v = plain.verify();
  CHECK(v.ok);
  CHECK(v.forest_weight_match);
  CHECK(v.ct_weight_match);
  CHECK(v.forest_weight == v.incremental_weight);
}

TEST_CASE("capped mission: bad caps name max_uavs and create nothing", "[cap][errors]") {
  for (const std::size_t bad : {std::size_t{0}, std::size_t{10001}}) {
    CreateMission c;
    c.max_uavs = bad;
    c.uavs = {uav("a", 0, 0)};
    Mission m;
    try {
      m.apply(c);
      FAIL("accepted max_uavs " << bad);
    } catch (const Error& e) {
      CHECK(e.field() == "max_uavs");
    }
    CHECK(m.uav_count() == 0);
    CHECK(m.version() == 0);
  }
  CreateMission landing;
  landing.max_uavs = 1;
  landing.uavs = {uav("a", 0, 0)};
  landing.terminals = {{"t", {10, 10}}};
  Mission m;
  try {
    m.apply(landing);
    FAIL("accepted max_uavs with landing sites");
  } catch (const Error& e) {
    CHECK(e.field() == "max_uavs");
  }
  CHECK(m.uav_count() == 0);
}

TEST_CASE("capped mission: the optimiser searches only the UAVs it may fly", "[cap]") {
  // p = 1 of two UAVs: u0 flies, far from its five destinations; u1 is
  // idle next to them. A plain search keeps u1 out of its instance; one in
  // four (seed 4 here) hands u0's route to u1 first.
  PlanJob job;
  job.max_uavs = 1;
  job.uavs = {"u0", "u1"};
  job.vehicles = {uav("u0", -5000, 0), uav("u1", 0, 0)};
  for (std::uint32_t i = 0; i < 5; ++i) {
    job.destinations.push_back(i + 10);
    job.points.push_back({100.0 * i, 50.0 * (i % 2)});
    job.priorities.push_back(1);
  }
  job.routes = {{0, 1, 2, 3, 4}, {}};
  job.headings = {{0, 0, 0, 0, 0}, {}};
  job.settled = {0, 0};
  for (const std::uint64_t seed : {1, 2, 3, 4, 5, 8}) {
    PlanSearchOptions o;
    o.seed = seed;
    o.iterations = 200;
    o.seconds = 10.0;  // the iterations end it
    const PlanSearchResult r = search_plan(job, o);
    INFO("seed " << seed);
    REQUIRE(r.routes.size() == 2);
    const bool handed = seed % 4 == 0;
    CHECK(r.routes[handed ? 0 : 1].empty());
    CHECK(r.routes[handed ? 1 : 0].size() == 5);
  }
}

TEST_CASE("capped mission: a hand-over may give the route to any idle UAV, and is offered",
          "[cap]") {
  // p = 1 of three: u0 flies far from its five destinations, u1 is idle far
  // away too, u2 idle next to them — the second idle UAV. Over the
  // hand-over turns both idle UAVs must come up, and a hand-over to u2 is
  // offered (improved) even when the search cannot better it: the five
  // stops are already in their best order.
  PlanJob job;
  job.max_uavs = 1;
  job.uavs = {"u0", "u1", "u2"};
  job.vehicles = {uav("u0", -5000, 0), uav("u1", 0, -8000), uav("u2", 0, 0)};
  for (std::uint32_t i = 0; i < 5; ++i) {
    job.destinations.push_back(i + 10);
    job.points.push_back({100.0 * i, 0.0});
    job.priorities.push_back(1);
  }
  job.routes = {{0, 1, 2, 3, 4}, {}, {}};
  job.headings = {{0, 0, 0, 0, 0}, {}, {}};
  job.settled = {0, 0, 0};
  int to_u1 = 0, to_u2 = 0;
  for (std::uint64_t seed = 4; seed <= 32; seed += 4) {
    PlanSearchOptions o;
    o.seed = seed;
    o.iterations = 50;
    o.seconds = 10.0;  // the iterations end it
    const PlanSearchResult r = search_plan(job, o);
    INFO("seed " << seed);
    REQUIRE(r.routes.size() == 3);
    CHECK(r.routes[0].empty());  // every one of these seeds is a hand-over turn
    if (!r.routes[1].empty()) ++to_u1;
    if (!r.routes[2].empty()) {
      ++to_u2;
      CHECK(r.improved);
    }
  }
  CHECK(to_u1 > 0);
  CHECK(to_u2 > 0);
}

TEST_CASE("capped mission: a full cap still inserts next to parked UAVs", "[cap]") {
  // p = 1: u0 flies a line of destinations far east; 25 UAVs are parked in
  // a grid at the origin. A destination added in the middle of the grid
  // has only parked UAVs around it: it goes into u0's route (the only one
  // that may fly), not unassigned — which would make the change serve
  // CT's routes instead of the plan (a second plan epoch).
  CreateMission c;
  c.max_uavs = 1;
  c.uavs = {uav("u0", 20000, 0)};
  for (int i = 0; i < 25; ++i)
    c.uavs.push_back(uav("p" + std::to_string(i), 40.0 * (i % 5) - 80, 40.0 * (i / 5) - 80));
  for (int i = 0; i < 8; ++i)
    c.destinations.push_back({"d" + std::to_string(i), {20000.0 + 150.0 * i, 30.0 * (i % 2)}});
  Mission m;
  m.apply(c);
  REQUIRE(m.routes({"u0"})[0].sequence.size() == 8);
  const auto epoch = m.plan_epoch();
  const ChangeResult r = m.add_destinations({{"z", {1.0, 1.0}}});
  CHECK(m.plan_epoch() == epoch + 1);  // the add's own, no fallback
  CHECK(m.unassigned().empty());
  CHECK(r.changed_uavs == std::vector<std::string>{"u0"});
  CHECK(m.routes({"u0"})[0].sequence.size() == 9);
  const VerifyReport v = m.verify();
  INFO(v.detail);
  CHECK(v.ok);
}
