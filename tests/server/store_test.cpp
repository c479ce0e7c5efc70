// The store: its record format, compaction, and a damaged file refused
// loudly or salvaged — never half-loaded.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <SQLiteCpp/SQLiteCpp.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <thread>

#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/request_handler.hpp"
#include "server/service.hpp"
#include "server/store/record_codec.hpp"
#include "server/store/salvage.hpp"
#include "server/store/sqlite_store.hpp"
#include "tests/server/store_contract.hpp"

using namespace uavroute;
using namespace uavroute::server;
using namespace uavroute::protocol;
using nlohmann::json;
using test::call;
using test::essence;
using test::fill;
using test::StoreOpener;
namespace fs = std::filesystem;

namespace {

std::string temp_dir(const std::string& tag) {
  const auto dir = fs::temp_directory_path() /
                   ("uavroute-store-" + tag + "-" + std::to_string(std::random_device{}()));
  fs::remove_all(dir);
  return dir.string();
}

StoreOpener sqlite_at(const std::string& dir) {
  return [dir] { return std::make_unique<SqliteStore>(dir, false); };
}

std::map<std::string, json> restart(const std::string& dir,
                                    std::vector<RestoreReport>* reports = nullptr) {
  return test::restart(sqlite_at(dir), reports);
}

}  // namespace

TEST_CASE("store: every command and a snapshot survive the record format", "[server][store]") {
  const std::vector<Command> commands = {
      CreateMission{{{"u", {1.5, -2.25, 0.1}, 30.0, 0.0, Pose{4, 5, 6}}},
                    {{"d", {7, 8}}},
                    ObjectiveKind::total,
                    std::nullopt},
      CreateMission{{}, {}, ObjectiveKind::makespan, LatLon{47.3769, 8.5417}},
      CreateMission{{{"u", {1.5, -2.25, 0.1}, 30.0, 0.0, std::nullopt}},
                    {{"d", {7, 8}}},
                    ObjectiveKind::total,
                    std::nullopt,
                    {{"t1", {3, 4}}, {"t2", {-5, 6}}}},
      AddTerminals{{{"t3", {1e7, 0}}}},
      RemoveTerminals{{"t1", "t3"}},
      AddDestinations{{{"x", {1e7, -1e7}}, {"ü", {0.1, 0.2}}}},
      RemoveDestinations{{"x", "y"}},
      AddUav{{"v", {9, 10, -3.0}, 0.0, 0.0, std::nullopt}},
      RemoveUav{"v"},
      UpdateUav{"u", {1, 2, 3}, {"d"}},
      SetHome{"u", {-1, -2, 0.5}},
      SetObjective{ObjectiveKind::makespan}};
  for (const Command& c : commands) {
    const Bytes body = encode_command(c);
    CHECK(encode_command(decode_command(body)) == body);
    // Every cut and every extra byte is refused.
    for (std::size_t n = 0; n < body.size(); ++n)
      CHECK_THROWS_AS(decode_command(Bytes(body.begin(), body.begin() + static_cast<long>(n))),
                      DecodeError);
    Bytes longer = body;
    longer.push_back(0);
    CHECK_THROWS_AS(decode_command(longer), DecodeError);
  }
  Mission m;
  m.add_uav({"u", {0, 0, 0}, 10.0, 0.0, std::nullopt});
  m.add_destinations({{"a", {5, 5}}, {"b", {50, -5}}});
  const MissionSnapshot s = m.snapshot();
  CHECK(encode_snapshot(decode_snapshot(encode_snapshot(s))) == encode_snapshot(s));
  // A mission with landing sites: the sites and which are in use survive.
  Mission landing;
  CreateMission c{{{"u", {0, 0, 0}, 10.0, 0.0, std::nullopt}},
                  {{"a", {5, 5}}},
                  ObjectiveKind::total,
                  std::nullopt,
                  {{"t1", {9, 9}}, {"t2", {-9, 9}}}};
  landing.apply(c);
  const MissionSnapshot ls = landing.snapshot();
  const MissionSnapshot back = decode_snapshot(encode_snapshot(ls));
  CHECK(back.landing);
  REQUIRE(back.terminals.size() == 2);
  CHECK(back.terminals[0].in_use);
  CHECK_FALSE(back.terminals[1].in_use);
  CHECK(encode_snapshot(back) == encode_snapshot(ls));
  // A body with a huge count is refused before anything is allocated.
  Bytes bomb = {kRecordFormat, 2, 0xff, 0xff, 0xff, 0xff};
  CHECK_THROWS_AS(decode_command(bomb), DecodeError);
}

TEST_CASE("store: a restored mission is the one that was stored, and snapshots bound the replay",
          "[server][store]") {
  const std::string dir = temp_dir("restore");
  test::check_restored_mission_is_stored(sqlite_at(dir));
  fs::remove_all(dir);
}

TEST_CASE("store: versions only grow across a restart", "[server][store]") {
  const std::string dir = temp_dir("versions");
  test::check_versions_grow_across_restart(sqlite_at(dir));
  fs::remove_all(dir);
}

TEST_CASE("store: one process per data directory", "[server][store]") {
  const std::string dir = temp_dir("lock");
  SqliteStore first(dir, false);
  try {
    SqliteStore second(dir, false);
    FAIL("a second store opened the same directory");
  } catch (const StoreLocked& e) {
    CHECK_THAT(e.what(), Catch::Contains(dir) && Catch::Contains(std::to_string(getpid())));
  }
  fs::remove_all(dir);
}

namespace {

std::string filled_store(const std::string& tag) {
  const std::string dir = temp_dir(tag);
  SqliteStore store(dir, false);
  Service s(&store);
  fill(s);
  return dir;
}

void expect_damaged(const std::string& dir, const std::string& what) {
  try {
    SqliteStore store(dir, false);
    FAIL("a damaged store was opened");
  } catch (const StoreDamaged& e) {
    CHECK_THAT(e.what(), Catch::Contains("uavroute.sqlite") && Catch::Contains(what));
  }
}

}  // namespace

TEST_CASE("store: overwritten pages are refused, or nothing was lost", "[server][store]") {
  const std::string pristine = filled_store("pages");
  const std::map<std::string, json> before = restart(pristine);
  const fs::path db = fs::path(pristine) / "uavroute.sqlite";
  const auto size = fs::file_size(db);
  int refused = 0;
  for (int percent = 10; percent <= 90; percent += 10) {
    const std::string dir = temp_dir("pages-copy");
    fs::copy(pristine, dir);
    fs::remove(fs::path(dir) / "uavroute.lock");
    {
      std::fstream f(fs::path(dir) / "uavroute.sqlite",
                     std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(static_cast<std::streamoff>(size * static_cast<unsigned>(percent) / 100));
      const std::string junk(512, '\x5a');
      f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    }
    INFO("512 bytes overwritten at " << percent << "%");
    std::optional<std::map<std::string, json>> after;
    try {
      after = restart(dir);
    } catch (const StoreDamaged& e) {
      ++refused;
      CHECK_THAT(e.what(), Catch::Contains("uavroute.sqlite"));
    }
    if (after) CHECK(*after == before);  // the bytes fell where nothing lives
    fs::remove_all(dir);
  }
  CHECK(refused >= 3);  // most offsets hit live pages
  fs::remove_all(pristine);
}

TEST_CASE("store: an empty, missing or foreign file and a dropped table are refused",
          "[server][store]") {
  std::string dir = filled_store("empty");
  fs::resize_file(fs::path(dir) / "uavroute.sqlite", 0);
  fs::remove(fs::path(dir) / "uavroute.sqlite-wal");
  expect_damaged(dir, "empty");
  fs::remove_all(dir);

  dir = filled_store("missing");
  fs::remove(fs::path(dir) / "uavroute.sqlite");
  fs::remove(fs::path(dir) / "uavroute.sqlite-wal");
  expect_damaged(dir, "missing");
  fs::remove_all(dir);

  dir = filled_store("dropped");
  {
    SQLite::Database db((fs::path(dir) / "uavroute.sqlite").string(), SQLite::OPEN_READWRITE);
    db.exec("DROP TABLE records");
  }
  expect_damaged(dir, "records");
  fs::remove_all(dir);
}

TEST_CASE("store: a row that fails its checksum is refused, and salvage keeps the rest",
          "[server][store]") {
  const std::string dir = filled_store("salvage");
  const std::map<std::string, json> before = restart(dir);
  {
    SQLite::Database db((fs::path(dir) / "uavroute.sqlite").string(), SQLite::OPEN_READWRITE);
    // One byte of one record of 'bravo' changes; its checksum stays.
    db.exec(
        "UPDATE records SET body = CAST(substr(body, 1, 20) || 'Z' || substr(body, 22) AS BLOB) "
        "WHERE mission = (SELECT key FROM missions WHERE name = 'bravo') AND seq = 5");
  }
  expect_damaged(dir, "'bravo'");
  const SalvageReport report = salvage_store(dir);
  CHECK(report.kept == std::vector<std::string>{"alpha", "charlie"});
  REQUIRE(report.lost.size() == 1);
  CHECK(report.lost[0].mission == "bravo");
  CHECK_THAT(report.lost[0].reason, Catch::Contains("record 5"));
  CHECK(fs::exists(report.damaged_copy));
  const std::map<std::string, json> after = restart(dir);
  CHECK(after.size() == 2);
  for (const char* name : {"alpha", "charlie"}) {
    INFO(name);
    // The same state, published above the number the restart before the
    // salvage served (the salvaged routes may differ from the replay's).
    json a = after.at(name), b = before.at(name);
    CHECK(a["version"].get<std::uint64_t>() > b["version"].get<std::uint64_t>());
    a.erase("version"), b.erase("version");
    CHECK(a == b);
  }
  fs::remove_all(dir);
}

TEST_CASE("store: a mission deleted while changes queue behind it stays deleted",
          "[server][store]") {
  const std::string dir = temp_dir("race");
  test::check_deleted_mission_stays_deleted(sqlite_at(dir));
  fs::remove_all(dir);
}

TEST_CASE("store: a store of the first format is converted once", "[server][store]") {
  const std::string dir = temp_dir("format0");
  fs::create_directories(dir);
  json expected;
  {
    SQLite::Database db((fs::path(dir) / "uavroute.sqlite").string(),
                        SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    db.exec(
        "CREATE TABLE changes (seq INTEGER PRIMARY KEY AUTOINCREMENT, mission TEXT NOT NULL,"
        " method TEXT NOT NULL, params TEXT NOT NULL)");
    Service reference(nullptr);
    auto log = [&](const std::string& method, const json& params) {
      SQLite::Statement st(db, "INSERT INTO changes (mission, method, params) VALUES (?, ?, ?)");
      st.bind(1, params["mission"].get<std::string>());
      st.bind(2, method);
      st.bind(3, params.dump());
      st.exec();
      call(reference, method, params);
    };
    log("mission.create", {{"mission", "old"}, {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}}}}});
    for (int i = 0; i < 20; ++i)
      log("destinations.add",
          {{"mission", "old"},
           {"destinations", {{{"id", "d" + std::to_string(i)}, {"x", i * 10}, {"y", i % 3}}}}});
    log("destinations.remove", {{"mission", "old"}, {"ids", {"d3"}}});
    expected = essence(reference, "old");
  }
  CHECK(restart(dir).at("old") == test::restarted(expected));
  CHECK(restart(dir).at("old") == test::restarted(expected));  // and again, from the typed records
  fs::remove_all(dir);
}
