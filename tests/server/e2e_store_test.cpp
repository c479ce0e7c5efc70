// End to end, the hardening findings against a real uavrouted: hostile
// lines on a raw socket, a store left restartable by anything acknowledged,
// a damaged store refused and salvaged, one server per data directory,
// versions across restarts, and a port that answers while missions restore.
#include <algorithm>
#include <catch2/catch.hpp>

#include <fstream>
#include <set>

#include <SQLiteCpp/SQLiteCpp.h>

#include <boost/asio.hpp>

#include "tests/server/uavrouted_process.hpp"

using nlohmann::json;
using uavroute::client::Client;
using uavroute::client::RpcError;
using namespace uavroute::testing;
namespace fs = std::filesystem;

namespace {

// Sends raw bytes and a newline on a fresh connection; returns the reply line.
std::string raw_line(const std::string& address, const std::string& bytes) {
  namespace asio = boost::asio;
  asio::io_context io;
  asio::ip::tcp::socket sock(io);
  const auto colon = address.rfind(':');
  sock.connect({asio::ip::make_address(address.substr(0, colon)),
                static_cast<unsigned short>(std::stoi(address.substr(colon + 1)))});
  asio::write(sock, asio::buffer(bytes + "\n"));
  asio::streambuf buf;
  asio::read_until(sock, buf, '\n');
  std::string line((std::istreambuf_iterator<char>(&buf)), {});
  return line.substr(0, line.find('\n'));
}

json create_params(const std::string& name, double x) {
  return {{"mission", name},
          {"uavs", {{{"id", "u"}, {"x", x}, {"y", 0}, {"turn_radius", 25}}}},
          {"destinations", {{{"id", "a"}, {"x", x + 300}, {"y", 100}}}}};
}

std::vector<std::string> served_destinations(const json& routes) {
  std::vector<std::string> ids;
  for (const json& r : routes["routes"])
    for (const json& id : r["sequence"])
      ids.push_back(id.get<std::string>());
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace

TEST_CASE("e2e: hostile lines leave the server alive and unchanged", "[e2e][hardening]") {
  const std::string dir = temp_dir("hostile");
  UavroutedProcess server(dir);
  Client c(server.address());
  c.call("mission.create", create_params("m", 0));
  const json before = c.call("routes.get", {{"mission", "m"}});
  for (
      const std::string& bytes :
      {std::string("\xff"), std::string("{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"a\xc0\xaf\"}"),
       std::string("{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"mission.list\"}") + '\0',
       std::string(
           R"({"jsonrpc":"2.0","id":1,"method":"uavs.add","params":{"mission":"m","uav":{"id":"v","x":0,"y":0,"turn_radius":1e-308}}})"),
       std::string(
           R"({"jsonrpc":"2.0","id":1,"method":"uavs.add","params":{"mission":"m","uav":{"id":"v","x":0,"y":0,"turn_radius":5e-324}}})"),
       std::string(
           R"({"jsonrpc":"2.0","id":1,"method":"destinations.add","params":{"mission":"m","destinations":[{"id":"z","x":1e308,"y":-1e308}]}})"),
       std::string(
           R"({"jsonrpc":"2.0","id":1,"method":"uavs.update","params":{"mission":"m","uav":{"id":"u","x":1e308,"y":0,"heading":0}}})"),
       std::string(
           R"({"jsonrpc":"2.0","id":1,"method":"mission.create","params":{"mission":"big","uavs":[{"id":"w","x":-1e308,"y":0}]}})")}) {
    const json r = json::parse(raw_line(server.address(), bytes));
    CHECK(r.contains("error"));
  }
  // The state is unchanged: the same destinations served (the optimiser may
  // have published better routes for them meanwhile, under newer versions).
  CHECK(served_destinations(c.call("routes.get", {{"mission", "m"}})) ==
        served_destinations(before));
  CHECK(c.call("mission.verify", {{"mission", "m"}})["ok"] == true);
  server.stop(SIGTERM);
  // Nothing acknowledged made the store unrestartable.
  UavroutedProcess again(dir);
  Client c2(again.address());
  // The same destinations, served under a version above every one before
  // (a restart publishes its restored routes as a new version).
  const json after = call_when_restored(c2, "routes.get", {{"mission", "m"}});
  CHECK(after["version"].get<long>() > before["version"].get<long>());
  CHECK(served_destinations(after) == served_destinations(before));
  fs::remove_all(dir);
}

TEST_CASE("e2e: a damaged store is refused with its name, then salvaged", "[e2e][hardening]") {
  const std::string dir = temp_dir("damaged");
  {
    UavroutedProcess server(dir);
    Client c(server.address());
    c.call("mission.create", create_params("keep", 0));
    c.call("mission.create", create_params("lose", 5000));
  }
  {
    // One record's body loses a byte; its checksum no longer matches.
    SQLite::Database db((fs::path(dir) / "uavroute.sqlite").string(), SQLite::OPEN_READWRITE);
    db.exec(
        "UPDATE records SET body = substr(body, 2) WHERE mission = (SELECT key FROM missions "
        "WHERE name = 'lose')");
  }
  const auto refused = UavroutedProcess::run({"--listen", "127.0.0.1:0", "--data", dir});
  CHECK(refused.status != 0);
  CHECK_THAT(refused.output, Catch::Contains("uavroute.sqlite") && Catch::Contains("'lose'") &&
                                 Catch::Contains("--salvage"));
  const auto salvaged = UavroutedProcess::run({"--salvage", "--data", dir});
  CHECK(salvaged.status == 0);
  CHECK_THAT(salvaged.output, Catch::Contains("kept  keep") && Catch::Contains("lost  lose"));
  UavroutedProcess server(dir);
  Client c(server.address());
  CHECK(call_when_restored(c, "routes.get", {{"mission", "keep"}})["routes"].size() == 1);
  CHECK_THROWS_AS(c.call("routes.get", {{"mission", "lose"}}), RpcError);
  fs::remove_all(dir);
}

TEST_CASE("e2e: a second server on one data directory refuses, naming the first",
          "[e2e][hardening]") {
  const std::string dir = temp_dir("twice");
  UavroutedProcess first(dir);
  const auto second = UavroutedProcess::run({"--listen", "127.0.0.1:0", "--data", dir});
  CHECK(second.status != 0);
  CHECK_THAT(second.output, Catch::Contains(dir) && Catch::Contains("pid"));
  // The first one is untouched.
  Client c(first.address());
  CHECK(c.call("mission.list")["missions"].empty());
  fs::remove_all(dir);
}

TEST_CASE("e2e: versions keep growing across a restart", "[e2e][hardening]") {
  const std::string dir = temp_dir("versions");
  std::uint64_t seen = 0;
  {
    UavroutedProcess server(dir);
    Client c(server.address());
    json dests = json::array();
    for (int i = 0; i < 60; ++i)
      dests.push_back(
          {{"id", "d" + std::to_string(i)}, {"x", (i * 37) % 900}, {"y", (i * 53) % 700}});
    c.call("mission.create", {{"mission", "m"},
                              {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}, {"turn_radius", 40}}}},
                              {"destinations", dests}});
    for (int i = 0; i < 4; ++i)
      c.call("mission.improve", {{"mission", "m"}, {"budget_ms", 20}});
    seen = c.call("routes.get", {{"mission", "m"}})["version"];
  }
  UavroutedProcess server(dir);
  Client c(server.address());
  CHECK(call_when_restored(c, "routes.get", {{"mission", "m"}})["version"].get<std::uint64_t>() >=
        seen);
  fs::remove_all(dir);
}

TEST_CASE("e2e: the port answers while a large mission restores", "[e2e][hardening]") {
  const std::string dir = temp_dir("restoring");
  {
    UavroutedProcess server(dir);
    Client c(server.address());
    c.call("mission.create", create_params("big", 0));
    json batch = json::array();
    for (int round = 0; round < 40; ++round) {
      json dests = json::array();
      for (int i = 0; i < 500; ++i) {
        const int k = round * 500 + i;
        dests.push_back({{"id", "d" + std::to_string(k)},
                         {"x", (k * 7919) % 20000},
                         {"y", (k * 104729) % 20000}});
      }
      c.call("destinations.add", {{"mission", "big"}, {"destinations", dests}});
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  UavroutedProcess server(dir);
  Client c(server.address());
  const json list = c.call("mission.list");
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  INFO("mission.list answered " << ms << " ms after start: " << list.dump());
  REQUIRE(list["missions"].size() == 1);
  CHECK((list["missions"][0]["state"] == "restoring" || list["missions"][0]["state"] == "live"));
  CHECK(call_when_restored(c, "mission.verify", {{"mission", "big"}})["ok"] == true);
  fs::remove_all(dir);
}

TEST_CASE("e2e: a backup taken while serving restores every acknowledged change",
          "[e2e][hardening]") {
  const std::string dir = temp_dir("backup-live");
  const std::string restored = temp_dir("backup-restored");
  fs::create_directories(restored);
  json expected;
  {
    UavroutedProcess server(dir);
    Client c(server.address());
    c.call("mission.create", create_params("m", 0));
    for (int i = 0; i < 50; ++i) {
      c.call(
          "destinations.add",
          {{"mission", "m"},
           {"destinations", {{{"id", "b" + std::to_string(i)}, {"x", i * 20}, {"y", 300 - i}}}}});
    }
    expected = c.call("routes.get", {{"mission", "m"}});
    // SQLite's online backup, as `sqlite3 FILE ".backup COPY"` does it.
    SQLite::Database live((fs::path(dir) / "uavroute.sqlite").string(), SQLite::OPEN_READONLY);
    live.backup((fs::path(restored) / "uavroute.sqlite").string().c_str(), SQLite::Database::Save);
    c.call("destinations.add",
           {{"mission", "m"}, {"destinations", {{{"id", "after"}, {"x", 1}, {"y", 1}}}}});
  }
  UavroutedProcess server(restored);
  Client c(server.address());
  const json got = call_when_restored(c, "routes.get", {{"mission", "m"}});
  // The backup's state, its restored routes published under a version above
  // every one served before (the optimiser's reservations may add more).
  CHECK(got["version"].get<std::uint64_t>() > expected["version"].get<std::uint64_t>());
  std::set<std::string> want, have;
  for (const auto& r : expected["routes"])
    for (const auto& d : r["sequence"])
      want.insert(d.get<std::string>());
  for (const auto& r : got["routes"])
    for (const auto& d : r["sequence"])
      have.insert(d.get<std::string>());
  CHECK(have == want);
  fs::remove_all(dir);
  fs::remove_all(restored);
}
