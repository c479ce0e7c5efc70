// What the log holds and the versions a mission publishes stay consistent
// through the cases found by a hostile test of the server: empty site
// changes (no change, nothing logged, the mission restorable), a zero
// improvement budget (no search, an answer at once), a restart after a
// salvage (above every version served before it), a verify that replaces
// the state (a version of its own, a restart above it), and headings beyond
// 2π (taken modulo 2π, so what is served verifies).
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

#include "server/service.hpp"
#include "server/store/salvage.hpp"
#include "server/store/sqlite_store.hpp"
#include "tests/incremental/mission_test_access.hpp"
#include "tests/server/service_call.hpp"

using namespace uavroute;
using namespace uavroute::server;
using namespace uavroute::server::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

struct Collector : Subscriber {
  std::vector<json> lines;
  void deliver(std::string line) override { lines.push_back(json::parse(line)); }
};

std::string fresh_dir(const std::string& tag) {
  const auto dir = fs::temp_directory_path() /
                   ("uavroute-version-" + tag + "-" + std::to_string(std::random_device{}()));
  fs::remove_all(dir);
  return dir.string();
}

const json kLanding = {
    {"mission", "ferry"},
    {"uavs", {{{"id", "a"}, {"x", 0}, {"y", 0}}}},
    {"destinations", {{{"id", "f1"}, {"x", 200}, {"y", 300}}}},
    {"terminals",
     {{{"id", "pad1"}, {"x", 100}, {"y", 600}}, {{"id", "pad2"}, {"x", 900}, {"y", 600}}}}};

// A service on the store in `dir`, its missions restored; every report ok.
struct Restarted {
  explicit Restarted(const std::string& dir) : store(dir, false), service(&store) {
    service.open_store();
    for (const RestoreReport& r : service.restore_all()) {
      INFO(r.mission << ": " << r.problem);
      CHECK(r.ok);
    }
  }
  SqliteStore store;
  Service service;
};

std::uint64_t version_of(Service& s, const std::string& mission) {
  return call(s, "routes.get", {{"mission", mission}})["result"]["version"];
}

}  // namespace

TEST_CASE("version log: empty site changes are no change, and the mission restores",
          "[server][store]") {
  const std::string dir = fresh_dir("sites");
  std::uint64_t served = 0;
  {
    Restarted r(dir);
    Service& s = r.service;
    REQUIRE(call(s, "mission.create", kLanding).contains("result"));
    const std::uint64_t v = version_of(s, "ferry");
    const json add = call(s, "terminals.add", {{"mission", "ferry"}, {"terminals", json::array()}});
    const json rem = call(s, "terminals.remove", {{"mission", "ferry"}, {"ids", json::array()}});
    INFO(add.dump() << rem.dump());
    REQUIRE(add["result"]["version"] == v);
    REQUIRE(add["result"]["changed"].empty());
    REQUIRE(rem["result"]["version"] == v);
    const json d =
        call(s, "destinations.add",
             {{"mission", "ferry"}, {"destinations", {{{"id", "f2"}, {"x", 800}, {"y", 300}}}}});
    REQUIRE(d["result"]["version"] == v + 1);
    served = version_of(s, "ferry");
  }
  Restarted again(dir);  // before the fix: "record 2 gave version 3, logged as 4"
  const json v = call(again.service, "mission.verify", {{"mission", "ferry"}});
  INFO(v.dump());
  REQUIRE(v["result"]["ok"] == true);
  REQUIRE(version_of(again.service, "ferry") > served);
  const json routes = call(again.service, "routes.get", {{"mission", "ferry"}})["result"];
  REQUIRE(routes["routes"][0]["sequence"].size() == 2);
  fs::remove_all(dir);
}

TEST_CASE("version log: a zero improvement budget searches nothing", "[server]") {
  // Before the fix the search read 0 ms as no deadline and never returned.
  Service s(nullptr);
  json uavs = json::array(), dests = json::array();
  for (int i = 0; i < 3; ++i)
    uavs.push_back(
        {{"id", "u" + std::to_string(i)}, {"x", 300 * i}, {"y", 0}, {"turn_radius", 20}});
  for (int i = 0; i < 40; ++i)
    dests.push_back(
        {{"id", "d" + std::to_string(i)}, {"x", (i * 97) % 1000}, {"y", (i * 61) % 800}});
  REQUIRE(call(s, "mission.create", {{"mission", "m"}, {"uavs", uavs}, {"destinations", dests}})
              .contains("result"));
  const std::uint64_t v = version_of(s, "m");
  const json r = call(s, "mission.improve", {{"mission", "m"}, {"budget_ms", 0}});
  INFO(r.dump());
  REQUIRE(r["result"]["changed"].empty());
  REQUIRE(r["result"]["version"] == v);
}

TEST_CASE("version log: after a salvage, a restart publishes above every version served",
          "[server][store]") {
  const std::string dir = fresh_dir("salvage");
  std::uint64_t served = 0;
  {
    Restarted r(dir);
    REQUIRE(call(r.service, "mission.create", kLanding).contains("result"));
  }
  {
    Restarted r(dir);  // publishes its restored routes, logging nothing
    served = version_of(r.service, "ferry");
  }
  const SalvageReport report = salvage_store(dir);
  REQUIRE(report.kept.size() == 1);
  Restarted after(dir);
  // Before the fix: the salvaged state (other routes, perhaps) came back
  // under the very number the restart before had served.
  REQUIRE(version_of(after.service, "ferry") > served);
  fs::remove_all(dir);
}

TEST_CASE("version log: a verify that replaces the state publishes it as a version of its own",
          "[server][store][verify]") {
  // The served state made inconsistent on purpose (no request can): verify
  // fails, names the check, and the rebuilt state is served under a new
  // version, told to the subscribers with every UAV's route; a restart,
  // which replays the log (not the replacement), publishes above it.
  const std::string dir = fresh_dir("verify");
  std::uint64_t replaced = 0;
  {
    Restarted r(dir);
    REQUIRE(call(r.service, "mission.create", kLanding).contains("result"));
    REQUIRE(call(r.service, "destinations.add",
                 {{"mission", "ferry"}, {"destinations", {{{"id", "f2"}, {"x", 700}, {"y", 100}}}}})
                .contains("result"));
    auto watcher = std::make_shared<Collector>();
    const json sub = json::parse(handle_line(r.service,
                                             protocol::dump({{"jsonrpc", "2.0"},
                                                             {"id", 2},
                                                             {"method", "mission.subscribe"},
                                                             {"params", {{"mission", "ferry"}}}}),
                                             watcher));
    REQUIRE(sub["result"]["subscribed"] == true);
    const std::size_t before_lines = watcher->lines.size();
    const std::uint64_t v = version_of(r.service, "ferry");
    REQUIRE(r.service.with_live_mission("ferry", [](const Mission& m) {
      // The entry's Mission is not const; the service lends it as const.
      MissionTestAccess::lengthen_served_route(const_cast<Mission&>(m), "a", 25.0);
    }));
    const json bad = call(r.service, "mission.verify", {{"mission", "ferry"}});
    INFO(bad.dump());
    REQUIRE(bad.contains("result"));
    CHECK(bad["result"]["ok"] == false);
    CHECK(bad["result"]["replaced"] == true);
    CHECK(bad["result"]["detail"].get<std::string>().find("served route of a") !=
          std::string::npos);
    CHECK(bad["result"]["version"] == v + 1);
    replaced = v + 1;
    CHECK(version_of(r.service, "ferry") == replaced);
    REQUIRE(watcher->lines.size() == before_lines + 1);
    const json& told = watcher->lines.back();
    CHECK(told["method"] == "routes.changed");
    CHECK(told["params"]["version"] == replaced);
    REQUIRE(told["params"]["routes"].size() == 1);
    CHECK(told["params"]["routes"][0]["uav"] == "a");
    const json good = call(r.service, "mission.verify", {{"mission", "ferry"}});
    CHECK(good["result"]["ok"] == true);
    CHECK(good["result"]["version"] == replaced);  // nothing replaced again
  }
  Restarted after(dir);
  CHECK(version_of(after.service, "ferry") > replaced);
  CHECK(call(after.service, "mission.verify", {{"mission", "ferry"}})["result"]["ok"] == true);
  fs::remove_all(dir);
}

TEST_CASE("version log: headings beyond 2*pi are taken modulo 2*pi and what is served verifies",
          "[server][hardening]") {
  Service s(nullptr);
  // A UAV turned 10^4 rad with a 100 km radius and a destination 1 nm
  // away: flown from the raw angle, the served route disagreed with its
  // own flight and verify failed on every call.
  const json create = {
      {"mission", "turned"},
      {"uavs", {{{"id", "u0"}, {"x", 0}, {"y", 0}, {"heading", 1e4}, {"turn_radius", 1e5}}}},
      {"destinations", {{{"id", "d"}, {"x", 1e-9}, {"y", 0}}}}};
  REQUIRE(call(s, "mission.create", create).contains("result"));
  const json v = call(s, "mission.verify", {{"mission", "turned"}})["result"];
  INFO(v.dump());
  REQUIRE(v["ok"] == true);
  REQUIRE(v["replaced"] == false);
  // Verified again after a change, too.
  const json u = call(
      s, "uavs.update",
      {{"mission", "turned"}, {"uav", {{"id", "u0"}, {"x", 0}, {"y", 0}, {"heading", -9999.5}}}});
  REQUIRE(u.contains("result"));
  REQUIRE(call(s, "mission.verify", {{"mission", "turned"}})["result"]["ok"] == true);
}
