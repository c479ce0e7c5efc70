// The durable store: an embedded SQLite database in WAL mode holding, per
// mission, the log of acknowledged changes (method and params, as sent).
// A change is appended and committed before its reply is written; on start
// every mission is rebuilt by replaying its log through the same code that
// applied it, which is deterministic.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace uavroute::server {

struct StoredChange {
  std::int64_t seq;
  std::string method;
  std::string params;  // JSON text
};

struct StoredMission {
  std::string name;
  std::vector<StoredChange> changes;
};

class Store {
 public:
  /// Opens (creating if needed) DIR/uavroute.sqlite. `durable` makes every
  /// commit wait for the disk (synchronous = FULL); otherwise NORMAL, which
  /// in WAL mode still survives a crash of the process.
  Store(const std::string& dir, bool durable = true);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  /// Appends one change; throws RpcError(kStorageFailure) when it cannot.
  void append(const std::string& mission, const std::string& method, const std::string& params);
  void delete_mission(const std::string& mission);
  std::vector<StoredMission> load() const;

 private:
  void exec(const char* sql);
  // One connection and one prepared statement, shared by the worker
  // threads: every use holds this lock (bind, step and reset are one unit).
  mutable std::mutex lock_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
};

}  // namespace uavroute::server
