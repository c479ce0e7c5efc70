// The served plan: its local repairs against brute force, its exchange with
// the optimiser, and memory that stays proportional to the mission.
#include <catch2/catch.hpp>

#include <random>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "incremental/mission.hpp"
#include "incremental/plan_route.hpp"
#include "incremental/plan_search.hpp"

using namespace uavroute;

namespace {

// A forest with one UAV and n destinations, and a route over them flown
// with free headings.
struct Fixture {
  IncrementalForest forest;
  Uav uav;
  PlanRoute route;
  std::vector<VertexId> dests;

  Fixture(std::uint64_t seed, double radius, int n) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 20.0 * std::max(radius, 10.0));
    std::uniform_real_distribution<double> h(-kPi, kPi);
    uav = {"u", {u(rng), u(rng), h(rng)}, radius, 0.0, Pose{u(rng), u(rng), 0.0}};
    forest.insert(uav.pose.point(), true);
    for (int i = 0; i < n; ++i)
      dests.push_back(forest.insert({u(rng), u(rng)}, false));
    route.stops = dests;
    RouteFlyer(forest, uav).fly(route);
  }
  std::vector<Angle> headings(const PlanRoute& r) const {
    std::vector<Angle> out;
    for (std::size_t i = 0; i < r.stops.size(); ++i)
      out.push_back(r.legs[i].arrival_heading);
    return out;
  }
  // The route flown from scratch with its own order and headings.
  PlanRoute again(const PlanRoute& r) const {
    PlanRoute x{r.stops, {}, 0.0};
    RouteFlyer(forest, uav).fly(x, headings(r));
    return x;
  }
};

}  // namespace

TEST_CASE("plan: an insertion's delta is the route's real length change", "[incremental][plan]") {
  for (double radius : {0.0, 5.0, 40.0}) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      Fixture f(seed, radius, 6);
      const RouteFlyer flyer(f.forest, f.uav);
      const VertexId z = f.forest.insert(
          {37.0 * static_cast<double>(seed % 7), 11.0 * static_cast<double>(seed % 5)}, false);
      for (std::size_t g = 0; g <= f.route.stops.size(); ++g) {
        const Insertion at = flyer.insertion(f.route, g, z);
        PlanRoute r = f.route;
        flyer.insert(r, z, at);
        INFO("r " << radius << " seed " << seed << " gap " << g);
        CHECK(r.length == Approx(f.route.length + at.delta).margin(1e-9));
        // The legs it wrote are what flying the route again gives.
        const PlanRoute x = f.again(r);
        CHECK(x.length == Approx(r.length).epsilon(1e-12).margin(1e-9));
        // Never worse than arriving with the free heading.
        Pose p = flyer.departure(f.route, g);
        const Leg in = fly_free(p, f.forest.position(z), radius, z);
        PlanRoute free = f.route;
        free.stops.insert(free.stops.begin() + static_cast<std::ptrdiff_t>(g), z);
        std::vector<Angle> hs = f.headings(f.route);
        hs.insert(hs.begin() + static_cast<std::ptrdiff_t>(g), in.arrival_heading);
        flyer.fly(free, hs);
        CHECK(at.delta <= free.length - f.route.length + 1e-9);
      }
    }
  }
}

TEST_CASE("plan: an insertion's straight bound is below its delta at every gap",
          "[incremental][plan]") {
  // What the cheapest insertion prunes by: no gap can cost less than its
  // bound, whatever the route's headings (flown free, then at random ones).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> h(-kPi, kPi);
  for (double radius : {0.0, 5.0, 40.0}) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      Fixture f(seed, radius, 6);
      const RouteFlyer flyer(f.forest, f.uav);
      std::vector<Angle> random(f.route.stops.size());
      for (Angle& a : random)
        a = h(rng);
      PlanRoute turned = f.route;
      flyer.fly(turned, random);
      const VertexId z = f.forest.insert(
          {41.0 * static_cast<double>(seed % 9), 13.0 * static_cast<double>(seed % 4)}, false);
      for (const PlanRoute* r : {&f.route, &turned}) {
        for (std::size_t g = 0; g <= r->stops.size(); ++g) {
          INFO("r " << radius << " seed " << seed << " gap " << g);
          CHECK(flyer.insertion_bound(*r, g, z) <= flyer.insertion(*r, g, z).delta);
        }
      }
    }
  }
}

TEST_CASE("plan: the straight bound holds at the coordinate limit and for near duplicates",
          "[incremental][plan]") {
  // Near 1e7 m a Dubins leg to a point within ~1e-12 of the coordinates of
  // its start is flown as no leg at all, and the turning circles' centres
  // round at that scale: the bound must give that much away.
  const double far = 1e7;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-3e-5, 3e-5);
  for (double radius : {0.0, 15.0, 300.0}) {
    for (int trial = 0; trial < 40; ++trial) {
      IncrementalForest forest;
      Uav uav{"u", {far - 200.0, far, 0.0}, radius, 0.0, Pose{far - 200.0, far, 0.0}};
      forest.insert(uav.pose.point(), true);
      PlanRoute route;
      route.stops = {forest.insert({far - 100.0, far}, false), forest.insert({far, far}, false)};
      const RouteFlyer flyer(forest, uav);
      flyer.fly(route, {0.0, 0.0});
      // Next to a stop (the first trial exactly 1e-5 m after the first).
      const Point near = trial % 2 == 0 ? Point{far - 100.0, far} : Point{far, far};
      const Point z_at = trial == 0 ? Point{far - 100.0 + 1e-5, far}
                                    : Point{near.x + jitter(rng), near.y + jitter(rng)};
      const VertexId z = forest.insert(z_at, false);
      for (std::size_t g = 0; g <= route.stops.size(); ++g) {
        INFO("r " << radius << " trial " << trial << " gap " << g);
        CHECK(flyer.insertion_bound(route, g, z) <= flyer.insertion(route, g, z).delta);
      }
    }
  }
}

TEST_CASE("plan: a removal's gain is the route's real length change", "[incremental][plan]") {
  for (double radius : {0.0, 8.0}) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      Fixture f(seed, radius, 7);
      const RouteFlyer flyer(f.forest, f.uav);
      for (std::size_t i = 0; i < f.route.stops.size(); ++i) {
        PlanRoute r = f.route;
        const Length gain = flyer.removal_gain(r, i);
        flyer.remove(r, i);
        CHECK(r.length == Approx(f.route.length - gain).margin(1e-9));
        CHECK(f.again(r).length == Approx(r.length).epsilon(1e-12).margin(1e-9));
        // The other stops keep their arrival headings.
        for (std::size_t k = 0; k < r.stops.size(); ++k) {
          const std::size_t old = k < i ? k : k + 1;
          CHECK(r.legs[k].arrival_heading == f.route.legs[old].arrival_heading);
        }
      }
    }
  }
}

TEST_CASE("plan: a pose report re-flies the first leg and nothing else", "[incremental][plan]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 3000.0);
  Mission m;
  m.add_uav({"a", {0, 0, 0}, 40, 0, {}});
  m.add_uav({"b", {3000, 3000, 1}, 60, 0, {}});
  std::vector<Destination> batch;
  for (int i = 0; i < 80; ++i)
    batch.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
  m.add_destinations(batch);
  m.improve(30.0, 8);
  for (int step = 0; step < 50; ++step) {
    const auto before = m.routes();
    const ChangeResult c = m.update_uav("a", {step * 0.01, step * 0.015, 0.2 + step * 0.01});
    CHECK(c.changed_uavs == std::vector<std::string>{"a"});
    const auto after = m.routes();
    CHECK(after[1].legs.size() == before[1].legs.size());
    for (std::size_t i = 0; i < after[1].legs.size(); ++i)
      CHECK(after[1].legs[i].length == before[1].legs[i].length);
    REQUIRE(after[0].sequence == before[0].sequence);
    for (std::size_t i = 1; i + 1 < after[0].legs.size(); ++i)
      CHECK(after[0].legs[i].length == before[0].legs[i].length);
  }
  CHECK(m.verify().ok);
}

TEST_CASE("plan: an optimised plan is served only for its own state", "[incremental][plan]") {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 2000.0);
  Mission m;
  m.add_uav({"a", {0, 0, 0}, 30, 0, {}});
  m.add_uav({"b", {2000, 0, 0}, 30, 0, {}});
  std::vector<Destination> batch;
  for (int i = 0; i < 60; ++i)
    batch.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
  m.add_destinations(batch);
  const PlanJob job = m.plan_job();
  PlanSearchOptions o;
  o.seconds = 0.2;
  const PlanSearchResult r = search_plan(job, o);
  REQUIRE(r.improved);
  // A plan that drops a destination, or serves one twice, is refused.
  auto dropped = r.routes;
  auto dropped_h = r.headings;
  for (std::size_t v = 0; v < dropped.size(); ++v) {
    if (!dropped[v].empty()) {
      dropped[v].pop_back();
      dropped_h[v].pop_back();
      break;
    }
  }
  CHECK(m.apply_plan(job, dropped, dropped_h).changed_uavs.empty());
  auto twice = r.routes;
  auto twice_h = r.headings;
  twice[0].push_back(twice[1].empty() ? twice[0].front() : twice[1].front());
  twice_h[0].push_back(0.0);
  CHECK(m.apply_plan(job, twice, twice_h).changed_uavs.empty());
  // After changes of the destinations the plan is rebased on the state:
  // what left is dropped, what came is inserted, and it is served only if
  // better than the plan served now; every destination once, verify ok.
  Mission other = Mission::restore(m.snapshot(), {});
  const PlanJob job_other = other.plan_job();
  const PlanSearchResult r_other = search_plan(job_other, o);
  REQUIRE(r_other.improved);
  other.add_destinations({{"new", {5, 5}}, {"new2", {1900, 1800}}});
  other.remove_destinations({"d3", "d17"});
  const double served_other = other.cost();
  const ChangeResult rebased = other.apply_plan(job_other, r_other.routes, r_other.headings);
  CHECK_FALSE(rebased.changed_uavs.empty());
  CHECK(other.cost() < served_other);
  const VerifyReport vr = other.verify();
  INFO(vr.detail);
  CHECK(vr.ok);
  std::size_t stops = 0;
  for (const MissionRoute& route : other.routes())
    stops += route.sequence.size();
  CHECK(stops == other.destination_count());
  // A plan that is no better than what is served is not rebased onto it.
  const PlanJob stale = other.plan_job();
  other.add_destinations({{"new3", {100, 100}}});
  const std::vector<MissionRoute> kept = other.routes();
  std::vector<std::vector<std::uint32_t>> empty_routes(stale.routes.size());
  std::vector<std::vector<Angle>> empty_headings(stale.routes.size());
  CHECK(other.apply_plan(stale, empty_routes, empty_headings).changed_uavs.empty());
  const std::vector<MissionRoute> after = other.routes();
  REQUIRE(after.size() == kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    CHECK(after[i].sequence == kept[i].sequence);
    CHECK(after[i].length == kept[i].length);
  }
  CHECK(other.verify().ok);
  // For its own state it is served, with a new version, and verifies.
  const auto version = m.version();
  const double before = m.cost();
  const ChangeResult c = m.apply_plan(job, r.routes, r.headings);
  CHECK_FALSE(c.changed_uavs.empty());
  CHECK(c.version == version + 1);
  CHECK(m.cost() < before);
  CHECK(m.cost() == Approx(r.cost).epsilon(1e-9));
  CHECK(m.verify().ok);
  // A pose report since the job was taken still lets it apply (first legs
  // are flown from the new pose).
  const PlanJob job2 = m.plan_job();
  const PlanSearchResult r2 = search_plan(job2, o);
  m.update_uav("a", {0.3, 0.2, 0.01});
  if (r2.improved) m.apply_plan(job2, r2.routes, r2.headings);
  CHECK(m.verify().ok);
}

TEST_CASE("plan: memory stays proportional to what is live", "[incremental][plan]") {
  // A UAV that keeps moving far is a new forest vertex each time.
  Mission m;
  m.add_uav({"a", {0, 0, 0}, 20, 0, {}});
  std::vector<Destination> batch;
  for (int i = 0; i < 50; ++i)
    batch.push_back({"d" + std::to_string(i), {100.0 * (i % 10), 100.0 * (i / 10)}});
  m.add_destinations(batch);
  std::size_t most = 0;
  for (int step = 0; step < 5000; ++step) {
    m.update_uav("a", {5.0 * (step % 200), 3.0 * (step % 150), 0.1});
    most = std::max(most, m.vertex_slots());
  }
  CHECK(most <= 2 * 51 + 1024 + 2);
  CHECK(m.verify().ok);
}
