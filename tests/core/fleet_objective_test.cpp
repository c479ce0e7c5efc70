// Fleets that share the work: the makespan objective, ranges, speeds and
// priorities in `best`, against the exact optimum of small instances
// (tests/oracle/fleet_objective.hpp), and the certified bound of each
// objective never above that optimum.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "core/best_search.hpp"
#include "core/error.hpp"
#include "core/fleet_plan.hpp"
#include "core/optimiser.hpp"
#include "tests/oracle/fleet_objective.hpp"

using namespace uavroute;

namespace {

// m UAVs at 1–3 bases (a base per UAV when `bases` is m), n destinations in
// a 1 km square; speeds 1–3 m/s when `speeds`; ranges that cut some
// destinations off when `ranges`; priorities 1–3 when `priorities`.
Problem fleet_problem(std::mt19937_64& rng, std::size_t m, std::size_t n, std::size_t bases,
                      bool speeds, bool ranges, bool priorities) {
  std::uniform_real_distribution<double> u(0.0, 1000.0), s(1.0, 3.0), r(900.0, 2600.0);
  std::vector<Pose> base;
  for (std::size_t b = 0; b < bases; ++b)
    base.push_back({u(rng), u(rng), 0.0});
  Problem p;
  for (std::size_t k = 0; k < m; ++k) {
    Uav uav{"u" + std::to_string(k), base[k % bases], 0.0, 0.0, std::nullopt};
    if (speeds) uav.speed = s(rng);
    if (ranges) uav.max_length = r(rng);
    p.uavs.push_back(uav);
  }
  for (std::size_t k = 0; k < n; ++k) {
    Destination d{"d" + std::to_string(k), {u(rng), u(rng)}};
    if (priorities) d.priority = static_cast<std::uint32_t>(1 + rng() % 3);
    p.destinations.push_back(d);
  }
  return p;
}

// Every destination in one route or unassigned, never both; every route
// within its range unless it is range short (then empty); times = length
// / speed; the cost the objective's value. Returns the priority served.
double check_plan(const Problem& p, const Solution& s) {
  std::vector<int> seen(p.destinations.size(), 0);
  double served = 0.0, longest = 0.0, total = 0.0;
  for (const Route& r : s.routes) {
    const Uav& u = p.uavs[r.uav];
    REQUIRE(r.legs.size() == r.sequence.size() + 1);
    if (u.max_length && !r.range_short) REQUIRE(r.length <= *u.max_length + 1e-9);
    if (r.range_short) REQUIRE(r.sequence.empty());
    REQUIRE(r.time == Approx(r.length / u.speed));
    for (std::size_t d : r.sequence) {
      ++seen[d];
      served += p.destinations[d].priority;
    }
    longest = std::max(longest, r.time);
    total += r.length;
  }
  for (const Unassigned& x : s.unassigned) {
    REQUIRE(x.reason == "range");
    ++seen[x.destination];
  }
  for (int k : seen)
    REQUIRE(k == 1);
  REQUIRE(s.cost == Approx(p.objective == ObjectiveKind::makespan ? longest : total));
  return served;
}

}  // namespace

TEST_CASE("makespan objective: delta matches the recomputed value", "[fleet]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<SearchVehicle> vs(3);
  for (std::size_t v = 0; v < 3; ++v)
    vs[v].speed = 1.0 + static_cast<double>(v);
  const SearchInstance inst(vs, {{1, 2}}, Objective(ObjectiveKind::makespan));
  const Objective& o = inst.objective();
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<double> before = {u(rng), u(rng), u(rng)};
    std::vector<double> after = before;
    const std::size_t a = rng() % 3, b = (a + 1 + rng() % 2) % 3;
    after[a] = u(rng), after[b] = u(rng);
    REQUIRE(o.delta(before, a, after[a], b, after[b]) ==
            Approx(o.value(after) - o.value(before)).margin(1e-9));
    double most = 0.0, sum = 0.0;
    for (std::size_t v = 0; v < 3; ++v)
      most = std::max(most, after[v] * 3.0 / vs[v].speed), sum += after[v];
    REQUIRE(o.value(after) == Approx(most + Objective::kTieBreak * sum));
  }
}

TEST_CASE("best against the exact fleet optimum: makespan, total, ranges, priorities",
          "[fleet][oracle]") {
  std::mt19937_64 rng(13);
  int trials = 0, same_priority = 0;
  double ratio_sum = 0.0, worst = 1.0;
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t m = 1 + trial % 3, n = 4 + static_cast<std::size_t>(trial) % 6;
    const std::size_t bases = 1 + static_cast<std::size_t>(trial / 3) % m;
    const bool ranges = trial % 2 == 1, priorities = trial % 4 == 3;
    Problem p = fleet_problem(rng, m, n, bases, trial % 3 == 0, ranges, priorities);
    p.objective = trial % 5 == 4 ? ObjectiveKind::total : ObjectiveKind::makespan;
    INFO("trial " << trial << " m " << m << " n " << n);
    BestSearchOptions o;
    o.time_limit = 0.0;
    o.iterations = 300;
    const Solution s = best_search(p, o);
    const double served = check_plan(p, s);
    const oracle::FleetOptimum opt =
        oracle::exact_fleet_objective(oracle::fleet_case(p), p.objective);
    REQUIRE(served <= opt.priority + 1e-9);
    REQUIRE(s.lower_bound <= opt.value * (1.0 + 1e-9) + 1e-9);
    ++trials;
    if (served < opt.priority - 1e-9) continue;
    ++same_priority;
    REQUIRE(s.cost >= opt.value * (1.0 - 1e-9) - 1e-9);  // nothing beats the optimum
    const double ratio = opt.value > 0.0 ? s.cost / opt.value : 1.0;
    ratio_sum += ratio;
    worst = std::max(worst, ratio);
  }
  INFO("served the optimum's priority " << same_priority << "/" << trials << ", mean ratio "
                                        << ratio_sum / same_priority << ", worst " << worst);
  REQUIRE(same_priority >= 0.95 * trials);
  REQUIRE(ratio_sum / same_priority <= 1.05);
  REQUIRE(worst <= 1.2);
}

TEST_CASE("makespan spreads the work: every UAV of one base flies", "[fleet]") {
  std::mt19937_64 rng(21);
  Problem p = fleet_problem(rng, 5, 50, 1, false, false, false);
  p.objective = ObjectiveKind::makespan;
  BestSearchOptions o;
  o.time_limit = 0.0;
  o.iterations = 2000;
  const Solution s = best_search(p, o);
  check_plan(p, s);
  std::size_t flying = 0;
  for (const Route& r : s.routes)
    flying += r.sequence.empty() ? 0 : 1;
  REQUIRE(flying == 5);
  REQUIRE(s.lower_bound > 0.0);
  REQUIRE(s.cost >= s.lower_bound);
  p.objective = ObjectiveKind::total;  // the chapter's objective: one UAV flies it all
  const Solution t = best_search(p, o);
  REQUIRE(t.cost <= total_length(s.routes) + 1e-9);
}

TEST_CASE("makespan spreads the work: ten UAVs of one base all fly", "[fleet]") {
  // Ten destinations evenly on a circle of 1 km around the base of ten
  // UAVs: any UAV with two of them flies at least 2 · 1000 + 618 m, so the
  // optimum (2,000 m, the round trip bound) gives each UAV one. The search
  // starts with all of them on u0: more idle UAVs than the instance's
  // nearest-vehicle lists hold (4, the same for every destination at a
  // shared base), which must still be offered work.
  std::vector<SearchVehicle> vehicles(10);
  std::vector<Point> points;
  for (int k = 0; k < 10; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 10.0;
    points.push_back({1000.0 * std::cos(a), 1000.0 * std::sin(a)});
  }
  const SearchInstance inst(vehicles, points, Objective(ObjectiveKind::makespan));
  StartPlan start;
  start.routes.assign(10, {});
  for (std::uint32_t d = 0; d < 10; ++d)
    start.routes[0].push_back(d);
  OptimiserOptions o;
  o.time_limit = 0.0;
  o.iterations = 2000;
  const OptimiserResult r = optimise_plan(inst, start, o);
  std::size_t flying = 0;
  double longest = 0.0;
  for (const Route& route : r.routes) {
    flying += route.sequence.empty() ? 0 : 1;
    longest = std::max(longest, route.length);
  }
  CHECK(flying == 10);
  CHECK(longest == Approx(2000.0));
}

TEST_CASE("makespan with ranges: a plan whose low-priority stops decide the room", "[fleet]") {
  // Three bases, ranges, priorities 1-3: the optimum moves the two western
  // stops (priorities 2 and 1) to u1, whose range then has no room for d5
  // (priority 3), which goes to the slow u2. Inserting by priority always
  // put d5 into u1 first and left the western stops to u0 (1.39 × the
  // optimum whatever the seed).
  Problem p;
  p.objective = ObjectiveKind::makespan;
  const double uavs[3][4] = {{960, 812, 2.90, 2035}, {178, 357, 2.73, 1446}, {930, 10, 1.37, 2354}};
  for (int k = 0; k < 3; ++k) {
    Uav u{"u" + std::to_string(k), {uavs[k][0], uavs[k][1], 0.0}, 0.0, 0.0, std::nullopt};
    u.speed = uavs[k][2];
    u.max_length = uavs[k][3];
    p.uavs.push_back(u);
  }
  const double dests[8][3] = {{93, 618, 2},  {81, 693, 1}, {641, 674, 1}, {844, 267, 1},
                              {955, 615, 3}, {585, 24, 3}, {453, 233, 3}, {451, 212, 2}};
  for (int i = 0; i < 8; ++i) {
    Destination d{"d" + std::to_string(i), {dests[i][0], dests[i][1]}};
    d.priority = static_cast<std::uint32_t>(dests[i][2]);
    p.destinations.push_back(d);
  }
  const oracle::FleetOptimum opt =
      oracle::exact_fleet_objective(oracle::fleet_case(p), p.objective);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    BestSearchOptions o;
    o.time_limit = 0.0;
    o.iterations = 500;
    o.seed = seed;
    const Solution s = best_search(p, o);
    REQUIRE(check_plan(p, s) == Approx(opt.priority));
    CHECK(s.cost <= 1.05 * opt.value);
  }
}

TEST_CASE("ranges: a destination out of reach is unassigned, a short range flies home", "[fleet]") {
  Problem p;
  p.uavs.push_back({"a", {0, 0, 0}, 0.0, 0.0, std::nullopt});
  p.uavs.back().max_length = 250.0;
  p.uavs.push_back({"b", {0, 0, 0}, 0.0, 0.0, Pose{500, 0, 0}});
  p.uavs.back().max_length = 100.0;  // home 500 m away: range short
  p.destinations.push_back({"near", {100, 0}});
  p.destinations.push_back({"far", {0, 400}});
  for (ObjectiveKind k : {ObjectiveKind::total, ObjectiveKind::makespan}) {
    p.objective = k;
    BestSearchOptions o;
    o.time_limit = 0.0;
    o.iterations = 100;
    const Solution s = best_search(p, o);
    check_plan(p, s);
    REQUIRE(s.unassigned.size() == 1);
    CHECK(s.unassigned[0].destination == 1);
    bool short_seen = false;
    for (const Route& r : s.routes) {
      if (r.uav == 1) {
        REQUIRE(r.range_short);
        REQUIRE(r.length == Approx(500.0));
        short_seen = true;
      } else {
        REQUIRE(r.sequence == std::vector<std::size_t>{0});
      }
    }
    REQUIRE(short_seen);
  }
}

TEST_CASE("Dubins routes keep their ranges as flown", "[fleet]") {
  std::mt19937_64 rng(33);
  for (int trial = 0; trial < 8; ++trial) {
    Problem p = fleet_problem(rng, 2, 8, 1, false, true, trial % 2 == 0);
    for (Uav& u : p.uavs)
      u.turn_radius = 60.0;
    p.objective = trial % 2 == 0 ? ObjectiveKind::makespan : ObjectiveKind::total;
    BestSearchOptions o;
    o.time_limit = 0.0;
    o.iterations = 200;
    check_plan(p, best_search(p, o));
  }
}

TEST_CASE("fleet fields: bad values are errors naming the field", "[fleet]") {
  Problem p;
  p.uavs.push_back({"a", {0, 0, 0}, 0.0, 0.0, std::nullopt});
  p.destinations.push_back({"d", {1, 1}});
  const auto field = [&](const Problem& q) {
    try {
      validate(q);
    } catch (const Error& e) {
      return e.field();
    }
    return std::string("none");
  };
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL, 1e5}) {
    Problem q = p;
    q.uavs[0].speed = bad;
    REQUIRE(field(q) == "uavs[0].speed");
  }
  for (double bad : {-1.0, std::nan(""), HUGE_VAL}) {
    Problem q = p;
    q.uavs[0].max_length = bad;
    REQUIRE(field(q) == "uavs[0].max_length");
  }
  Problem q = p;
  q.destinations[0].priority = 2'000'000;
  REQUIRE(field(q) == "destinations[0].priority");
  q = p;
  q.uavs[0].max_length = 0.0;  // allowed: the UAV stays home
  q.destinations[0].priority = 0;
  REQUIRE(field(q) == "none");
}
