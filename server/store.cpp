#include "server/store.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <map>

#include "server/rpc_error.hpp"

namespace uavroute::server {

namespace {

[[noreturn]] void fail(sqlite3* db, const std::string& what) {
  throw RpcError(kStorageFailure,
                 "storage: " + what + ": " + (db ? sqlite3_errmsg(db) : "cannot open"));
}

}  // namespace

Store::Store(const std::string& dir, bool durable) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RpcError(kStorageFailure, "storage: cannot create " + dir + ": " + ec.message());
  const std::string path = (std::filesystem::path(dir) / "uavroute.sqlite").string();
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) fail(db_, "open " + path);
  exec("PRAGMA journal_mode=WAL");
  exec(durable ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
  exec("PRAGMA busy_timeout=5000");
  exec(
      "CREATE TABLE IF NOT EXISTS changes ("
      " seq INTEGER PRIMARY KEY AUTOINCREMENT,"
      " mission TEXT NOT NULL, method TEXT NOT NULL, params TEXT NOT NULL)");
  exec("CREATE INDEX IF NOT EXISTS changes_by_mission ON changes(mission, seq)");
  if (sqlite3_prepare_v2(db_, "INSERT INTO changes(mission, method, params) VALUES (?, ?, ?)", -1,
                         &insert_, nullptr) != SQLITE_OK) {
    fail(db_, "prepare");
  }
}

Store::~Store() {
  sqlite3_finalize(insert_);
  sqlite3_close(db_);
}

void Store::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown";
    sqlite3_free(err);
    throw RpcError(kStorageFailure, std::string("storage: ") + sql + ": " + msg);
  }
}

void Store::append(const std::string& mission, const std::string& method,
                   const std::string& params) {
  std::lock_guard<std::mutex> g(lock_);
  sqlite3_reset(insert_);
  sqlite3_bind_text(insert_, 1, mission.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert_, 2, method.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert_, 3, params.c_str(), -1, SQLITE_TRANSIENT);
  // One statement is one transaction: committed (and, when durable, on
  // disk) when step returns.
  if (sqlite3_step(insert_) != SQLITE_DONE) fail(db_, "append");
}

void Store::delete_mission(const std::string& mission) {
  std::lock_guard<std::mutex> g(lock_);
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "DELETE FROM changes WHERE mission = ?", -1, &st, nullptr) !=
      SQLITE_OK) {
    fail(db_, "prepare delete");
  }
  sqlite3_bind_text(st, 1, mission.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) fail(db_, "delete");
}

std::vector<StoredMission> Store::load() const {
  std::lock_guard<std::mutex> g(lock_);
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT seq, mission, method, params FROM changes ORDER BY seq", -1,
                         &st, nullptr) != SQLITE_OK) {
    fail(db_, "prepare load");
  }
  std::map<std::string, std::size_t> index;
  std::vector<StoredMission> out;
  while (sqlite3_step(st) == SQLITE_ROW) {
    const std::string name = reinterpret_cast<const char*>(sqlite3_column_text(st, 1));
    auto [it, fresh] = index.emplace(name, out.size());
    if (fresh) out.push_back({name, {}});
    out[it->second].changes.push_back({sqlite3_column_int64(st, 0),
                                       reinterpret_cast<const char*>(sqlite3_column_text(st, 2)),
                                       reinterpret_cast<const char*>(sqlite3_column_text(st, 3))});
  }
  sqlite3_finalize(st);
  return out;
}

}  // namespace uavroute::server
