// What verify does when a check fails: the served state made inconsistent
// on purpose (no valid change can), verify reports it, names the check,
// replaces the state with one rebuilt from scratch, and the replacement
// passes every check, serves every destination once and keeps the version
// (the server publishes it as a version of its own:
// tests/server/version_log_test.cpp). A mission returning home (MVA) and
// one with landing sites (CF).
#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "incremental/mission.hpp"
#include "tests/incremental/mission_test_access.hpp"

using namespace uavroute;

namespace {

CreateMission random_mission(unsigned seed, bool landing) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> c(0.0, 1000.0);
  CreateMission m;
  for (int i = 0; i < 3; ++i) {
    Uav u;
    u.id = "u" + std::to_string(i);
    u.pose = {c(rng), c(rng), 0.0};
    u.turn_radius = 25.0;
    m.uavs.push_back(u);
    if (landing) m.terminals.push_back({"t" + std::to_string(i), {c(rng), c(rng)}});
  }
  for (int i = 0; i < 40; ++i)
    m.destinations.push_back({"d" + std::to_string(i), {c(rng), c(rng)}});
  return m;
}

}  // namespace

TEST_CASE("mission: a served route that is not its flight fails verify and is replaced",
          "[incremental][verify]") {
  for (const bool landing : {false, true}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      INFO("landing " << landing << " seed " << seed);
      Mission mission;
      mission.apply(random_mission(seed, landing));
      mission.add_destinations({{"late", {500.0, 500.0}}});
      const std::uint64_t version = mission.version();
      REQUIRE(mission.verify().ok);
      MissionTestAccess::lengthen_served_route(mission, "u1", 10.0);
      const VerifyReport bad = mission.verify();
      CHECK_FALSE(bad.ok);
      CHECK_FALSE(bad.plan_flown_match);
      CHECK(bad.replaced);
      CHECK(bad.detail.find("served route of u1 differs from a fresh flight of it") !=
            std::string::npos);
      // The replacement: every check passes, nothing replaced again, every
      // destination served once, the version kept for the server to raise.
      const VerifyReport again = mission.verify();
      INFO(again.detail);
      CHECK(again.ok);
      CHECK_FALSE(again.replaced);
      CHECK(mission.version() == version);
      std::multiset<std::string> served;
      for (const MissionRoute& r : mission.routes()) {
        double legs = 0.0;
        for (const MissionLeg& l : r.legs)
          legs += l.length;
        CHECK(legs == Approx(r.length).epsilon(1e-12));
        served.insert(r.sequence.begin(), r.sequence.end());
        if (landing) CHECK(r.end != "home");
      }
      CHECK(served.size() == mission.destination_count());
      CHECK(std::set<std::string>(served.begin(), served.end()).size() == served.size());
      CHECK(mission.cost() <= mission.mva_cost() + 1e-9 * mission.mva_cost());
      // Changes go on from the replaced state.
      mission.remove_destinations({"late"});
      CHECK(mission.verify().ok);
    }
  }
}
