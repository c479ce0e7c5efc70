// The missions of one server and the methods on them, without sockets.
//
// The path of one change (docs/architecture.md): the params are decoded into
// a typed command (protocol), validated against the mission under its lock
// (naming the field), appended to the store, applied, answered with the new
// version, and published to subscribers with only the routes that changed.
// A failed validation or append changes nothing. Each mission has its own
// lock: its changes apply one at a time, in the order they take it, while
// other missions go on in parallel on other threads.
//
// Versions only grow, across restarts too: every logged change carries the
// version it produced, and before an improvement of the served routes is
// published with a version beyond what the store has reserved, a block of
// versions is reserved (docs/protocol.md, "Versions").
//
// A mission is `restoring` from the moment the server starts until its log
// is replayed, then `live`; a mission whose log cannot be replayed is
// `unavailable` (error -32012) and never blocks the others.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "incremental/mission.hpp"
#include "server/latency_histogram.hpp"
#include "server/protocol/methods.hpp"
#include "server/store/store.hpp"

namespace uavroute::server {

using nlohmann::json;

/// Someone who receives notifications (a connection).
class Subscriber {
 public:
  virtual ~Subscriber() = default;
  /// Queues one line (without the newline); must not block.
  virtual void deliver(std::string line) = 0;
};

struct ServiceStats {
  std::atomic<std::uint64_t> requests{0};
  std::atomic<std::uint64_t> errors{0};
  std::atomic<std::uint64_t> connections{0};
  std::atomic<std::uint64_t> connections_total{0};
  LatencyHistogram latency;
};

struct RestoreReport {
  std::string mission;
  bool ok = false;           // restored, verified
  std::string problem;       // why it is unavailable, or what verify found
  std::size_t replayed = 0;  // commands replayed after the snapshot
  double ms = 0.0;
};

class Service {
 public:
  struct Options {
    std::uint64_t snapshot_every = 1000;  // records between snapshots of a mission
    std::uint64_t version_block = 1024;   // versions reserved at a time for improvements
    std::size_t max_missions = 100'000;
    double max_improve_ms = 1000.0;  // the most mission.improve may spend
  };

  /// `store` may be null (nothing is persisted: tests).
  explicit Service(Store* store);
  Service(Store* store, Options options);

  /// Registers every stored mission as restoring (cheap: names only). Call
  /// before listening, then restore_all() while serving.
  void open_store();
  /// Replays and verifies every restoring mission; one report each.
  std::vector<RestoreReport> restore_all();

  /// One method call. Throws protocol::ProtocolError, uavroute::Error or
  /// StoreFailure on failure, in which case nothing changed.
  json call(std::string_view method, const json& params, const std::shared_ptr<Subscriber>& caller);

  /// One round of the continuous optimiser (server/plan_optimiser.hpp): the
  /// next mission whose plan may still improve, in turn, is searched for
  /// `slice_ms` without its lock and the result served if still valid and
  /// shorter (published as an ordinary route change). A mission whose last
  /// slices found nothing waits for its next change; a one-UAV mission then
  /// gets the tighter Held–Karp bound. Returns whether a mission was worked
  /// on. `stop` (may be null) ends the search at once.
  bool optimise_next(double slice_ms, const std::atomic<bool>* stop = nullptr, int headings = 16);

  /// With a store shared by several servers: drop the missions the store
  /// reports taken over by another server, telling their subscribers where
  /// they went (`mission.moved`). Call once after open_store(); stop with
  /// store->on_lost({}) before the service goes.
  void follow_ownership();

  /// Forget a subscriber everywhere (its connection closed).
  void forget(const Subscriber* subscriber);

  /// Runs f(const Mission&) under the mission's lock when `name` is a live
  /// mission, and says whether it was (readers such as the live map: keep
  /// f short, it holds the mission's changes back).
  template <typename F>
  bool with_live_mission(const std::string& name, F&& f) {
    EntryPtr e;
    {
      std::lock_guard<std::mutex> g(registry_lock_);
      const auto it = missions_.find(name);
      if (it == missions_.end()) return false;
      e = it->second;
    }
    std::lock_guard<std::mutex> lock(e->lock);
    if (e->state != State::live) return false;
    f(static_cast<const Mission&>(e->mission));
    return true;
  }

  ServiceStats& stats() { return stats_; }
  void record_latency(double ms) { stats_.latency.record(ms); }

 private:
  enum class State { restoring, live, unavailable, deleted };
  struct Entry {
    std::mutex lock;
    State state = State::live;
    std::string problem;  // why it is unavailable
    MissionKey key = 0;
    Mission mission;
    std::uint64_t reserved_version = 0;
    std::vector<std::weak_ptr<Subscriber>> subscribers;
    std::chrono::steady_clock::time_point last_change = std::chrono::steady_clock::now();
    // The optimiser's bookkeeping: slices in a row that found nothing for
    // this epoch of the plan, and the version its bound was tightened for.
    std::uint64_t searched_epoch = static_cast<std::uint64_t>(-1);
    int quiet_slices = 0;
    std::uint64_t slices = 0;  // searches run on it (every kColdEvery-th is cold)
    bool searched = false;     // a cold sweep has run since it was created or restored
    std::uint64_t bound_version = static_cast<std::uint64_t>(-1);
  };
  using EntryPtr = std::shared_ptr<Entry>;

  Mission::Options mission_options() const { return {}; }
  bool needs_search(const Entry& e) const;
  void tighten_bound(const std::string& name, const EntryPtr& e);
  EntryPtr find_entry(const std::string& name);
  std::string mission_param(const json& params) const;
  void check_live(const Entry& e, const std::string& name) const;

  json create(const json& params, const std::shared_ptr<Subscriber>&);
  json change(const json& params, const std::shared_ptr<Subscriber>&, std::string_view method);
  json remove_mission(const json& params, const std::shared_ptr<Subscriber>&);
  json list(const json& params, const std::shared_ptr<Subscriber>&);
  json stats(const json& params, const std::shared_ptr<Subscriber>&);
  json routes(const json& params, const std::shared_ptr<Subscriber>&);
  json verify(const json& params, const std::shared_ptr<Subscriber>&);
  json improve(const json& params, const std::shared_ptr<Subscriber>&);
  json subscribe(const json& params, const std::shared_ptr<Subscriber>&, bool on);
  json auth(const json& params, const std::shared_ptr<Subscriber>&);

  // Publishes an improvement's version only once the store has reserved it.
  bool reserve_for_improvement(Entry& e);
  void maybe_compact(Entry& e, const std::string& name);
  void notify(Entry& e, const std::string& name, const ChangeResult& change);
  RestoreReport restore_one(const std::string& name, const EntryPtr& e);
  // Ownership in a shared store (service_ownership.cpp): a mission this
  // server does not have is claimed and restored, one it lost is dropped.
  EntryPtr claim_entry(const std::string& name);
  bool still_held(const EntryPtr& e);
  void drop_lost(MissionKey key, const std::string& owner);

  // Counts behind the missions and destinations gauges; shared with the
  // gauges' callbacks, which may outlive a service in tests.
  struct Counts {
    std::atomic<std::int64_t> missions{0};
    std::atomic<std::int64_t> destinations{0};
  };
  void count_destinations(std::int64_t delta) { counts_->destinations += delta; }

  Store* store_;
  Options options_;
  std::shared_ptr<Counts> counts_ = std::make_shared<Counts>();
  std::mutex registry_lock_;
  std::map<std::string, EntryPtr, std::less<>> missions_;
  std::mutex cursor_lock_;
  std::string cursor_;  // the optimiser's last mission
  ServiceStats stats_;
};

}  // namespace uavroute::server
