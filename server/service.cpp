#include "server/service.hpp"

#include <algorithm>
#include <set>

#include <spdlog/spdlog.h>

#include "core/error.hpp"
#include "server/codec.hpp"
#include "server/json_fields.hpp"
#include "server/rpc_error.hpp"

namespace uavroute::server {

using namespace json_fields;

namespace {

const json& object_params(const json& params) {
  static const json empty = json::object();
  if (params.is_null()) return empty;
  if (!params.is_object()) throw RpcError(kInvalidParams, "params: expected an object");
  return params;
}

std::string mission_name(const json& p) {
  const std::string name = text(p, "", "mission");
  if (name.empty() || name.size() > 200) bad("mission", "must be 1 to 200 characters");
  return name;
}

json change_json(const ChangeResult& c) {
  return {{"version", c.version}, {"changed", c.changed_uavs}};
}

}  // namespace

Service::Service(Store* store) : store_(store) {}

void Service::apply_create(Mission& m, const json& p) {
  only_fields(p, "", {"mission", "uavs", "destinations"});
  const json& uavs = array(p, "", "uavs");
  std::vector<Uav> parsed;
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    parsed.push_back(uav_from_json(uavs[i], "uavs[" + std::to_string(i) + "]"));
  }
  const auto dests = destinations_from_json(
      p.contains("destinations") ? p : json{{"destinations", json::array()}}, "destinations");
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    try {
      m.add_uav(parsed[i]);
    } catch (const Error& e) {
      // Name the field as the caller sent it.
      std::string field = e.field();
      if (field.rfind("uav", 0) == 0) field = "uavs[" + std::to_string(i) + "]" + field.substr(3);
      const std::string what = e.what();
      throw Error(e.code(), field,
                  what.substr(what.find(": ") == std::string::npos ? 0 : what.find(": ") + 2));
    }
  }
  m.add_destinations(dests);
}

std::shared_ptr<Service::Entry> Service::find(const json& params, std::string& name) {
  name = mission_name(params);
  std::lock_guard<std::mutex> g(registry_lock_);
  const auto it = missions_.find(name);
  if (it == missions_.end()) throw RpcError(kUnknownMission, "mission: no mission '" + name + "'");
  return it->second;
}

json Service::apply(Entry& e, const std::string& name, const std::string& method, const json& p,
                    bool persist) {
  Mission& m = e.mission;
  ChangeResult change;
  if (method == "destinations.add") {
    only_fields(p, "", {"mission", "destinations"});
    change = m.add_destinations(destinations_from_json(p, "destinations"));
  } else if (method == "destinations.remove") {
    only_fields(p, "", {"mission", "ids"});
    change = m.remove_destinations(strings(p, "", "ids", true));
  } else if (method == "uavs.add") {
    only_fields(p, "", {"mission", "uav"});
    if (!p.contains("uav")) bad("uav", "missing");
    change = m.add_uav(uav_from_json(p.at("uav"), "uav"));
  } else if (method == "uavs.remove") {
    only_fields(p, "", {"mission", "id"});
    change = m.remove_uav(text(p, "", "id"));
  } else if (method == "uavs.update") {
    only_fields(p, "", {"mission", "uav", "visited"});
    if (!p.contains("uav")) bad("uav", "missing");
    const json& u = p.at("uav");
    only_fields(u, "uav", {"id", "x", "y", "heading"});
    change = m.update_uav(text(u, "uav", "id"), pose_from_json(u, "uav", true),
                          strings(p, "", "visited", false));
  } else if (method == "uavs.set_home") {
    only_fields(p, "", {"mission", "id", "home"});
    if (!p.contains("home")) bad("home", "missing");
    only_fields(p.at("home"), "home", {"x", "y", "heading"});
    change = m.set_home(text(p, "", "id"), pose_from_json(p.at("home"), "home", false));
  } else {
    throw RpcError(kMethodNotFound, "method: unknown method '" + method + "'");
  }
  if (persist && store_) {
    try {
      store_->append(name, method, p.dump());
    } catch (const RpcError&) {
      // The change is applied but not durable: undo it by rebuilding the
      // mission from the store, which does not have it.
      for (const auto& sm : store_->load()) {
        if (sm.name != name) continue;
        Entry rebuilt;
        replay(rebuilt, sm);
        e.mission = std::move(rebuilt.mission);
      }
      throw;
    }
  }
  e.last_change = std::chrono::steady_clock::now();
  notify(e, name, change);
  return change_json(change);
}

void Service::improve_idle(double idle_ms, double budget_ms) {
  std::vector<std::pair<std::string, std::shared_ptr<Entry>>> all;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    all.assign(missions_.begin(), missions_.end());
  }
  const auto now = std::chrono::steady_clock::now();
  for (auto& [name, e] : all) {
    std::unique_lock<std::mutex> lock(e->lock, std::try_to_lock);
    if (!lock.owns_lock()) continue;  // busy: its own changes come first
    if (e->idle_done == e->mission.version()) continue;
    if (std::chrono::duration<double, std::milli>(now - e->last_change).count() < idle_ms) continue;
    const ChangeResult change = e->mission.improve(budget_ms, 16);
    if (!change.changed_uavs.empty()) notify(*e, name, change);
    e->mission.tighten_bound();
    e->idle_done = e->mission.version();
  }
}

void Service::notify(Entry& e, const std::string& name, const ChangeResult& change) {
  if (e.subscribers.empty()) return;
  std::vector<std::string> present, removed;
  for (const std::string& id : change.changed_uavs) {
    (e.mission.has_uav(id) ? present : removed).push_back(id);
  }
  const json note = {{"jsonrpc", "2.0"},
                     {"method", "routes.changed"},
                     {"params",
                      {{"mission", name},
                       {"version", change.version},
                       {"cost", e.mission.cost()},
                       {"lower_bound", e.mission.lower_bound()},
                       {"routes", routes_to_json(e.mission.routes(present))},
                       {"removed", removed}}}};
  const std::string line = note.dump();
  auto& subs = e.subscribers;
  subs.erase(std::remove_if(subs.begin(), subs.end(),
                            [](const std::weak_ptr<Subscriber>& w) { return w.expired(); }),
             subs.end());
  for (const auto& w : subs) {
    if (auto s = w.lock()) s->deliver(line);
  }
}

json Service::call(const std::string& method, const json& raw_params,
                   const std::shared_ptr<Subscriber>& caller) {
  static const std::set<std::string> kMethods = {
      "mission.create",    "mission.delete",      "mission.list",   "mission.verify",
      "mission.subscribe", "mission.unsubscribe", "server.stats",   "routes.get",
      "destinations.add",  "destinations.remove", "uavs.add",       "uavs.remove",
      "uavs.update",       "uavs.set_home",       "mission.improve"};
  if (!kMethods.count(method)) {
    throw RpcError(kMethodNotFound, "method: unknown method '" + method + "'");
  }
  const json& p = object_params(raw_params);
  if (method == "mission.create") {
    const std::string name = mission_name(p);
    {
      std::lock_guard<std::mutex> g(registry_lock_);
      if (missions_.count(name)) {
        throw RpcError(kMissionExists, "mission: '" + name + "' already exists");
      }
    }
    auto entry = std::make_shared<Entry>();
    apply_create(entry->mission, p);  // all validation happens before anything is kept
    std::lock_guard<std::mutex> g(registry_lock_);
    if (missions_.count(name))
      throw RpcError(kMissionExists, "mission: '" + name + "' already exists");
    if (store_) store_->append(name, "mission.create", p.dump());
    missions_.emplace(name, entry);
    return {{"mission", name}, {"version", entry->mission.version()}};
  }
  if (method == "mission.delete") {
    only_fields(p, "", {"mission"});
    std::string name;
    auto e = find(p, name);
    std::lock_guard<std::mutex> lock(e->lock);
    if (store_) store_->delete_mission(name);
    std::lock_guard<std::mutex> g(registry_lock_);
    missions_.erase(name);
    return {{"mission", name}, {"deleted", true}};
  }
  if (method == "mission.list") {
    only_fields(p, "", {});
    std::vector<std::pair<std::string, std::shared_ptr<Entry>>> all;
    {
      std::lock_guard<std::mutex> g(registry_lock_);
      all.assign(missions_.begin(), missions_.end());
    }
    json list = json::array();
    for (auto& [name, e] : all) {
      std::lock_guard<std::mutex> lock(e->lock);
      list.push_back({{"mission", name},
                      {"version", e->mission.version()},
                      {"uavs", e->mission.uav_count()},
                      {"destinations", e->mission.destination_count()},
                      {"cost", e->mission.cost()},
                      {"lower_bound", e->mission.lower_bound()}});
    }
    return {{"missions", list}};
  }
  if (method == "server.stats") {
    only_fields(p, "", {});
    std::vector<double> lat;
    {
      std::lock_guard<std::mutex> g(latency_lock_);
      lat = latencies_;
    }
    std::sort(lat.begin(), lat.end());
    auto q = [&](double f) {
      return lat.empty() ? 0.0
                         : lat[std::min(lat.size() - 1, static_cast<std::size_t>(f * lat.size()))];
    };
    std::size_t missions = 0;
    {
      std::lock_guard<std::mutex> g(registry_lock_);
      missions = missions_.size();
    }
    return {{"missions", missions},
            {"connections", stats_.connections.load()},
            {"connections_total", stats_.connections_total.load()},
            {"requests", stats_.requests.load()},
            {"errors", stats_.errors.load()},
            {"latency_ms",
             {{"p50", q(0.5)},
              {"p90", q(0.9)},
              {"p99", q(0.99)},
              {"max", lat.empty() ? 0.0 : lat.back()}}}};
  }
  std::string name;
  auto e = find(p, name);
  std::lock_guard<std::mutex> lock(e->lock);
  Mission& m = e->mission;
  if (method == "routes.get") {
    only_fields(p, "", {"mission", "uavs"});
    const auto routes = m.routes(strings(p, "", "uavs", false));
    const double lb = m.lower_bound();
    return {{"mission", name},
            {"version", m.version()},
            {"cost", m.cost()},
            {"lower_bound", lb},
            {"gap", lb > 0 ? json(m.cost() / lb - 1.0) : json(nullptr)},
            {"routes", routes_to_json(routes)}};
  }
  if (method == "mission.verify") {
    only_fields(p, "", {"mission"});
    const VerifyReport report = m.verify();
    if (!report.ok) {
      // Never kept silently: the rebuilt state has replaced the incremental one.
      spdlog::error("mission '{}' failed verification ({}); the rebuilt state replaced it", name,
                    report.detail);
    }
    json out = verify_to_json(report);
    out["mission"] = name;
    out["version"] = m.version();
    return out;
  }
  if (method == "mission.improve") {
    // Routes only: not a change of the mission's state, so not stored.
    only_fields(p, "", {"mission", "budget_ms", "headings"});
    const double budget = number(p, "", "budget_ms", 50.0);
    if (budget < 0 || budget > 10000) bad("budget_ms", "must be between 0 and 10000");
    const double k = number(p, "", "headings", 16.0);
    if (k < 1 || k > 64 || k != static_cast<int>(k))
      bad("headings", "must be a whole number from 1 to 64");
    const ChangeResult change = m.improve(budget, static_cast<int>(k));
    if (!change.changed_uavs.empty()) notify(*e, name, change);
    return change_json(change);
  }
  if (method == "mission.subscribe" || method == "mission.unsubscribe") {
    only_fields(p, "", {"mission"});
    auto& subs = e->subscribers;
    subs.erase(std::remove_if(subs.begin(), subs.end(),
                              [&](const std::weak_ptr<Subscriber>& w) {
                                auto s = w.lock();
                                return !s || s == caller;
                              }),
               subs.end());
    const bool on = method == "mission.subscribe";
    if (on && caller) subs.push_back(caller);
    return {{"mission", name}, {"version", m.version()}, {"subscribed", on}};
  }
  return apply(*e, name, method, p, true);
}

void Service::forget(const Subscriber* subscriber) {
  std::vector<std::shared_ptr<Entry>> all;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    for (auto& [n, e] : missions_)
      all.push_back(e);
  }
  for (auto& e : all) {
    std::lock_guard<std::mutex> lock(e->lock);
    auto& subs = e->subscribers;
    subs.erase(std::remove_if(subs.begin(), subs.end(),
                              [&](const std::weak_ptr<Subscriber>& w) {
                                auto s = w.lock();
                                return !s || s.get() == subscriber;
                              }),
               subs.end());
  }
}

void Service::record_latency(double ms) {
  std::lock_guard<std::mutex> g(latency_lock_);
  if (latencies_.size() < 10000) {
    latencies_.push_back(ms);
  } else {
    latencies_[latency_next_] = ms;
    latency_next_ = (latency_next_ + 1) % latencies_.size();
  }
}

bool Service::replay(Entry& e, const StoredMission& sm) {
  bool created = false;
  for (const StoredChange& c : sm.changes) {
    const json p = json::parse(c.params);
    if (c.method == "mission.create") {
      e.mission = Mission(mission_options());  // a later create starts the mission over
      apply_create(e.mission, p);
      created = true;
    } else if (created) {
      apply(e, sm.name, c.method, p, false);
    }
  }
  return created;
}

std::vector<std::pair<std::string, VerifyReport>> Service::restore() {
  std::vector<std::pair<std::string, VerifyReport>> reports;
  if (!store_) return reports;
  for (const StoredMission& sm : store_->load()) {
    auto entry = std::make_shared<Entry>();
    if (!replay(*entry, sm)) continue;
    reports.emplace_back(sm.name, entry->mission.verify());
    std::lock_guard<std::mutex> g(registry_lock_);
    missions_[sm.name] = entry;
  }
  return reports;
}

}  // namespace uavroute::server
