// The missions of one server and the methods on them, without sockets.
//
// Each mission has its own lock: its changes apply one at a time (a
// connection's own requests in the order it sent them), while other
// missions go on in parallel on other threads. A mutation is validated and
// applied, then committed to the store, then answered; if the store refuses
// it, the mission is rebuilt from the store (without the change) and the
// caller gets a storage error. Subscribers get `routes.changed` with only
// the routes that changed.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "incremental/mission.hpp"
#include "server/store.hpp"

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
};

class Service {
 public:
  /// `store` may be null (nothing is persisted: tests).
  explicit Service(Store* store);

  /// Rebuilds every stored mission and verifies it; returns the reports.
  std::vector<std::pair<std::string, VerifyReport>> restore();

  /// One method call. Throws RpcError or uavroute::Error on failure, in
  /// which case nothing changed.
  json call(const std::string& method, const json& params,
            const std::shared_ptr<Subscriber>& caller);

  /// Background work for missions left alone for `idle_ms`: a longer route
  /// improvement (publishing better routes as ordinary route changes) and,
  /// for one-UAV missions, the tighter Held–Karp bound. Each mission is
  /// improved once per version; busy missions are skipped.
  void improve_idle(double idle_ms, double budget_ms);

  /// Forget a subscriber everywhere (its connection closed).
  void forget(const Subscriber* subscriber);

  ServiceStats& stats() { return stats_; }
  /// Records one request's latency (milliseconds) for server.stats.
  void record_latency(double ms);

 private:
  // Served routes are improved after every change (the forest's MVA routes
  // stay the guarantee); see docs/incremental.md.
  static Mission::Options mission_options() {
    Mission::Options o;
    o.improve = true;
    return o;
  }
  struct Entry {
    std::mutex lock;
    Mission mission{mission_options()};
    std::vector<std::weak_ptr<Subscriber>> subscribers;
    std::chrono::steady_clock::time_point last_change = std::chrono::steady_clock::now();
    std::uint64_t idle_done = static_cast<std::uint64_t>(-1);  // version last improved
  };
  std::shared_ptr<Entry> find(const json& params, std::string& name);
  json apply(Entry& e, const std::string& name, const std::string& method, const json& params,
             bool persist);
  void notify(Entry& e, const std::string& name, const ChangeResult& change);
  static void apply_create(Mission& m, const json& params);
  // Rebuilds a mission from its stored log; false if it was never created.
  bool replay(Entry& e, const StoredMission& stored);

  Store* store_;
  std::mutex registry_lock_;
  std::map<std::string, std::shared_ptr<Entry>> missions_;
  ServiceStats stats_;
  std::mutex latency_lock_;
  std::vector<double> latencies_;  // a ring of the last 10,000
  std::size_t latency_next_ = 0;
};

}  // namespace uavroute::server
