// The PostgreSQL store on a real PostgreSQL server (tests/server/pg_cluster.hpp):
// the checks every store passes, its schema, its checksums, and a change
// acknowledged only once committed.
#include <catch2/catch.hpp>

#include <pqxx/pqxx>
#include <thread>

#include "server/store/pg_store.hpp"
#include "tests/server/pg_cluster.hpp"
#include "tests/server/store_contract.hpp"

using namespace uavroute;
using namespace uavroute::server;
using namespace uavroute::test;

namespace {

PgStore::Options pg_options(const std::string& url, const std::string& id = "127.0.0.1:1") {
  PgStore::Options o;
  o.url = url;
  o.id = id;
  o.address = id;
  o.connections = 2;
  return o;
}

StoreOpener pg_at(const std::string& url) {
  return [url] { return std::make_unique<PgStore>(pg_options(url)); };
}

long long count(const std::string& url, const std::string& sql) {
  pqxx::connection c(url);
  pqxx::nontransaction n(c);
  return n.exec(sql)[0][0].as<long long>();
}

const json one_uav = {{"mission", "m"}, {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}}}}};

json add(const std::string& mission, const std::string& id, double x) {
  return {{"mission", mission}, {"destinations", {{{"id", id}, {"x", x}, {"y", 7}}}}};
}

}  // namespace

TEST_CASE("pg store: a restored mission is the one that was stored, and snapshots bound the replay",
          "[server][store][pg]") {
  check_restored_mission_is_stored(pg_at(pg_fresh_database("restore")));
}

TEST_CASE("pg store: versions only grow across a restart", "[server][store][pg]") {
  check_versions_grow_across_restart(pg_at(pg_fresh_database("versions")));
}

TEST_CASE("pg store: a mission deleted while changes queue behind it stays deleted",
          "[server][store][pg]") {
  check_deleted_mission_stays_deleted(pg_at(pg_fresh_database("race")));
}

TEST_CASE("pg store: the schema is made once, kept, and a newer or foreign one refused",
          "[server][store][pg]") {
  const std::string url = pg_fresh_database("schema");
  {
    // Servers starting together: one makes the schema, the others find it.
    std::vector<std::thread> starts;
    for (int i = 0; i < 3; ++i) {
      starts.emplace_back(
          [&, i] { PgStore s(pg_options(url, "127.0.0.1:" + std::to_string(10 + i))); });
    }
    for (auto& t : starts)
      t.join();
  }
  CHECK(count(url, "SELECT count(*) FROM pg_tables WHERE schemaname = 'uavroute'") == 4);
  CHECK(count(url, "SELECT value::bigint FROM uavroute.meta WHERE key = 'format'") == 1);
  pg_exec(url, "UPDATE uavroute.meta SET value = '99' WHERE key = 'format'");
  CHECK_THROWS_WITH(PgStore(pg_options(url)), Catch::Contains("format 99"));

  const std::string foreign = pg_fresh_database("foreign");
  pg_exec(foreign, "CREATE SCHEMA uavroute; CREATE TABLE uavroute.other (x int)");
  CHECK_THROWS_AS(PgStore(pg_options(foreign)), StoreDamaged);

  PgStore::Options nowhere = pg_options("postgresql://uavroute:secret@127.0.0.1:1/none");
  CHECK_THROWS_WITH(PgStore(nowhere),
                    Catch::Contains("cannot connect") && !Catch::Contains("secret"));
}

TEST_CASE("pg store: a record that fails its checksum makes its mission unavailable, only it",
          "[server][store][pg]") {
  const std::string url = pg_fresh_database("crc");
  {
    PgStore store(pg_options(url));
    Service s(&store);
    fill(s);
  }
  pg_exec(url,
          "UPDATE uavroute.records SET body = overlay(body placing '\\x5a'::bytea from 20) "
          "WHERE mission = (SELECT key FROM uavroute.missions WHERE name = 'bravo') AND seq = 5");
  PgStore store(pg_options(url));
  Service s(&store);
  s.open_store();
  for (const RestoreReport& r : s.restore_all()) {
    INFO(r.mission << ": " << r.problem);
    CHECK(r.ok == (r.mission != "bravo"));
    if (r.mission == "bravo") CHECK_THAT(r.problem, Catch::Contains("record 5"));
  }
  CHECK(call(s, "routes.get", {{"mission", "bravo"}})["error"]["code"] == -32012);
  CHECK(call(s, "routes.get", {{"mission", "alpha"}}).contains("result"));
}

TEST_CASE("pg store: a change is acknowledged only once committed, and a lost link loses nothing",
          "[server][store][pg]") {
  const std::string url = pg_fresh_database("commit");
  PgStore store(pg_options(url));
  Service s(&store);
  REQUIRE(call(s, "mission.create", one_uav).contains("result"));
  for (int i = 0; i < 10; ++i) {
    const json r = call(s, "destinations.add", add("m", "d" + std::to_string(i), i * 10.0));
    REQUIRE(r.contains("result"));
    // Acknowledged: another connection sees it already.
    CHECK(count(url, "SELECT max(version) FROM uavroute.records") ==
          r["result"]["version"].get<long long>());
  }
  // Every connection of the server cut: the next change fails or is kept,
  // and either way the mission served afterwards is the one in the store.
  pg_exec(url,
          "SELECT pg_terminate_backend(pid) FROM pg_stat_activity WHERE datname = "
          "current_database() AND pid <> pg_backend_pid()");
  const json r = call(s, "destinations.add", add("m", "late", 5.0));
  if (r.contains("error")) CHECK(r["error"]["code"] == -32010);
  REQUIRE(call(s, "routes.get", {{"mission", "m"}}).contains("result"));
  const long long stored = count(url, "SELECT count(*) FROM uavroute.records") - 1;
  const json listed = call(s, "mission.list", json::object())["result"]["missions"][0];
  CHECK(listed["destinations"].get<long long>() == stored);
  CHECK(call(s, "mission.verify", {{"mission", "m"}})["result"]["ok"] == true);
  CHECK(call(s, "destinations.add", add("m", "after", 6.0)).contains("result"));
}
