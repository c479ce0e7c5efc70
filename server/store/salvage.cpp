#include "server/store/salvage.hpp"

#include <SQLiteCpp/SQLiteCpp.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>

#include "server/store/record_codec.hpp"
#include "server/store/sqlite_store.hpp"

namespace uavroute::server {

namespace fs = std::filesystem;

namespace {

struct Intact {
  std::string name;
  MissionSnapshot state;
  std::uint64_t reserved = 0;
};

Bytes blob_of(const SQLite::Column& c) {
  const auto* p = static_cast<const std::uint8_t*>(c.getBlob());
  return Bytes(p, p + c.getBytes());
}

std::uint64_t u64_of(const SQLite::Column& c) {
  return static_cast<std::uint64_t>(c.getInt64());
}

// One mission, rebuilt from its rows; throws with the reason it cannot be.
MissionSnapshot rebuild(SQLite::Database& db, MissionKey key) {
  Mission m;
  std::uint64_t seq = 0;
  SQLite::Statement ss(db, "SELECT seq, version, body, crc FROM snapshots WHERE mission = ?");
  ss.bind(1, static_cast<std::int64_t>(key));
  if (ss.executeStep()) {
    const Bytes body = blob_of(ss.getColumn(2));
    seq = u64_of(ss.getColumn(0));
    if (row_crc(key, seq, u64_of(ss.getColumn(1)), body) != u64_of(ss.getColumn(3))) {
      throw std::runtime_error("the snapshot fails its checksum");
    }
    m = Mission::restore(decode_snapshot(body), Mission::Options{});
  }
  SQLite::Statement rs(db,
                       "SELECT seq, version, body, crc FROM records WHERE mission = ? AND seq > ? "
                       "ORDER BY seq");
  rs.bind(1, static_cast<std::int64_t>(key));
  rs.bind(2, static_cast<std::int64_t>(seq));
  while (rs.executeStep()) {
    const std::uint64_t s = u64_of(rs.getColumn(0));
    const std::uint64_t version = u64_of(rs.getColumn(1));
    const Bytes body = blob_of(rs.getColumn(2));
    const std::string at = "record " + std::to_string(s);
    if (s != seq + 1) throw std::runtime_error("record " + std::to_string(seq + 1) + " is missing");
    if (row_crc(key, s, version, body) != u64_of(rs.getColumn(3))) {
      throw std::runtime_error(at + " fails its checksum");
    }
    const Command c = decode_command(body);
    if (!std::holds_alternative<CreateMission>(c)) m.raise_version(version - 1);
    const ChangeResult r = m.apply(c);
    if (r.version != version) throw std::runtime_error(at + ": versions disagree");
    seq = s;
  }
  if (seq == 0) throw std::runtime_error("no records");
  const VerifyReport v = m.verify();
  if (!v.ok) throw std::runtime_error("does not verify: " + v.detail);
  return m.snapshot();
}

std::string utc_stamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

}  // namespace

SalvageReport salvage_store(const std::string& dir) {
  const int lock = lock_data_directory(dir);
  SalvageReport report;
  std::vector<Intact> intact;
  const fs::path path = fs::path(dir) / "uavroute.sqlite";
  try {
    SQLite::Database db(path.string(), SQLite::OPEN_READONLY);
    std::map<MissionKey, std::pair<std::string, std::uint64_t>> missions;
    try {
      SQLite::Statement ms(db, "SELECT key, name, reserved_version FROM missions");
      while (ms.executeStep()) {
        missions[ms.getColumn(0).getInt64()] = {ms.getColumn(1).getString(),
                                                u64_of(ms.getColumn(2))};
      }
    } catch (const std::exception& e) {
      report.lost.push_back({"(mission list)", std::string("unreadable: ") + e.what()});
    }
    for (const auto& [key, info] : missions) {
      try {
        intact.push_back({info.first, rebuild(db, key), info.second});
        report.kept.push_back(info.first);
      } catch (const std::exception& e) {
        report.lost.push_back({info.first, e.what()});
      }
    }
  } catch (const std::exception& e) {
    report.lost.push_back({"(database)", std::string("unreadable: ") + e.what()});
  }
  // The kept missions into a fresh store beside the old one, which then
  // takes its place; the old files are kept.
  const fs::path tmp = fs::path(dir) / "salvage.tmp";
  fs::remove_all(tmp);
  {
    SqliteStore fresh(tmp.string(), true);
    for (const Intact& m : intact) {
      const MissionKey key = fresh.create(m.name, CreateMission{}, 0);
      fresh.compact(key, m.state);
      // A restart publishes its restored routes as max(reserved, version) + 1
      // without logging it; the salvaged state (rebuilt from a snapshot, so
      // perhaps other routes) must be published above that number.
      fresh.reserve_versions(key, std::max(m.reserved, m.state.version) + 1);
    }
  }
  const std::string copy = path.string() + ".damaged-" + utc_stamp();
  for (const char* suffix : {"", "-wal", "-shm"}) {
    const fs::path from = path.string() + suffix;
    if (fs::exists(from)) fs::rename(from, copy + suffix);
  }
  report.damaged_copy = copy;
  fs::rename(tmp / "uavroute.sqlite", path);
  fs::remove_all(tmp);
  ::close(lock);
  return report;
}

}  // namespace uavroute::server
