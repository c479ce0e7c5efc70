// The PostgreSQL store: the same typed records and snapshots as SqliteStore
// (record_codec.hpp, each row with its checksum), in tables of the schema
// `uavroute` of one database that several servers share
// (docs/deployment.md has the schema and the lease timing).
//
// Opening it connects, creates or migrates the schema (under an advisory
// lock, so servers starting together migrate once) and refuses a schema of
// a newer format. Every write is one transaction and returns once it has
// committed: a change is acknowledged only after that.
//
// Ownership. Each mission row carries a lease: the holder's id and client
// address, an epoch and an expiry in the database's clock. A server holds a
// mission from its claim (which raises the epoch) until another claims it
// after the lease ran out; it renews the leases of all its missions every
// lease/4 on a connection of its own. Every write carries the epoch of the
// claim and locks the mission's row against a concurrent claim in the same
// statement, so a server that lost a mission (paused past its lease, cut
// off from the database) can never write to it again: the database refuses
// the stale epoch and the store throws MissionMoved with the new holder.
#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/store/store.hpp"

namespace uavroute::server {

class PgStore : public Store {
 public:
  struct Options {
    std::string url;      // postgresql://user@host:port/db (libpq's URI or key=value form)
    std::string id;       // this server's identity in the leases (its client address)
    std::string address;  // where clients reach this server (MissionMoved's owner)
    std::chrono::milliseconds lease{2000};
    std::size_t connections = 4;      // for requests; leases have one more of their own
    bool renew_in_background = true;  // false: only renew() renews (tests)
    bool release_on_close = true;     // false: leases run out on their own (tests)
  };

  /// Connects, creates or migrates the schema; throws StoreFailure when the
  /// database cannot be reached, StoreDamaged when its schema is not ours.
  explicit PgStore(Options options);
  /// Stops renewing and lets the leases run out at once, so that another
  /// server can take the missions over without waiting.
  ~PgStore() override;

  std::vector<MissionEntry> missions() override;
  StoredMission load(MissionKey key) override;
  MissionKey create(const std::string& name, const CreateMission& create,
                    std::uint64_t version) override;
  void append(MissionKey key, std::uint64_t version, const Command& command) override;
  void reserve_versions(MissionKey key, std::uint64_t version) override;
  void compact(MissionKey key, const MissionSnapshot& snapshot) override;
  void remove(MissionKey key) override;
  std::uint64_t records_since_snapshot(MissionKey key) override;

  std::optional<MissionKey> claim(const std::string& name) override;
  void check_held(MissionKey key) override;
  void on_lost(LostHandler handler) override;

  /// Renews this server's leases now; the missions found lost are reported
  /// to the handler. Runs on its own every lease/4; public for tests.
  void renew();
  /// The epoch this server holds a mission under (0: not held). For tests.
  std::uint64_t epoch_of(MissionKey key);

 private:
  class Pool;
  struct Held {
    std::uint64_t epoch = 0;
    std::uint64_t last_seq = 0;
    std::uint64_t since_snapshot = 0;
    std::string name;
    std::uint64_t round = 0;  // the renewal round it was claimed in
  };

  // Runs one write on a pooled connection; database errors become
  // StoreFailure, and a write whose outcome is unknown forgets the mission
  // (it is read again before its next change).
  template <class F>
  auto write(MissionKey key, const std::string& what, F&& f);

  Held held_or_throw(MissionKey key);
  [[noreturn]] void throw_moved(MissionKey key, const std::string& what);
  MissionMoved moved_error(MissionKey key, const std::string& what);
  void forget(MissionKey key);
  void renew_loop();
  std::vector<MissionKey> renew_round();  // renews; returns the missions found lost
  void report_lost(const std::vector<MissionKey>& lost);

  Options options_;
  std::unique_ptr<Pool> pool_;
  std::unique_ptr<Pool> lease_pool_;  // one connection of its own, for renew()
  std::mutex renew_lock_;             // one renewal at a time

  std::mutex lock_;  // held_, valid_until_
  std::map<MissionKey, Held> held_;
  std::uint64_t round_ = 0;  // renewal rounds begun
  std::chrono::steady_clock::time_point valid_until_;
  std::mutex claim_lock_;  // one claim at a time

  std::mutex handler_lock_;
  LostHandler handler_;

  std::mutex stop_lock_;
  std::condition_variable stop_cv_;
  bool stopping_ = false;
  std::thread renewer_;
};

}  // namespace uavroute::server
