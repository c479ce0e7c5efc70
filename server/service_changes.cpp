// The path of one change: decode, validate, append, apply, answer, publish;
// mission creation and deletion; versions reserved for improvements.
#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "server/mission_frame.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/protocol/read.hpp"
#include "server/protocol/values_json.hpp"
#include "server/service.hpp"
#include "server/service_metrics.hpp"

namespace uavroute::server {

using namespace protocol;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Changes that change nothing keep the version and are not logged.
bool is_noop(const Command& c) {
  if (const auto* a = std::get_if<AddDestinations>(&c)) return a->destinations.empty();
  if (const auto* r = std::get_if<RemoveDestinations>(&c)) return r->ids.empty();
  if (const auto* a = std::get_if<AddTerminals>(&c)) return a->terminals.empty();
  if (const auto* r = std::get_if<RemoveTerminals>(&c)) return r->ids.empty();
  return false;
}

void validate_or_throw(const Command& c, const Mission& m) {
  try {
    validate(c, m);
  } catch (const Error& e) {
    throw from_core(e);
  }
}

// Milliseconds between successive calls.
class Laps {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }
  double since() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - last_)
        .count();
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

json Service::create(const json& p, const std::shared_ptr<Subscriber>&) {
  const Command cmd = command_from_json("mission.create", p);
  const std::string name = mission_param(p);
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    if (missions_.count(name)) {
      throw ProtocolError(kMissionExists, "mission", "'" + name + "' already exists");
    }
    if (missions_.size() >= options_.max_missions) {
      throw ProtocolError(
          kLimitExceeded, "mission",
          "the server holds " + std::to_string(missions_.size()) + " missions, its limit");
    }
  }
  auto entry = std::make_shared<Entry>();
  entry->mission = Mission(mission_options());
  validate_or_throw(cmd, entry->mission);
  // Built before anyone can see it; it becomes visible only once stored.
  const ChangeResult r = apply(cmd, entry->mission);
  std::lock_guard<std::mutex> g(registry_lock_);
  if (missions_.count(name)) {
    throw ProtocolError(kMissionExists, "mission", "'" + name + "' already exists");
  }
  if (store_) {
    const auto t0 = std::chrono::steady_clock::now();
    entry->key = store_->create(name, std::get<CreateMission>(cmd), r.version);
    ServiceMetrics::get().store_commit.observe(seconds_since(t0));
  }
  entry->reserved_version = r.version;
  missions_.emplace(name, entry);
  counts_->missions++;
  count_destinations(static_cast<std::int64_t>(entry->mission.destination_count()));
  return {{"mission", name}, {"version", r.version}};
}

json Service::change(const json& p, const std::shared_ptr<Subscriber>&, std::string_view method) {
  // Positions and headings are in the mission's frame: the one of the
  // mission the request names (the plane when there is none; the request
  // then fails on its mission as before, after its own fields are checked).
  std::optional<LatLon> origin;
  if (p.is_object() && p.contains("mission") && p.at("mission").is_string()) {
    with_live_mission(p.at("mission").get<std::string>(),
                      [&](const Mission& m) { origin = m.origin(); });
  }
  Command cmd = command_from_json(method, p, frame_of(origin));
  const std::string name = mission_param(p);
  const EntryPtr e = find_entry(name);
  Laps laps;  // for the debug log: where a change's time goes
  std::lock_guard<std::mutex> lock(e->lock);
  const double waited = laps.lap();
  check_live(*e, name);
  Mission& m = e->mission;
  // Created again under its name in another frame meanwhile: read again.
  if (m.origin() != origin) cmd = command_from_json(method, p, frame_of(m.origin()));
  validate_or_throw(cmd, m);
  if (is_noop(cmd)) return change_to_json({m.version(), {}});
  const std::uint64_t version = m.version() + 1;
  // Logged first: a failed append changes nothing.
  laps.lap();
  if (store_) {
    store_->append(e->key, version, cmd);
    ServiceMetrics::get().store_commit.observe(laps.since() / 1000.0);
  }
  const double logged = laps.lap();
  const auto destinations_before = static_cast<std::int64_t>(m.destination_count());
  ChangeResult r;
  try {
    r = uavroute::apply(cmd, m);  // not std::apply (cmd is not const)
  } catch (const std::exception& ex) {
    // A validated command that the engine cannot apply is a bug; the log
    // has it, so the mission is taken out of service rather than diverge
    // from its log.
    e->state = State::unavailable;
    e->problem = std::string("the engine failed on an acknowledged change: ") + ex.what();
    spdlog::critical("mission '{}': {}", name, e->problem);
    throw ProtocolError(kInternalError, "", e->problem);
  }
  if (r.version != version) {
    spdlog::critical("mission '{}': change applied as version {}, logged as {}", name, r.version,
                     version);
  }
  ServiceMetrics::get().changes.inc();
  count_destinations(static_cast<std::int64_t>(m.destination_count()) - destinations_before);
  e->reserved_version = std::max(e->reserved_version, r.version);
  e->last_change = std::chrono::steady_clock::now();
  const double applied = laps.lap();
  maybe_compact(*e, name);
  const double compacted = laps.lap();
  notify(*e, name, r);
  spdlog::debug(
      "mission '{}': {} as version {}: lock {:.3f} ms, log {:.3f} ms, apply {:.3f} ms, "
      "snapshot {:.3f} ms, notify {:.3f} ms",
      name, method, r.version, waited, logged, applied, compacted, laps.lap());
  return change_to_json(r);
}

json Service::remove_mission(const json& p, const std::shared_ptr<Subscriber>&) {
  require_object(p, "", {"mission"});
  const std::string name = mission_param(p);
  const EntryPtr e = find_entry(name);
  std::lock_guard<std::mutex> lock(e->lock);
  if (e->state == State::deleted) {
    throw ProtocolError(kUnknownMission, "mission", "no mission '" + name + "'");
  }
  if (store_) store_->remove(e->key);
  if (e->state == State::live) {
    count_destinations(-static_cast<std::int64_t>(e->mission.destination_count()));
  }
  counts_->missions--;
  e->state = State::deleted;
  // Requests already holding this entry now find it deleted; a mission
  // created again under the name is a new entry with a new store key.
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    const auto it = missions_.find(name);
    if (it != missions_.end() && it->second == e) missions_.erase(it);
  }
  const std::string line = protocol::dump(
      {{"jsonrpc", "2.0"}, {"method", "mission.deleted"}, {"params", {{"mission", name}}}});
  for (const auto& w : e->subscribers) {
    if (auto s = w.lock()) s->deliver(line);
  }
  e->subscribers.clear();
  return {{"mission", name}, {"deleted", true}};
}

bool Service::reserve_for_improvement(Entry& e) {
  if (!store_ || e.mission.version() < e.reserved_version) return true;
  const std::uint64_t upto = e.mission.version() + options_.version_block;
  try {
    store_->reserve_versions(e.key, upto);
  } catch (const StoreFailure& f) {
    spdlog::warn("cannot reserve versions: {}", f.what());
    return false;
  }
  e.reserved_version = upto;
  return true;
}

void Service::maybe_compact(Entry& e, const std::string& name) {
  if (!store_ || store_->records_since_snapshot(e.key) < options_.snapshot_every) return;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    store_->compact(e.key, e.mission.snapshot());
    ServiceMetrics::get().store_snapshot.observe(seconds_since(t0));
  } catch (const StoreFailure& f) {
    // The log still holds everything; the next change tries again.
    spdlog::warn("mission '{}': snapshot not written: {}", name, f.what());
  }
}

}  // namespace uavroute::server
