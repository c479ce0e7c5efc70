// The durable store of missions: per mission, a log of typed commands and a
// snapshot that replaces the log's beginning (docs/storage.md).
//
// Every change is appended (and committed, and on disk when the store is
// durable) before it is applied and acknowledged. A mission is rebuilt from
// its latest snapshot and the commands after it. Every row carries a
// checksum; a row that fails it, or that does not decode, makes load()
// throw StoreDamaged naming the mission and the row: a damaged mission is
// refused, never half-loaded.
//
// Implementations: SqliteStore (the default, one file per data directory)
// and PgStore (PostgreSQL, shared by several servers: each mission is held
// by one of them at a time under a lease; docs/deployment.md).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "incremental/commands.hpp"
#include "incremental/mission.hpp"

namespace uavroute::server {

/// The store's key of one mission incarnation (a mission deleted and
/// created again gets a new key, so nothing of the old one comes back).
using MissionKey = std::int64_t;

/// A store that cannot be read as written: damaged, or not this program's.
class StoreDamaged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// A write the store could not make (disk full, I/O error): nothing changed.
class StoreFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// The mission is held by another server (its lease in a shared store), or
/// this server's lease on it has been taken over: nothing was written.
class MissionMoved : public StoreFailure {
 public:
  MissionMoved(const std::string& what, std::string owner, std::uint64_t retry_ms)
      : StoreFailure(what), owner_(std::move(owner)), retry_ms_(retry_ms) {}
  /// The address clients reach the holder at ("HOST:PORT"; empty: none yet).
  const std::string& owner() const { return owner_; }
  /// When the holder's lease runs out unless renewed (a hint for retries).
  std::uint64_t retry_ms() const { return retry_ms_; }

 private:
  std::string owner_;
  std::uint64_t retry_ms_;
};
/// create() of a name another server's mission already has.
class MissionNameTaken : public StoreFailure {
 public:
  using StoreFailure::StoreFailure;
};

struct StoredCommand {
  std::uint64_t seq = 0;
  std::uint64_t version = 0;  // the mission's version after it
  Command command;
};

struct StoredMission {
  MissionKey key = 0;
  std::string name;
  std::optional<MissionSnapshot> snapshot;  // the state after record `snapshot_seq`
  std::uint64_t snapshot_seq = 0;
  std::vector<StoredCommand> commands;  // after the snapshot, in order
  std::uint64_t reserved_version = 0;   // versions up to this may have been served
};

struct MissionEntry {
  MissionKey key = 0;
  std::string name;
};

class Store {
 public:
  virtual ~Store() = default;
  /// Every mission's key and name (reads nothing else). A shared store
  /// lists the missions this server holds: when it opens, it claims those
  /// no live server holds.
  virtual std::vector<MissionEntry> missions() = 0;
  /// Everything needed to rebuild one mission. Throws StoreDamaged.
  virtual StoredMission load(MissionKey key) = 0;
  /// A new mission whose first record is its create command. Throws
  /// StoreFailure (nothing written) when it cannot.
  virtual MissionKey create(const std::string& name, const CreateMission& create,
                            std::uint64_t version) = 0;
  /// Appends one command of a mission. Throws StoreFailure (nothing written).
  virtual void append(MissionKey key, std::uint64_t version, const Command& command) = 0;
  /// Versions up to `version` may be served before the next record.
  virtual void reserve_versions(MissionKey key, std::uint64_t version) = 0;
  /// Replaces the records so far by this snapshot of the state after them.
  virtual void compact(MissionKey key, const MissionSnapshot& snapshot) = 0;
  /// Removes a mission and everything of it.
  virtual void remove(MissionKey key) = 0;
  /// Records appended since the mission's last snapshot (to decide when to compact).
  virtual std::uint64_t records_since_snapshot(MissionKey key) = 0;

  // Ownership, for stores shared by several servers. A store of one server
  // holds every mission it lists, and these keep their defaults.

  /// Takes a mission this server does not hold yet (its holder's lease ran
  /// out, or it has none): its key, to load() it; nullopt when there is no
  /// such mission. Throws MissionMoved when another server holds it.
  virtual std::optional<MissionKey> claim(const std::string& /*name*/) { return std::nullopt; }
  /// Throws MissionMoved unless this server still holds the mission.
  virtual void check_held(MissionKey /*key*/) {}
  /// Called (from the store's own thread) for every mission this server
  /// finds it no longer holds, with the new holder's address. An empty
  /// function stops the calls; once set() returns, no call is running.
  using LostHandler = std::function<void(MissionKey key, const std::string& owner)>;
  virtual void on_lost(LostHandler /*handler*/) {}
};

}  // namespace uavroute::server
