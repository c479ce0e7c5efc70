// The queries on one mission: routes (paged), verify, improve, subscribe,
// and the notifications every change publishes.
#include <spdlog/spdlog.h>

#include <algorithm>

#include "core/error.hpp"
#include "server/mission_frame.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/protocol/read.hpp"
#include "server/protocol/routes_text.hpp"
#include "server/protocol/values_json.hpp"
#include "server/service.hpp"

namespace uavroute::server {

using namespace protocol;

namespace {

// Legs [from, from + count) of a route, with its sequence cut to match; the
// route's own length and the slice's place are kept.
json route_slice(const MissionRoute& r, std::size_t from, std::size_t count,
                 const WireFrame& wire) {
  json j = route_to_json(r, wire.frame, wire.end);
  const std::size_t total = r.legs.size();
  if (from == 0 && count >= total) return j;
  json legs = json::array(), seq = json::array();
  for (std::size_t i = from; i < from + count && i < total; ++i) {
    legs.push_back(std::move(j["legs"][i]));
    if (i < r.sequence.size()) seq.push_back(r.sequence[i]);
  }
  j["legs"] = std::move(legs);
  j["sequence"] = std::move(seq);
  j["offset"] = from;
  j["legs_total"] = total;
  return j;
}

}  // namespace

json Service::routes(const json& p, const std::shared_ptr<Subscriber>&) {
  const RoutesQuery q = routes_query_from_json(p);
  const std::string name = mission_param(p);
  const EntryPtr e = find_entry(name);
  std::lock_guard<std::mutex> lock(e->lock);
  check_live(*e, name);
  const Mission& m = e->mission;
  const WireFrame wire = wire_frame(m);
  std::vector<MissionRoute> all;
  try {
    all = m.routes(q.uavs);
  } catch (const Error& err) {
    throw from_core(err);
  }
  std::size_t first = 0, offset = 0;
  if (q.after) {
    const auto it = std::find_if(all.begin(), all.end(),
                                 [&](const MissionRoute& r) { return r.uav == q.after->uav; });
    if (it == all.end()) throw ProtocolError(kUnknownId, "after.uav", "no such route to resume");
    first = static_cast<std::size_t>(it - all.begin());
    offset = q.after->offset;
    if (offset > it->legs.size()) bad_field("after.offset", "beyond the route's legs");
  }
  // Whole routes while they fit; a route longer than what is left is cut,
  // and `next` says where the following answer resumes.
  json out = json::array();
  std::size_t budget = q.max_legs;
  json next = nullptr;
  for (std::size_t i = first; i < all.size(); ++i) {
    const std::size_t from = i == first ? offset : 0;
    const std::size_t left = all[i].legs.size() - from;
    if (budget == 0) {
      next = {{"uav", all[i].uav}, {"offset", from}};
      break;
    }
    const std::size_t take = std::min(left, budget);
    out.push_back(route_slice(all[i], from, take, wire));
    budget -= take;
    if (take < left) {
      next = {{"uav", all[i].uav}, {"offset", from + take}};
      break;
    }
  }
  json result = plan_summary_to_json(m);
  result["mission"] = name;
  result["version"] = m.version();
  result["routes"] = std::move(out);
  if (wire.frame.geographic()) wire.frame.describe(result);
  if (!next.is_null()) result["next"] = std::move(next);
  return result;
}

json Service::verify(const json& p, const std::shared_ptr<Subscriber>&) {
  require_object(p, "", {"mission"});
  const std::string name = mission_param(p);
  const EntryPtr e = find_entry(name);
  std::lock_guard<std::mutex> lock(e->lock);
  check_live(*e, name);
  const VerifyReport report = e->mission.verify();
  if (!report.ok) {
    // Never kept silently: the rebuilt state has replaced the incremental one.
    spdlog::error("mission '{}' failed verification ({}); the rebuilt state replaced it", name,
                  report.detail);
  }
  if (report.replaced) {
    // Other routes: a new version (within the reserved ones, so that a
    // restart still publishes above it), told to the subscribers.
    if (!reserve_for_improvement(*e)) {
      spdlog::warn("mission '{}': the replacement's version could not be reserved", name);
    }
    e->mission.raise_version(e->mission.version() + 1);
    ChangeResult change{e->mission.version(), {}};
    for (const MissionRoute& r : e->mission.routes())
      change.changed_uavs.push_back(r.uav);
    std::sort(change.changed_uavs.begin(), change.changed_uavs.end());
    notify(*e, name, change);
  }
  json out = verify_to_json(report);
  out["mission"] = name;
  out["version"] = e->mission.version();
  return out;
}

json Service::improve(const json& p, const std::shared_ptr<Subscriber>&) {
  // The plan only: not a change of the mission's state, so not logged.
  const ImproveQuery q = improve_query_from_json(p);
  const std::string name = mission_param(p);
  const EntryPtr e = find_entry(name);
  std::lock_guard<std::mutex> lock(e->lock);
  check_live(*e, name);
  if (!reserve_for_improvement(*e)) {
    throw ProtocolError(kStorageFailure, "", "the store could not reserve a version");
  }
  const ChangeResult change =
      e->mission.improve(std::min(q.budget_ms, options_.max_improve_ms), q.headings);
  if (!change.changed_uavs.empty()) notify(*e, name, change);
  return change_to_json(change);
}

json Service::subscribe(const json& p, const std::shared_ptr<Subscriber>& caller, bool on) {
  require_object(p, "", {"mission"});
  const std::string name = mission_param(p);
  const EntryPtr e = find_entry(name);
  std::lock_guard<std::mutex> lock(e->lock);
  check_live(*e, name);
  auto& subs = e->subscribers;
  subs.erase(std::remove_if(subs.begin(), subs.end(),
                            [&](const std::weak_ptr<Subscriber>& w) {
                              auto s = w.lock();
                              return !s || s == caller;
                            }),
             subs.end());
  if (on && caller) subs.push_back(caller);
  return {{"mission", name}, {"version", e->mission.version()}, {"subscribed", on}};
}

void Service::notify(Entry& e, const std::string& name, const ChangeResult& change) {
  if (e.subscribers.empty()) return;
  std::vector<std::string> present, removed;
  for (const std::string& id : change.changed_uavs)
    (e.mission.has_uav(id) ? present : removed).push_back(id);
  const std::vector<MissionRoute> routes = e.mission.routes(present);
  std::size_t legs = 0;
  for (const MissionRoute& r : routes)
    legs += r.legs.size();
  json params = plan_summary_to_json(e.mission);
  params["mission"] = name;
  params["version"] = change.version;
  params["removed"] = removed;
  const WireFrame wire = wire_frame(e.mission);
  if (wire.frame.geographic()) wire.frame.describe(params);
  std::string routes_raw;  // written straight to text: it is on every change's path
  if (legs <= kMaxLegsPerAnswer) {
    routes_raw = routes_text(routes, wire.frame, wire.end);
  } else {
    // Too large for one line: each changed route's summary; routes.get
    // pages through the legs.
    json summary = json::array();
    for (const MissionRoute& r : routes) {
      summary.push_back({{"uav", r.uav},
                         {"length", r.length},
                         {"time", r.time},
                         {"stops", r.sequence.size()},
                         {"end", r.end}});
    }
    routes_raw = dump(summary);
    params["routes_omitted"] = true;
  }
  const std::string line = R"({"jsonrpc":"2.0","method":"routes.changed","params":)" +
                           dump_with_raw(params, "routes", routes_raw) + "}";
  auto& subs = e.subscribers;
  subs.erase(std::remove_if(subs.begin(), subs.end(),
                            [](const std::weak_ptr<Subscriber>& w) { return w.expired(); }),
             subs.end());
  for (const auto& w : subs) {
    if (auto s = w.lock()) s->deliver(line);
  }
}

}  // namespace uavroute::server
