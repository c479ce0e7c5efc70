// Several uavrouted processes on one real PostgreSQL: missions spread over
// them, streams of changes through the C++ client, the owner of a busy
// mission killed mid-stream, and a split brain (the owner paused past its
// lease, then resumed) that must never write.
#include <catch2/catch.hpp>

#include <atomic>
#include <pqxx/pqxx>
#include <set>
#include <thread>

#include "clients/client/client.hpp"
#include "tests/server/pg_cluster.hpp"
#include "tests/server/pg_servers.hpp"

using namespace uavroute;
using namespace uavroute::testing;
using client::Client;
using client::ClientOptions;
using client::RpcError;
using nlohmann::json;
using uavroute::test::pg_fresh_database;
using namespace std::chrono_literals;

namespace {

using Servers = std::vector<std::unique_ptr<StoreServer>>;

Servers start_servers(const std::string& url, int n) {
  Servers s;
  for (int i = 0; i < n; ++i)
    s.push_back(std::make_unique<StoreServer>(UAVROUTED_BIN, url,
                                              std::vector<std::string>{"--lease", "1s"}));
  return s;
}

json create_params(const std::string& mission) {
  return {{"mission", mission},
          {"uavs",
           {{{"id", "u1"}, {"x", 0}, {"y", 0}, {"turn_radius", 20}},
            {{"id", "u2"}, {"x", 900}, {"y", 0}, {"turn_radius", 30}}}}};
}

json add(const std::string& mission, const std::string& id, int k) {
  return {{"mission", mission},
          {"destinations", {{{"id", id}, {"x", (k * 37) % 1000}, {"y", (k * 91) % 700}}}}};
}

ClientOptions failover(std::chrono::milliseconds request_timeout) {
  ClientOptions o;
  o.failover = 20s;
  o.request_timeout = request_timeout;
  return o;
}

std::set<std::string> served_ids(Client& c, const std::string& mission) {
  std::set<std::string> ids;
  const json r = c.call("routes.get", {{"mission", mission}, {"max_legs", 10000}});
  for (const auto& route : r["routes"])
    for (const auto& d : route["sequence"])
      ids.insert(d.get<std::string>());
  return ids;
}

// A stream of adds on one mission: what was acknowledged (with versions),
// and what came back "duplicate id" after a failover (kept before the
// server died, its answer lost).
struct Stream {
  std::vector<std::string> acked;
  std::vector<std::uint64_t> versions;
  std::vector<std::string> in_doubt;
  std::size_t failovers = 0;
};

Stream run_stream(const std::string& list, const std::string& mission, int n,
                  const std::function<void(int)>& at_step) {
  Stream s;
  Client c(list, failover(2s));
  for (int k = 0; k < n; ++k) {
    at_step(k);
    const std::string id = mission + "-d" + std::to_string(k);
    try {
      const json r = c.call("destinations.add", add(mission, id, k));
      s.acked.push_back(id);
      s.versions.push_back(r["version"].get<std::uint64_t>());
    } catch (const RpcError& e) {
      if (e.code() != -32003 || c.failovers() == 0) throw;
      s.in_doubt.push_back(id);
    }
  }
  s.failovers = c.failovers();
  return s;
}

}  // namespace

TEST_CASE("pg failover: kill -9 the owner of a busy mission mid-stream, nothing acknowledged lost",
          "[e2e][pg][failover]") {
  const std::string url = pg_fresh_database("kill");
  Servers servers = start_servers(url, 3);
  const std::string list = server_list(servers);
  // Nine missions, three created (and so held) by each server.
  for (int i = 0; i < 9; ++i) {
    Client c(servers[static_cast<std::size_t>(i % 3)]->address());
    c.call("mission.create", create_params("m" + std::to_string(i)));
  }
  // Streams into m0, m1, m2 (held by servers 0, 1, 2); server 0 dies
  // during its stream.
  std::vector<Stream> streams(3);
  std::vector<std::thread> threads;
  for (int i = 0; i < 3; ++i) {
    threads.emplace_back([&, i] {
      streams[static_cast<std::size_t>(i)] =
          run_stream(list, "m" + std::to_string(i), 60, [&](int k) {
            if (i == 0 && k == 20) servers[0]->signal(SIGKILL);
          });
    });
  }
  for (auto& t : threads)
    t.join();
  CHECK(streams[0].failovers >= 1);
  Client reader(list, failover(2s));
  for (int i = 0; i < 3; ++i) {
    const Stream& s = streams[static_cast<std::size_t>(i)];
    const std::string m = "m" + std::to_string(i);
    INFO(m << ": " << s.acked.size() << " acknowledged, " << s.in_doubt.size() << " in doubt");
    CHECK(s.acked.size() + s.in_doubt.size() == 60);
    for (std::size_t k = 1; k < s.versions.size(); ++k)
      CHECK(s.versions[k] > s.versions[k - 1]);  // versions only grow, across the takeover too
    const std::set<std::string> served = served_ids(reader, m);
    for (const auto& id : s.acked)
      CHECK(served.count(id) == 1);  // every acknowledged change is there
    for (const auto& id : s.in_doubt)
      CHECK(served.count(id) == 1);
    CHECK(served.size() == 60);
    CHECK(reader.call("mission.verify", {{"mission", m}})["ok"] == true);
  }
  // The dead server's quiet missions are taken over on demand too.
  for (int i = 3; i < 9; i += 3) {
    CHECK(reader.call("mission.verify", {{"mission", "m" + std::to_string(i)}})["ok"] == true);
  }
}

TEST_CASE("pg failover: split brain: the paused owner's writes never land, it says where to go",
          "[e2e][pg][failover]") {
  const std::string url = pg_fresh_database("brain");
  Servers servers = start_servers(url, 2);
  StoreServer& a = *servers[0];
  StoreServer& b = *servers[1];
  {
    Client c(a.address());
    c.call("mission.create", create_params("m"));
    for (int k = 0; k < 3; ++k)
      c.call("destinations.add", add("m", "pre" + std::to_string(k), k));
  }
  Client subscriber(a.address());
  subscriber.call("mission.subscribe", {{"mission", "m"}});
  Client stream(server_list(servers), failover(700ms));
  // A subscriber through the list: it follows the mission when A lets go.
  Client watcher(server_list(servers), failover(700ms));
  watcher.call("mission.subscribe", {{"mission", "m"}});
  const auto x0 = stream.call("destinations.add", add("m", "x0", 10))["version"].get<long long>();

  a.signal(SIGSTOP);  // paused past its lease (1 s)
  for (int k = 1; k < 6; ++k)
    stream.call("destinations.add", add("m", "x" + std::to_string(k), 10 + k));
  CHECK(stream.server() == b.address());
  a.signal(SIGCONT);

  // A learns it lost the mission and tells its subscriber where it went.
  std::optional<json> moved;
  for (int i = 0; i < 50 && !moved; ++i) {
    auto n = subscriber.next_notification(100ms);
    if (n && n->value("method", "") == "mission.moved") moved = n;
  }
  REQUIRE(moved);
  CHECK((*moved)["params"]["owner"] == b.address());
  // A refuses to write, naming B (a raw line: the client would follow it).
  Client direct(a.address());
  const json refused = json::parse(direct.raw(json{
      {"jsonrpc", "2.0"},
      {"id", 1},
      {"method", "destinations.add"},
      {"params", add("m", "ghost", 99)}}.dump()));
  REQUIRE(refused.contains("error"));
  CHECK(refused["error"]["code"] == -32014);
  CHECK(refused["error"]["data"]["owner"] == b.address());
  // The list's subscriber was moved to B, resumed at a version past the
  // last it saw, and hears B's next change.
  std::optional<json> resumed;
  for (int i = 0; i < 50 && !resumed; ++i) {
    auto n = watcher.next_notification(100ms);
    if (n && n->value("method", "") == "session.resumed") resumed = n;
  }
  REQUIRE(resumed);
  CHECK((*resumed)["params"]["server"] == b.address());
  CHECK((*resumed)["params"]["version"].get<long long>() > x0);
  const auto last = stream.call("destinations.add", add("m", "x6", 17))["version"];
  std::optional<json> heard;
  for (int i = 0; i < 50 && !heard; ++i) {
    auto n = watcher.next_notification(100ms);
    if (n && n->value("method", "") == "routes.changed" && (*n)["params"]["version"] == last)
      heard = n;
  }
  CHECK(heard);
  // None of A's writes landed: the requests it held while paused were
  // refused when it woke; the log has the create, 3 + 7 adds, once each.
  pqxx::connection c(url);
  pqxx::nontransaction n(c);
  CHECK(n.exec("SELECT count(*) FROM uavroute.records")[0][0].as<long long>() == 11);
  const std::set<std::string> served = served_ids(stream, "m");
  CHECK(served.count("ghost") == 0);
  CHECK(served.size() == 10);
  CHECK(stream.call("mission.verify", {{"mission", "m"}})["ok"] == true);
}
