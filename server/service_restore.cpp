// Missions rebuilt from the store: from the latest snapshot, then every
// command after it, each checked against the version it was logged with.
#include <spdlog/spdlog.h>

#include "server/service.hpp"
#include "server/service_metrics.hpp"

namespace uavroute::server {

void Service::open_store() {
  if (!store_) return;
  std::lock_guard<std::mutex> g(registry_lock_);
  for (const MissionEntry& m : store_->missions()) {
    auto e = std::make_shared<Entry>();
    e->state = State::restoring;
    e->key = m.key;
    missions_[m.name] = std::move(e);
    counts_->missions++;
  }
}

std::vector<RestoreReport> Service::restore_all() {
  std::vector<std::pair<std::string, EntryPtr>> todo;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    for (auto& [name, e] : missions_) {
      if (e->state == State::restoring) todo.emplace_back(name, e);
    }
  }
  std::vector<RestoreReport> reports;
  for (auto& [name, e] : todo)
    reports.push_back(restore_one(name, e));
  return reports;
}

RestoreReport Service::restore_one(const std::string& name, const EntryPtr& e) {
  const auto t0 = std::chrono::steady_clock::now();
  RestoreReport report;
  report.mission = name;
  // Rebuilt apart from the entry, so that requests meanwhile get a clear
  // "restoring" error instead of waiting.
  Mission m(mission_options());
  std::uint64_t reserved = 0;
  try {
    const StoredMission sm = store_->load(e->key);
    reserved = sm.reserved_version;
    if (sm.snapshot) m = Mission::restore(*sm.snapshot, mission_options());
    for (const StoredCommand& c : sm.commands) {
      const bool create = std::holds_alternative<CreateMission>(c.command);
      if (create && (sm.snapshot || c.seq != 1)) {
        throw std::runtime_error("record " + std::to_string(c.seq) + ": a second create");
      }
      if (!create) m.raise_version(c.version - 1);  // improvements published in between
      validate(c.command, m);
      const ChangeResult r = apply(c.command, m);
      if (r.version != c.version) {
        throw std::runtime_error("record " + std::to_string(c.seq) + " gave version " +
                                 std::to_string(r.version) + ", logged as " +
                                 std::to_string(c.version));
      }
      ++report.replayed;
    }
    // The restored routes are MVA's, repaired by the replayed changes: not
    // what was served before the stop (the optimiser's improvements are not
    // logged), so they are published as a version of their own, above every
    // version served before.
    m.raise_version(std::max(reserved, m.version()) + 1);
    const VerifyReport v = m.verify();
    report.ok = v.ok;
    if (!v.ok) report.problem = "verification: " + v.detail;
  } catch (const std::exception& ex) {
    report.problem = ex.what();
    std::lock_guard<std::mutex> lock(e->lock);
    if (e->state == State::restoring) {
      e->state = State::unavailable;
      e->problem = report.problem;
      ServiceMetrics::get().restore_failures.inc();
    }
    report.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return report;
  }
  std::lock_guard<std::mutex> lock(e->lock);
  if (e->state == State::restoring) {  // not deleted meanwhile
    e->mission = std::move(m);
    e->reserved_version = std::max(reserved, e->mission.version());
    e->state = State::live;
    count_destinations(static_cast<std::int64_t>(e->mission.destination_count()));
  }
  ServiceMetrics::get().restore.observe(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  report.ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace uavroute::server
