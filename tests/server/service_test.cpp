// The server's request handling without sockets: JSON-RPC framing, every
// kind of bad input, durability through the store, subscriptions.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <set>
#include <thread>

#include "server/plan_optimiser.hpp"
#include "server/protocol/errors.hpp"
#include "server/request_handler.hpp"
#include "server/service.hpp"
#include "server/store/sqlite_store.hpp"

using namespace uavroute;
using namespace uavroute::server;
using namespace uavroute::protocol;
using nlohmann::json;

namespace {

struct Collector : Subscriber {
  std::vector<json> lines;
  void deliver(std::string line) override { lines.push_back(json::parse(line)); }
};

json rpc(Service& s, const json& req, const std::shared_ptr<Subscriber>& who = nullptr) {
  const std::string out = handle_line(s, req.dump(), who);
  return out.empty() ? json(nullptr) : json::parse(out);
}

json call(Service& s, const std::string& method, const json& params, int id = 1) {
  return rpc(s, {{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}});
}

std::string temp_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("uavroute-test-" + tag + "-" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

const json kCreate = {
    {"mission", "m1"},
    {"uavs",
     {{{"id", "u1"}, {"x", 0}, {"y", 0}, {"heading", 0}, {"turn_radius", 30}},
      {{"id", "u2"}, {"x", 800}, {"y", 0}, {"heading", 1.5}, {"turn_radius", 60}}}},
    {"destinations",
     {{{"id", "a"}, {"x", 100}, {"y", 50}},
      {{"id", "b"}, {"x", 700}, {"y", 120}},
      {{"id", "c"}, {"x", 400}, {"y", -300}}}}};

}  // namespace

TEST_CASE("service: a mission's life through JSON-RPC", "[server]") {
  Service s(nullptr);
  json r = call(s, "mission.create", kCreate);
  REQUIRE(r.contains("result"));
  CHECK(r["result"]["version"] == 3);  // two UAVs, one batch of destinations
  r = call(s, "routes.get", {{"mission", "m1"}});
  REQUIRE(r["result"]["routes"].size() == 2);
  CHECK(r["result"]["cost"].get<double>() >= r["result"]["lower_bound"].get<double>());
  r = call(s, "destinations.add",
           {{"mission", "m1"}, {"destinations", {{{"id", "d"}, {"x", 120}, {"y", 90}}}}});
  CHECK(r["result"]["version"] == 4);
  CHECK(r["result"]["changed"] == json::array({"u1"}));
  r = call(s, "uavs.update",
           {{"mission", "m1"},
            {"uav", {{"id", "u1"}, {"x", 90}, {"y", 40}, {"heading", 0.3}}},
            {"visited", {"a"}}});
  CHECK(r["result"]["version"] == 5);
  r = call(s, "mission.verify", {{"mission", "m1"}});
  CHECK(r["result"]["ok"] == true);
  r = call(s, "mission.list", json::object());
  REQUIRE(r["result"]["missions"].size() == 1);
  CHECK(r["result"]["missions"][0]["destinations"] == 3);
  r = call(s, "server.stats", json::object());
  CHECK(r["result"]["requests"].get<int>() >= 6);
  r = call(s, "mission.delete", {{"mission", "m1"}});
  CHECK(r["result"]["deleted"] == true);
  CHECK(call(s, "routes.get", {{"mission", "m1"}})["error"]["code"] == kUnknownMission);
}

TEST_CASE("service: every kind of bad input, and nothing changes", "[server][errors]") {
  Service s(nullptr);
  call(s, "mission.create", kCreate);
  const json before = call(s, "routes.get", {{"mission", "m1"}})["result"];
  auto err = [&](const std::string& line) {
    const std::string out = handle_line(s, line, nullptr);
    REQUIRE_FALSE(out.empty());
    return json::parse(out)["error"];
  };
  CHECK(err("{not json")["code"] == kParseError);
  CHECK(err("[]")["code"] == kInvalidRequest);
  CHECK(err("42")["code"] == kInvalidRequest);
  CHECK(err(R"({"jsonrpc":"1.0","id":1,"method":"mission.list"})")["code"] == kInvalidRequest);
  CHECK(err(R"({"jsonrpc":"2.0","id":1})")["code"] == kInvalidRequest);
  CHECK(err(R"({"jsonrpc":"2.0","id":1,"method":"no.such"})")["code"] == kMethodNotFound);
  CHECK(err(R"({"jsonrpc":"2.0","id":1,"method":"routes.get","params":[1]})")["code"] ==
        kInvalidParams);
  json e = err(R"({"jsonrpc":"2.0","id":1,"method":"routes.get","params":{"mission":"zz"}})");
  CHECK(e["code"] == kUnknownMission);
  e = err(
      R"({"jsonrpc":"2.0","id":1,"method":"destinations.add","params":{"mission":"m1","destinations":[{"id":"q","x":"1","y":2}]}})");
  CHECK(e["code"] == kInvalidParams);
  CHECK(e["data"]["field"] == "destinations[0].x");
  e = err(
      R"({"jsonrpc":"2.0","id":1,"method":"destinations.add","params":{"mission":"m1","destinations":[{"id":"a","x":1,"y":2}]}})");
  CHECK(e["code"] == kDuplicateId);
  e = err(
      R"({"jsonrpc":"2.0","id":1,"method":"destinations.add","params":{"mission":"m1","destinations":[{"id":"q","x":1e999,"y":2}]}})");
  // Valid JSON, but out of range: an error naming the field.
  CHECK(e["code"] == kInvalidParams);
  CHECK(e["data"]["field"] == "destinations[0].x");
  e = err(
      R"({"jsonrpc":"2.0","id":1,"method":"destinations.remove","params":{"mission":"m1","ids":["zz"]}})");
  CHECK(e["code"] == kUnknownId);
  CHECK(e["data"]["field"] == "ids[0]");
  e = err(
      R"({"jsonrpc":"2.0","id":1,"method":"uavs.add","params":{"mission":"m1","uav":{"id":"u9","x":0,"y":0,"turn_radius":-2}}})");
  CHECK(e["data"]["field"] == "uav.turn_radius");
  e = err(
      R"({"jsonrpc":"2.0","id":1,"method":"uavs.update","params":{"mission":"m1","uav":{"id":"u1","x":0,"y":0}}})");
  CHECK(e["data"]["field"] == "uav.heading");
  e = err(R"({"jsonrpc":"2.0","id":1,"method":"routes.get","params":{"mission":"m1","typo":1}})");
  CHECK(e["data"]["field"] == "typo");
  e = err(R"({"jsonrpc":"2.0","id":1,"method":"mission.create","params":{"mission":"m1"}})");
  CHECK(e["code"] == kMissionExists);
  // A batch: the bad member fails alone; the good one runs; notifications
  // (no id) get no answer.
  const std::string batch =
      R"([{"jsonrpc":"2.0","id":"a","method":"destinations.remove","params":{"mission":"m1","ids":["nope"]}},)"
      R"({"jsonrpc":"2.0","method":"server.stats"},)"
      R"({"jsonrpc":"2.0","id":"b","method":"routes.get","params":{"mission":"m1"}}])";
  const json out = json::parse(handle_line(s, batch, nullptr));
  REQUIRE(out.size() == 2);
  CHECK(out[0]["id"] == "a");
  CHECK(out[0].contains("error"));
  CHECK(out[1]["id"] == "b");
  CHECK(out[1]["result"] == before);
  CHECK(handle_line(s, R"({"jsonrpc":"2.0","method":"mission.list"})", nullptr).empty());
  CHECK(json::parse(oversized_line_error(1 << 20))["error"]["code"] == kInvalidRequest);
  // After all of that, the mission is exactly as it was.
  CHECK(call(s, "routes.get", {{"mission", "m1"}})["result"] == before);
}

TEST_CASE("service: acknowledged changes survive a restart", "[server][store]") {
  const std::string dir = temp_dir("store");
  json expected;
  std::set<std::string> expected_destinations;
  double expected_weight = 0.0;
  {
    SqliteStore store(dir, false);
    Service s(&store);
    call(s, "mission.create", kCreate);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-500, 1500);
    for (int i = 0; i < 200; ++i) {
      call(s, "destinations.add",
           {{"mission", "m1"},
            {"destinations", {{{"id", "x" + std::to_string(i)}, {"x", u(rng)}, {"y", u(rng)}}}}});
      if (i % 3 == 0)
        call(s, "destinations.remove", {{"mission", "m1"}, {"ids", {"x" + std::to_string(i / 2)}}});
      if (i % 10 == 0)
        call(s, "uavs.update",
             {{"mission", "m1"},
              {"uav", {{"id", "u2"}, {"x", u(rng)}, {"y", u(rng)}, {"heading", 0.5}}}});
      // A failed change is not stored.
      call(s, "destinations.remove", {{"mission", "m1"}, {"ids", {"never"}}});
    }
    call(s, "mission.create", {{"mission", "gone"}});
    call(s, "mission.delete", {{"mission", "gone"}});
    expected = call(s, "routes.get", {{"mission", "m1"}})["result"];
    for (const auto& r : expected["routes"])
      for (const auto& d : r["sequence"])
        expected_destinations.insert(d.get<std::string>());
    expected_weight =
        call(s, "mission.verify", {{"mission", "m1"}})["result"]["incremental_weight"];
  }
  SqliteStore store(dir, false);
  Service s(&store);
  s.open_store();
  // Before the replay, the mission is known and says it is restoring.
  CHECK(call(s, "routes.get", {{"mission", "m1"}})["error"]["code"] == kMissionRestoring);
  const auto reports = s.restore_all();
  REQUIRE(reports.size() == 1);
  CHECK(reports[0].mission == "m1");
  CHECK(reports[0].ok);
  // What is deterministic: the version (the restored routes are published
  // as the next one), the destinations served, the certificate (the
  // forest's weight). The served routes themselves are improved on a time
  // budget and may differ.
  const json got = call(s, "routes.get", {{"mission", "m1"}})["result"];
  CHECK(got["version"] == expected["version"].get<std::uint64_t>() + 1);
  std::set<std::string> got_destinations;
  for (const auto& r : got["routes"])
    for (const auto& d : r["sequence"])
      got_destinations.insert(d.get<std::string>());
  CHECK(got_destinations == expected_destinations);
  const json v = call(s, "mission.verify", {{"mission", "m1"}})["result"];
  CHECK(v["ok"] == true);
  CHECK(v["incremental_weight"].get<double>() == Approx(expected_weight).epsilon(1e-12));
  CHECK(call(s, "routes.get", {{"mission", "gone"}})["error"]["code"] == kUnknownMission);
  std::filesystem::remove_all(dir);
}

TEST_CASE("service: subscribers get only the changed routes", "[server]") {
  Service s(nullptr);
  call(s, "mission.create", kCreate);
  auto watcher = std::make_shared<Collector>();
  CHECK(rpc(s,
            {{"jsonrpc", "2.0"},
             {"id", 7},
             {"method", "mission.subscribe"},
             {"params", {{"mission", "m1"}}}},
            watcher)["result"]["subscribed"] == true);
  call(s, "destinations.add",
       {{"mission", "m1"}, {"destinations", {{{"id", "near1"}, {"x", 5}, {"y", 5}}}}});
  REQUIRE(watcher->lines.size() == 1);
  const json& n = watcher->lines[0];
  CHECK(n["method"] == "routes.changed");
  CHECK(n["params"]["version"] == 4);
  REQUIRE(n["params"]["routes"].size() == 1);
  CHECK(n["params"]["routes"][0]["uav"] == "u1");
  call(s, "uavs.remove", {{"mission", "m1"}, {"id", "u2"}});
  REQUIRE(watcher->lines.size() == 2);
  CHECK(watcher->lines[1]["params"]["removed"] == json::array({"u2"}));
  // A failed change notifies nobody.
  call(s, "uavs.remove", {{"mission", "m1"}, {"id", "u2"}});
  CHECK(watcher->lines.size() == 2);
  rpc(s,
      {{"jsonrpc", "2.0"},
       {"id", 8},
       {"method", "mission.unsubscribe"},
       {"params", {{"mission", "m1"}}}},
      watcher);
  call(s, "destinations.add",
       {{"mission", "m1"}, {"destinations", {{{"id", "near2"}, {"x", 6}, {"y", 5}}}}});
  CHECK(watcher->lines.size() == 2);
}

TEST_CASE("service: the optimiser improves plans beside the changes, and tightens bounds",
          "[server]") {
  Service s(nullptr);
  json dests = json::array();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 2000);
  for (int i = 0; i < 80; ++i)
    dests.push_back({{"id", "d" + std::to_string(i)}, {"x", u(rng)}, {"y", u(rng)}});
  call(s, "mission.create",
       {{"mission", "solo"},
        {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}, {"turn_radius", 60}}}},
        {"destinations", dests}});
  auto watcher = std::make_shared<Collector>();
  rpc(s,
      {{"jsonrpc", "2.0"},
       {"id", 1},
       {"method", "mission.subscribe"},
       {"params", {{"mission", "solo"}}}},
      watcher);
  const json before = call(s, "routes.get", {{"mission", "solo"}})["result"];
  // Rounds until the optimiser has nothing left to do for this state.
  int rounds = 0;
  while (s.optimise_next(20.0) && rounds < 200)
    ++rounds;
  CHECK(rounds < 200);
  const json after = call(s, "routes.get", {{"mission", "solo"}})["result"];
  CHECK(after["cost"].get<double>() < before["cost"].get<double>());
  // Every improvement was published as a route change with a new version.
  REQUIRE_FALSE(watcher->lines.empty());
  CHECK(watcher->lines.back()["params"]["version"] == after["version"]);
  CHECK(after["version"].get<int>() > before["version"].get<int>());
  // One UAV: the Held–Karp bound is tighter than the forest's.
  CHECK(after["lower_bound"].get<double>() > before["lower_bound"].get<double>());
  CHECK(after["lower_bound"].get<double>() <= after["cost"].get<double>());
  CHECK(call(s, "mission.verify", {{"mission", "solo"}})["result"]["ok"] == true);
  // Nothing left to do: the optimiser leaves it alone until it changes.
  CHECK_FALSE(s.optimise_next(20.0));
  call(s, "destinations.add",
       {{"mission", "solo"}, {"destinations", {{{"id", "late"}, {"x", 1000}, {"y", 1000}}}}});
  CHECK(s.optimise_next(20.0));
}

TEST_CASE("service: changes from many clients while the optimiser runs are never lost",
          "[server][concurrency]") {
  const std::string dir = temp_dir("optimiser");
  std::set<std::string> expected;
  {
    SqliteStore store(dir, false);
    Service s(&store);
    call(s, "mission.create", kCreate);
    for (const char* d : {"a", "b", "c"})
      expected.insert(d);
    PlanOptimiser optimiser(s, {1, 1.0, 5.0});
    optimiser.start();
    std::vector<std::thread> clients;
    std::mutex lock;
    std::atomic<int> refused{0}, backwards{0};  // Catch asserts on this thread only
    for (int t = 0; t < 4; ++t) {
      clients.emplace_back([&, t] {
        std::mt19937_64 rng(100 + t);
        std::uniform_real_distribution<double> u(-500, 1500);
        std::uint64_t last = 0;
        for (int i = 0; i < 150; ++i) {
          const std::string id = "t" + std::to_string(t) + "-" + std::to_string(i);
          const json r = call(
              s, "destinations.add",
              {{"mission", "m1"}, {"destinations", {{{"id", id}, {"x", u(rng)}, {"y", u(rng)}}}}});
          if (!r.contains("result")) {
            ++refused;
            continue;
          }
          // A client sees its own versions grow.
          if (r["result"]["version"].get<std::uint64_t>() <= last) ++backwards;
          last = r["result"]["version"];
          std::lock_guard<std::mutex> g(lock);
          expected.insert(id);
          if (i % 3 == 0) {
            const std::string gone = "t" + std::to_string(t) + "-" + std::to_string(i / 2);
            if (call(s, "destinations.remove", {{"mission", "m1"}, {"ids", {gone}}})
                    .contains("result"))
              expected.erase(gone);
          }
          if (i % 10 == 0) {
            call(s, "uavs.update",
                 {{"mission", "m1"},
                  {"uav", {{"id", "u1"}, {"x", u(rng)}, {"y", u(rng)}, {"heading", 0.5}}}});
          }
        }
      });
    }
    for (auto& c : clients)
      c.join();
    optimiser.stop();
    CHECK(refused == 0);
    CHECK(backwards == 0);
    const json r = call(s, "routes.get", {{"mission", "m1"}})["result"];
    std::set<std::string> served;
    for (const auto& route : r["routes"])
      for (const auto& d : route["sequence"])
        served.insert(d.get<std::string>());
    CHECK(served == expected);
    CHECK(call(s, "mission.verify", {{"mission", "m1"}})["result"]["ok"] == true);
  }
  // And the store has every one of them.
  SqliteStore store(dir, false);
  Service s(&store);
  s.open_store();
  s.restore_all();
  const json r = call(s, "routes.get", {{"mission", "m1"}})["result"];
  std::set<std::string> restored;
  for (const auto& route : r["routes"])
    for (const auto& d : route["sequence"])
      restored.insert(d.get<std::string>());
  CHECK(restored == expected);
  std::filesystem::remove_all(dir);
}
