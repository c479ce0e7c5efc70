#include "server/service.hpp"

#include <algorithm>
#include <array>

#include <spdlog/spdlog.h>

#include "core/checks.hpp"
#include "core/error.hpp"
#include "server/mission_map.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/protocol/read.hpp"
#include "server/protocol/values_json.hpp"
#include "server/service_metrics.hpp"

namespace uavroute::server {

using namespace protocol;

Service::Service(Store* store) : Service(store, Options{}) {}
Service::Service(Store* store, Options options) : store_(store), options_(options) {
  auto& r = metrics::default_registry();
  r.gauge_callback("uavroute_missions", "Missions held (any state).",
                   [c = counts_] { return static_cast<double>(c->missions.load()); });
  r.gauge_callback("uavroute_destinations", "Live destinations over all missions.",
                   [c = counts_] { return static_cast<double>(c->destinations.load()); });
}

std::string Service::mission_param(const json& params) const {
  const std::string name = read_string(params, "", "mission");
  try {
    check_name(name, "mission");
  } catch (const Error& e) {
    throw from_core(e);
  }
  return name;
}

Service::EntryPtr Service::find_entry(const std::string& name) {
  EntryPtr e;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    const auto it = missions_.find(name);
    if (it != missions_.end()) e = it->second;
  }
  // Unknown here: a shared store may have it. Lost here: claimed again,
  // unless another server holds it now.
  if (!e || !still_held(e)) return claim_entry(name);
  return e;
}

void Service::check_live(const Entry& e, const std::string& name) const {
  switch (e.state) {
    case State::live:
      return;
    case State::restoring:
      throw ProtocolError(kMissionRestoring, "mission",
                          "'" + name + "' is being restored from the store; try again shortly");
    case State::unavailable:
      throw ProtocolError(kMissionUnavailable, "mission",
                          "'" + name + "' could not be restored: " + e.problem);
    case State::deleted:
      throw ProtocolError(kUnknownMission, "mission", "no mission '" + name + "'");
  }
}

json Service::call(std::string_view method, const json& raw_params,
                   const std::shared_ptr<Subscriber>& caller) {
  using Handler = json (*)(Service&, const json&, const std::shared_ptr<Subscriber>&);
  // One dispatch table, indexed by the protocol's method number.
  static const auto table = [] {
    std::array<Handler, kMethodCount> t{};
    auto set = [&t](Method m, Handler h) { t[static_cast<std::size_t>(m)] = h; };
    set(Method::mission_create,
        [](Service& s, const json& p, const auto& c) { return s.create(p, c); });
    set(Method::mission_delete,
        [](Service& s, const json& p, const auto& c) { return s.remove_mission(p, c); });
    set(Method::mission_list,
        [](Service& s, const json& p, const auto& c) { return s.list(p, c); });
    set(Method::mission_verify,
        [](Service& s, const json& p, const auto& c) { return s.verify(p, c); });
    set(Method::mission_improve,
        [](Service& s, const json& p, const auto& c) { return s.improve(p, c); });
    set(Method::mission_subscribe,
        [](Service& s, const json& p, const auto& c) { return s.subscribe(p, c, true); });
    set(Method::mission_unsubscribe,
        [](Service& s, const json& p, const auto& c) { return s.subscribe(p, c, false); });
    set(Method::routes_get,
        [](Service& s, const json& p, const auto& c) { return s.routes(p, c); });
    set(Method::destinations_add, [](Service& s, const json& p, const auto& c) {
      return s.change(p, c, "destinations.add");
    });
    set(Method::destinations_remove, [](Service& s, const json& p, const auto& c) {
      return s.change(p, c, "destinations.remove");
    });
    set(Method::uavs_add,
        [](Service& s, const json& p, const auto& c) { return s.change(p, c, "uavs.add"); });
    set(Method::uavs_remove,
        [](Service& s, const json& p, const auto& c) { return s.change(p, c, "uavs.remove"); });
    set(Method::uavs_update,
        [](Service& s, const json& p, const auto& c) { return s.change(p, c, "uavs.update"); });
    set(Method::uavs_set_home,
        [](Service& s, const json& p, const auto& c) { return s.change(p, c, "uavs.set_home"); });
    set(Method::mission_set_objective, [](Service& s, const json& p, const auto& c) {
      return s.change(p, c, "mission.set_objective");
    });
    set(Method::terminals_add,
        [](Service& s, const json& p, const auto& c) { return s.change(p, c, "terminals.add"); });
    set(Method::terminals_remove, [](Service& s, const json& p, const auto& c) {
      return s.change(p, c, "terminals.remove");
    });
    set(Method::server_stats,
        [](Service& s, const json& p, const auto& c) { return s.stats(p, c); });
    set(Method::mission_map,
        [](Service& s, const json& p, const auto&) { return mission_map(s, p); });
    set(Method::session_auth,
        [](Service& s, const json& p, const auto& c) { return s.auth(p, c); });
    return t;
  }();
  const MethodInfo* info = find_method(method);
  if (!info) {
    throw ProtocolError(kMethodNotFound, "method", "unknown method '" + printable(method) + "'");
  }
  static const json empty = json::object();
  const json& params = raw_params.is_null() ? empty : raw_params;
  if (!params.is_object()) throw ProtocolError(kInvalidParams, "params", "expected an object");
  return table[static_cast<std::size_t>(info->method)](*this, params, caller);
}

json Service::list(const json& p, const std::shared_ptr<Subscriber>&) {
  require_object(p, "", {});
  std::vector<std::pair<std::string, EntryPtr>> all;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    all.assign(missions_.begin(), missions_.end());
  }
  json out = json::array();
  for (auto& [name, e] : all) {
    std::lock_guard<std::mutex> lock(e->lock);
    if (e->state == State::deleted) continue;
    json item = {{"mission", name}};
    if (e->state == State::live) {
      item.update({{"state", "live"},
                   {"version", e->mission.version()},
                   {"uavs", e->mission.uav_count()},
                   {"destinations", e->mission.destination_count()},
                   {"objective", objective_name(e->mission.objective())},
                   {"cost", e->mission.objective_cost()},
                   {"lower_bound", e->mission.lower_bound()}});
      if (e->mission.origin()) item["frame"] = "wgs84";
      if (e->mission.max_uavs()) {
        item["max_uavs"] = *e->mission.max_uavs();
        item["flying"] = e->mission.flying();
      }
    } else {
      item["state"] = e->state == State::restoring ? "restoring" : "unavailable";
      if (!e->problem.empty()) item["problem"] = e->problem;
    }
    out.push_back(std::move(item));
  }
  return {{"missions", out}};
}

json Service::stats(const json& p, const std::shared_ptr<Subscriber>&) {
  require_object(p, "", {});
  std::size_t missions = 0;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    missions = missions_.size();
  }
  const LatencyHistogram& h = stats_.latency;
  return {{"missions", missions},
          {"connections", stats_.connections.load()},
          {"connections_total", stats_.connections_total.load()},
          {"requests", stats_.requests.load()},
          {"errors", stats_.errors.load()},
          {"latency_ms",
           {{"p50", h.quantile(0.5)},
            {"p90", h.quantile(0.9)},
            {"p99", h.quantile(0.99)},
            {"max", h.max()}}}};
}

json Service::auth(const json& p, const std::shared_ptr<Subscriber>&) {
  // Reached only when the server has no token: the connection answers
  // session.auth itself when it has one (docs/protocol.md, "Access").
  require_object(p, "", {"token"});
  return {{"authenticated", true}};
}

void Service::forget(const Subscriber* subscriber) {
  std::vector<EntryPtr> all;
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

}  // namespace uavroute::server
