// The live plan under tight ranges serves as much priority as a plan made
// from scratch: after a stream of changes, whose repairs are greedy (first
// come, first served within the ranges), a fixed number of the optimiser's
// searches (search_plan, handed back with apply_plan as the server's
// optimiser does) bring the served priority to the exact optimum's on small
// straight-leg missions, and to at least `best`'s from scratch on a mission
// of Dubins UAVs. Searches run by iteration counts, never by the clock, so
// every run is the same.
#include <catch2/catch.hpp>

#include <random>

#include "core/best.hpp"
#include "incremental/mission.hpp"
#include "incremental/plan_search.hpp"
#include "tests/oracle/fleet_objective.hpp"

using namespace uavroute;

namespace {

Uav uav(const std::string& id, Point p, double r, double range, double speed) {
  Uav u{id, {p.x, p.y, 0.0}, r, 0.0, std::nullopt};
  u.speed = speed;
  u.max_length = range;
  return u;
}

// What the server's optimiser does, `calls` times: a job, a search without
// the mission, the result handed back (kept only if better).
void optimise(Mission& m, int calls, std::uint64_t iterations) {
  for (int c = 0; c < calls; ++c) {
    const PlanJob job = m.plan_job();
    if (job.destinations.empty()) return;
    PlanSearchOptions o;
    o.seconds = 0.0;  // no deadline: the iteration count alone
    o.iterations = iterations;
    o.seed = static_cast<std::uint64_t>(c) + 1;
    o.warm = c > 0;
    const PlanSearchResult r = search_plan(job, o);
    if (r.improved) m.apply_plan(job, r.routes, r.headings);
  }
}

double served_priority(const Mission& m) {
  double s = 0.0;
  for (const Destination& d : m.problem().destinations)
    s += d.priority;
  for (const MissionUnassigned& x : m.unassigned())
    s -= x.priority;
  return s;
}

void check_valid(Mission& m) {
  const VerifyReport report = m.verify();
  INFO(report.detail);
  REQUIRE(report.ok);
  REQUIRE(report.within_ranges);
}

}  // namespace

TEST_CASE("live plan: after the optimiser, the exact optimum's priority on small missions",
          "[incremental][fleet][priority]") {
  int optimal = 0, cases = 0, below_before = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    INFO("seed " << seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> c(0, 1000), unit(0, 1);
    const auto kind = seed % 2 == 1 ? ObjectiveKind::makespan : ObjectiveKind::total;
    std::vector<Uav> fleet;
    for (std::uint64_t k = 0; k < 1 + seed % 3; ++k) {
      fleet.push_back(uav("u" + std::to_string(k), {c(rng), c(rng)}, 0.0, 900 + 1200 * unit(rng),
                          1 + 2 * unit(rng)));
    }
    Mission m;
    m.apply(CreateMission{fleet, {}, kind});
    // The stream: destinations arrive one by one, each placed greedily.
    for (std::uint64_t i = 0; i < 5 + seed % 4; ++i) {
      Destination d{"d" + std::to_string(i), {c(rng), c(rng)}};
      d.priority = static_cast<std::uint32_t>(1 + rng() % 3);
      m.add_destinations({d});
    }
    const oracle::FleetOptimum best =
        oracle::exact_fleet_objective(oracle::fleet_case(m.problem()), kind);
    const double before = served_priority(m);
    below_before += before < best.priority ? 1 : 0;
    optimise(m, 12, 300);
    check_valid(m);
    const double after = served_priority(m);
    CHECK(after >= before);                     // the optimiser never serves less
    CHECK(after <= best.priority + 1e-9);       // nor more than any plan can
    optimal += after == best.priority ? 1 : 0;  // priorities are whole numbers
    ++cases;
  }
  // The stream alone leaves the optimum's priority unserved on many of
  // them (what this test is about); the optimiser reaches it on ≥ 95%, the
  // target of `best` against the same oracle (docs/benchmarks.md).
  CHECK(below_before >= 10);
  CHECK(optimal >= 57);
  CHECK(cases == 60);
}

TEST_CASE("live plan: Dubins UAVs with tight ranges serve at least best's priority",
          "[incremental][fleet][priority]") {
  // 4 UAVs (radii 60-100 m) at 2 bases in an 8 km square; ranges of 10 km
  // leave about half of 120 destinations out. 60 at creation, 60 streamed
  // in while the UAVs fly and their ranges shrink by what they flew.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> c(0, 8000);
  const std::vector<Point> bases{{c(rng), c(rng)}, {c(rng), c(rng)}};
  std::vector<Uav> fleet;
  for (int k = 0; k < 4; ++k) {
    fleet.push_back(uav("u" + std::to_string(k), bases[k % 2], 60.0 + 20.0 * (k % 3), 10000.0,
                        12.0 + 3.0 * (k % 3)));
  }
  int next = 0;
  const auto destination = [&] {
    Destination d{"d" + std::to_string(next++), {c(rng), c(rng)}};
    d.priority = static_cast<std::uint32_t>(1 + rng() % 3);
    return d;
  };
  std::vector<Destination> first;
  for (int i = 0; i < 60; ++i)
    first.push_back(destination());
  Mission m;
  m.apply(CreateMission{fleet, first, ObjectiveKind::makespan});
  std::vector<double> range(fleet.size(), 10000.0);
  for (int step = 0; step < 60; ++step) {
    m.add_destinations({destination()});
    // UAV step % 4 flies 150 m towards its first stop.
    const std::size_t k = static_cast<std::size_t>(step) % fleet.size();
    const MissionRoute r = m.routes({fleet[k].id})[0];
    const Problem p = m.problem();
    const Uav& u = p.uavs[k];
    Point target = u.home_pose().point();
    for (const Destination& d : p.destinations) {
      if (!r.sequence.empty() && d.id == r.sequence[0]) target = d.at;
    }
    const double gap = std::hypot(target.x - u.pose.x, target.y - u.pose.y);
    if (gap < 200.0) continue;
    const double f = 150.0 / gap;
    const Pose pose{u.pose.x + f * (target.x - u.pose.x), u.pose.y + f * (target.y - u.pose.y),
                    std::atan2(target.y - u.pose.y, target.x - u.pose.x)};
    range[k] -= 150.0;
    m.update_uav(u.id, pose, {}, range[k]);
  }
  check_valid(m);
  REQUIRE(m.unassigned_count() > 20);  // the ranges do leave destinations out
  const double streamed = served_priority(m);
  optimise(m, 24, 400);
  check_valid(m);
  const double live = served_priority(m);
  BestOptions o;
  o.time_limit = 0.0;  // no deadline: the iteration count alone
  o.iterations = 3000;
  const Problem p = m.problem();
  const Solution best = solve_best(p, o);
  double from_scratch = 0.0;
  for (const Destination& d : p.destinations)
    from_scratch += d.priority;
  for (const Unassigned& x : best.unassigned)
    from_scratch -= p.destinations[x.destination].priority;
  INFO("streamed " << streamed << ", after the optimiser " << live << ", best " << from_scratch);
  CHECK(live >= streamed);
  // At least best's, within 2% (a heuristic against a heuristic).
  CHECK(live >= 0.98 * from_scratch);
}
