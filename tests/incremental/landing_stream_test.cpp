// A long stream on a small landing mission, checked after every change:
// the certificate's kept instance against the one rebuilt from the state,
// the kept indexed trees against fresh ones and their definition, and
// verify (every re-flown fallback against a fresh flight).
#include <catch2/catch.hpp>

#include <random>

#include "core/cf_local_index.hpp"
#include "incremental/mission.hpp"
#include "tests/core/cf_index_oracle.hpp"
#include "tests/incremental/landing_fixture.hpp"

using namespace uavroute;
using namespace uavroute::landing_test;

TEST_CASE("landing mission: the instance kept change by change is the one rebuilt from the state",
          "[landing]") {
  // A long stream on a small mission — destinations added, cancelled and
  // visited, UAVs re-anchored, sites added and removed, a restart — so that
  // the vertices are also renumbered (a compaction): after every change the
  // certificate's instance equals the one built afresh from the mission,
  // and verify holds (every re-flown fallback equals a fresh flight).
  Mission::Options options;
  options.landing_anchor_slack = 0.0;
  Mission m(options);
  std::mt19937 rng(33);
  CreateMission c = landing_create(rng, 3, 1000.0, 15.0, 30);
  std::uniform_real_distribution<double> coord(0.0, 1000.0);
  m.apply(c);
  std::uint64_t layout = m.plan_job().layout;
  bool renumbered = false;
  int next = 0, indexed = 0;
  for (int step = 0; step < 6000; ++step) {
    const std::vector<MissionRoute> routes = m.routes();
    const MissionRoute& r = routes[rng() % routes.size()];
    const int kind = static_cast<int>(rng() % 10);
    if (kind <= 3 || m.destination_count() < 10) {
      m.add_destinations({{"n" + std::to_string(next++), {coord(rng), coord(rng)}}});
    } else if (kind <= 7 && !r.sequence.empty()) {
      m.remove_destinations({r.sequence[rng() % r.sequence.size()]});
    } else if (kind == 8) {
      std::vector<std::string> visited;
      if (!r.sequence.empty()) visited.push_back(r.sequence.front());
      m.update_uav(r.uav, {coord(rng), coord(rng), 0.5}, visited);
    } else if (m.free_terminals() > 0) {
      m.remove_terminals({r.end});
      m.add_terminals({{"s" + std::to_string(next++), {coord(rng), coord(rng)}}});
    }
    if (step == 3000) m = Mission::restore(m.snapshot(), options);
    renumbered = renumbered || m.plan_job().layout > layout;
    layout = m.plan_job().layout;
    INFO("step " << step);
    REQUIRE(m.landing_forest().instance() == m.landing_instance_rebuilt());
    // The indexed trees kept with every forest (a local step's, or built
    // beside a solve or a repair): the ones built afresh, and as defined.
    const LandingForest& lf = m.landing_forest();
    REQUIRE((lf.empty() || lf.local_index().valid));
    if (lf.local_index().valid) {
      ++indexed;
      REQUIRE(lf.local_index() == cf_local_index(lf.instance().points, lf.forest()));
      cf_test::require_index_of(lf.instance().points, lf.forest(), lf.local_index());
    }
    // The fallbacks re-flown where their trees changed against CF's routes
    // flown afresh (verify compares every UAV's order and length), and the
    // rest of verify, after every change.
    const VerifyReport v = m.verify();
    INFO(v.detail);
    REQUIRE(v.mva_cache_match);
    REQUIRE(v.ok);
  }
  CHECK(renumbered);  // the vertices were renumbered on the way
  CHECK(indexed > 0);
}
