// Leases on a real PostgreSQL: a mission held by one server at a time, the
// "moved" error with its holder, a takeover restoring from snapshot and
// log, and fencing: a server that lost its lease never writes again.
// Servers here are services on stores of their own in one process, with
// renewal by hand, so a "pause" is simply not renewing.
#include <catch2/catch.hpp>

#include <mutex>
#include <pqxx/pqxx>
#include <thread>

#include "server/request_handler.hpp"
#include "server/store/pg_store.hpp"
#include "tests/server/pg_cluster.hpp"
#include "tests/server/store_contract.hpp"

using namespace uavroute;
using namespace uavroute::server;
using namespace uavroute::test;
using namespace std::chrono_literals;

namespace {

constexpr auto kLease = 300ms;

PgStore::Options paused(const std::string& url, const std::string& id) {
  PgStore::Options o;
  o.url = url;
  o.id = id;
  o.address = id;
  o.connections = 2;
  o.lease = kLease;
  o.renew_in_background = false;  // renewed by renew() or a request only
  o.release_on_close = false;     // as if killed: the lease runs out on its own
  return o;
}

struct Sink : Subscriber {
  std::mutex lock;
  std::vector<json> lines;
  void deliver(std::string line) override {
    std::lock_guard<std::mutex> g(lock);
    lines.push_back(json::parse(line));
  }
  std::vector<json> of(const std::string& method) {
    std::lock_guard<std::mutex> g(lock);
    std::vector<json> out;
    for (const auto& l : lines)
      if (l.value("method", "") == method) out.push_back(l);
    return out;
  }
};

json add(const std::string& id, double x) {
  return {{"mission", "m"}, {"destinations", {{{"id", id}, {"x", x}, {"y", x / 3}}}}};
}

long long scalar(const std::string& url, const std::string& sql) {
  pqxx::connection c(url);
  pqxx::nontransaction n(c);
  return n.exec(sql)[0][0].as<long long>();
}

const json kCreate = {{"mission", "m"},
                      {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}, {"turn_radius", 20}}}}};

}  // namespace

TEST_CASE("pg leases: a stale server's writes are refused and it learns where the mission went",
          "[server][pg][lease]") {
  const std::string url = pg_fresh_database("fence");
  PgStore a(paused(url, "127.0.0.1:1")), b(paused(url, "127.0.0.1:2"));
  Service sa(&a), sb(&b);
  sa.follow_ownership();
  REQUIRE(call(sa, "mission.create", kCreate).contains("result"));
  for (int i = 0; i < 5; ++i)
    REQUIRE(
        call(sa, "destinations.add", add("a" + std::to_string(i), 40.0 * i)).contains("result"));
  auto sink = std::make_shared<Sink>();
  REQUIRE(sa.call("mission.subscribe", {{"mission", "m"}}, sink).contains("subscribed"));
  const json held_by_a = call(sa, "routes.get", {{"mission", "m"}})["result"];

  // While A's lease runs, B points to A.
  const json early = call(sb, "routes.get", {{"mission", "m"}});
  REQUIRE(early.contains("error"));
  CHECK(early["error"]["code"] == -32014);
  CHECK(early["error"]["data"]["owner"] == "127.0.0.1:1");
  CHECK(early["error"]["data"]["retry_ms"].get<long long>() > 0);

  // A pauses past its lease; B takes the mission over and changes it.
  std::this_thread::sleep_for(kLease + 100ms);
  const json taken = call(sb, "routes.get", {{"mission", "m"}});
  REQUIRE(taken.contains("result"));
  CHECK(taken["result"]["version"].get<long long>() >= held_by_a["version"].get<long long>());
  for (int i = 0; i < 3; ++i)
    REQUIRE(
        call(sb, "destinations.add", add("b" + std::to_string(i), 33.0 * i)).contains("result"));
  const MissionKey key = scalar(url, "SELECT key FROM uavroute.missions WHERE name = 'm'");
  CHECK(b.epoch_of(key) == 2);

  // A wakes up: the database refuses its epoch, at the store and at the service.
  CHECK_THROWS_AS(a.append(key, 999, AddDestinations{{{"ghost-1", {1, 1}}}}), MissionMoved);
  const json ghost = call(sa, "destinations.add", add("ghost-2", 5));
  REQUIRE(ghost.contains("error"));
  CHECK(ghost["error"]["code"] == -32014);
  CHECK(ghost["error"]["data"]["owner"] == "127.0.0.1:2");
  // Its subscribers were told where the mission went.
  const auto moved = sink->of("mission.moved");
  REQUIRE(moved.size() == 1);
  CHECK(moved[0]["params"]["owner"] == "127.0.0.1:2");

  // Nothing of A's after the takeover landed: 1 create + 5 + 3 records.
  CHECK(scalar(url, "SELECT count(*) FROM uavroute.records") == 9);
  const json after = essence(sb, "m");
  CHECK(after["destinations"].size() == 8);
  CHECK(after["ok"] == true);
  // And a stale epoch is refused by the database itself.
  pqxx::connection c(url);
  pqxx::nontransaction n(c);
  const auto rows = n.exec(
                         "INSERT INTO uavroute.records (mission, seq, version, body, crc)"
                         " SELECT key, 100, 100, '\\x00'::bytea, 0 FROM uavroute.missions"
                         " WHERE name = 'm' AND epoch = 1 FOR SHARE")
                        .affected_rows();
  CHECK(rows == 0);
}

TEST_CASE("pg leases: a takeover restores from the snapshot and the log, versions grow",
          "[server][pg][lease]") {
  const std::string url = pg_fresh_database("takeover");
  PgStore a(paused(url, "127.0.0.1:1")), b(paused(url, "127.0.0.1:2"));
  Service::Options o;
  o.snapshot_every = 10;
  Service sa(&a, o), sb(&b, o);
  REQUIRE(call(sa, "mission.create", kCreate).contains("result"));
  for (int i = 0; i < 35; ++i) {
    call(sa, "destinations.add", add("d" + std::to_string(i), 25.0 * i));
    if (i % 9 == 4) call(sa, "destinations.remove", {{"mission", "m"}, {"ids", {"d1"}}});
  }
  for (int i = 0; i < 3; ++i)
    call(sa, "mission.improve", {{"mission", "m"}, {"budget_ms", 5}});
  const json before = essence(sa, "m");
  CHECK(scalar(url, "SELECT count(*) FROM uavroute.snapshots") == 1);
  CHECK(scalar(url, "SELECT count(*) FROM uavroute.records") < 10);

  std::this_thread::sleep_for(kLease + 100ms);
  const json after = essence(sb, "m");
  CHECK(after["destinations"] == before["destinations"]);
  CHECK(after["weight"] == before["weight"]);
  CHECK(after["ok"] == true);
  CHECK(after["version"].get<long long>() >= before["version"].get<long long>());
  const json next = call(sb, "destinations.add", add("next", 1));
  CHECK(next["result"]["version"].get<long long>() > before["version"].get<long long>());
}

TEST_CASE("pg leases: two servers claiming one mission at once, exactly one holds it",
          "[server][pg][lease]") {
  const std::string url = pg_fresh_database("claims");
  {
    PgStore a(paused(url, "127.0.0.1:1"));
    Service sa(&a);
    REQUIRE(call(sa, "mission.create", kCreate).contains("result"));
  }
  std::this_thread::sleep_for(kLease + 100ms);
  PgStore b(paused(url, "127.0.0.1:2")), c(paused(url, "127.0.0.1:3"));
  Service sb(&b), sc(&c);
  json rb, rc;
  std::thread tb([&] { rb = call(sb, "routes.get", {{"mission", "m"}}); });
  std::thread tc([&] { rc = call(sc, "routes.get", {{"mission", "m"}}); });
  tb.join();
  tc.join();
  CHECK(rb.contains("result") != rc.contains("result"));
  const json& lost = rb.contains("result") ? rc : rb;
  CHECK(lost["error"]["code"] == -32014);
  CHECK(scalar(url, "SELECT epoch FROM uavroute.missions") == 2);
}

TEST_CASE("pg leases: a server restarted under its address takes its missions back at once",
          "[server][pg][lease]") {
  const std::string url = pg_fresh_database("restart");
  auto o = paused(url, "127.0.0.1:1");
  o.lease = std::chrono::milliseconds(60'000);  // it would never run out during the test
  {
    PgStore a(o);
    Service sa(&a);
    REQUIRE(call(sa, "mission.create", kCreate).contains("result"));
    REQUIRE(call(sa, "destinations.add", add("x", 3)).contains("result"));
  }
  PgStore other(paused(url, "127.0.0.1:2"));
  Service so(&other);
  CHECK(call(so, "routes.get", {{"mission", "m"}})["error"]["code"] == -32014);
  PgStore again(o);
  Service sa(&again);
  sa.open_store();
  const auto reports = sa.restore_all();
  REQUIRE(reports.size() == 1);
  CHECK(reports[0].ok);
  CHECK(essence(sa, "m")["destinations"].size() == 1);
}
