// End to end, a capped mission (max_uavs) against a real uavrouted: created
// with a cap, changed, restarted (killed, then started on the same data),
// verified, the cap kept throughout; bad caps refused naming the field.
#include <catch2/catch.hpp>

#include <random>

#include "tests/server/uavrouted_process.hpp"

using nlohmann::json;
using uavroute::client::Client;
using uavroute::client::RpcError;
using namespace uavroute::testing;
namespace fs = std::filesystem;

namespace {

std::size_t flying(const json& routes) {
  std::size_t n = 0;
  for (const json& r : routes["routes"])
    n += r["sequence"].empty() ? 0 : 1;
  return n;
}

void check_capped(Client& c, std::size_t p) {
  const json v = call_when_restored(c, "mission.verify", {{"mission", "cap"}});
  INFO(v.dump());
  REQUIRE(v["ok"] == true);
  REQUIRE(v["capped"] == true);
  REQUIRE(v["within_cap"] == true);
  const json r = c.call("routes.get", {{"mission", "cap"}});
  REQUIRE(r["max_uavs"] == p);
  REQUIRE(flying(r) <= p);
}

}  // namespace

TEST_CASE("e2e: a capped mission through changes and a restart", "[e2e][cap]") {
  const std::string dir = temp_dir("cap");
  json uavs = json::array();
  for (int i = 0; i < 6; ++i)
    uavs.push_back({{"id", "u" + std::to_string(i)},
                    {"x", 500 * (i % 3)},
                    {"y", 700 * (i / 3)},
                    {"heading", 0},
                    {"turn_radius", 30}});
  json before;
  {
    UavroutedProcess server(dir);
    Client c(server.address());
    c.call("mission.create", {{"mission", "cap"}, {"uavs", uavs}, {"max_uavs", 3}});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> xy(0, 1500);
    for (int i = 0; i < 30; ++i) {
      c.call(
          "destinations.add",
          {{"mission", "cap"},
           {"destinations", {{{"id", "d" + std::to_string(i)}, {"x", xy(rng)}, {"y", xy(rng)}}}}});
      if (i % 5 == 4) {
        c.call("uavs.update",
               {{"mission", "cap"},
                {"uav", {{"id", "u2"}, {"x", xy(rng)}, {"y", xy(rng)}, {"heading", 1}}},
                {"visited", {"d" + std::to_string(i - 2)}}});
      }
      if (i == 20) c.call("uavs.remove", {{"mission", "cap"}, {"id", "u4"}});
    }
    check_capped(c, 3);
    before = c.call("routes.get", {{"mission", "cap"}});
    server.stop(SIGKILL);  // everything acknowledged is in the store
  }
  UavroutedProcess server(dir);
  Client c(server.address());
  check_capped(c, 3);
  const json after = c.call("routes.get", {{"mission", "cap"}});
  CHECK(after["lower_bound"].get<double>() ==
        Approx(before["lower_bound"].get<double>()).epsilon(1e-9));
  c.call("destinations.add",
         {{"mission", "cap"}, {"destinations", {{{"id", "late"}, {"x", 3000}, {"y", -200}}}}});
  check_capped(c, 3);
  for (const json& bad : {json(0), json(-1), json(1e9), json("two")}) {
    try {
      c.call("mission.create", {{"mission", "bad"}, {"uavs", uavs}, {"max_uavs", bad}});
      FAIL("accepted max_uavs " << bad.dump());
    } catch (const RpcError& e) {
      CHECK(e.code() == -32602);
      CHECK(e.data()["field"] == "max_uavs");
    }
  }
  CHECK(c.call("mission.list")["missions"].size() == 1);
  fs::remove_all(dir);
}
