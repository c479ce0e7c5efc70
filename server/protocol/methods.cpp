#include "server/protocol/methods.hpp"

#include <array>

#include "server/protocol/read.hpp"

namespace uavroute::protocol {

namespace {

constexpr std::array<MethodInfo, kMethodCount> kMethods = {{
    {"mission.create", Method::mission_create, MethodKind::change},
    {"mission.delete", Method::mission_delete, MethodKind::server},
    {"mission.list", Method::mission_list, MethodKind::server},
    {"mission.verify", Method::mission_verify, MethodKind::query},
    {"mission.improve", Method::mission_improve, MethodKind::query},
    {"mission.subscribe", Method::mission_subscribe, MethodKind::query},
    {"mission.unsubscribe", Method::mission_unsubscribe, MethodKind::query},
    {"routes.get", Method::routes_get, MethodKind::query},
    {"destinations.add", Method::destinations_add, MethodKind::change},
    {"destinations.remove", Method::destinations_remove, MethodKind::change},
    {"uavs.add", Method::uavs_add, MethodKind::change},
    {"uavs.remove", Method::uavs_remove, MethodKind::change},
    {"uavs.update", Method::uavs_update, MethodKind::change},
    {"uavs.set_home", Method::uavs_set_home, MethodKind::change},
    {"mission.set_objective", Method::mission_set_objective, MethodKind::change},
    {"server.stats", Method::server_stats, MethodKind::server},
    {"session.auth", Method::session_auth, MethodKind::session},
    {"mission.map", Method::mission_map, MethodKind::query},
    {"terminals.add", Method::terminals_add, MethodKind::change},
    {"terminals.remove", Method::terminals_remove, MethodKind::change},
}};

}  // namespace

std::span<const MethodInfo> methods() {
  return kMethods;
}

const MethodInfo* find_method(std::string_view name) {
  for (const MethodInfo& m : kMethods) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::string_view method_name(Method m) {
  for (const MethodInfo& info : kMethods) {
    if (info.method == m) return info.name;
  }
  return "?";
}

RoutesQuery routes_query_from_json(const nlohmann::json& p) {
  require_object(p, "", {"mission", "uavs", "after", "max_legs"});
  RoutesQuery q;
  q.uavs = read_strings(p, "", "uavs", false);
  if (p.contains("after")) {
    const auto& a = read_object(p, "", "after");
    require_object(a, "after", {"uav", "offset"});
    q.after = RoutesQuery::Cursor{
        read_string(a, "after", "uav"),
        static_cast<std::size_t>(read_integer(a, "after", "offset", 0, 1'000'000'000))};
  }
  q.max_legs = static_cast<std::size_t>(read_integer(
      p, "", "max_legs", 1, static_cast<long long>(kMaxLegsPerAnswer), kMaxLegsPerAnswer));
  return q;
}

ImproveQuery improve_query_from_json(const nlohmann::json& p) {
  require_object(p, "", {"mission", "budget_ms", "headings"});
  ImproveQuery q;
  q.budget_ms = read_number(p, "", "budget_ms", 50.0);
  if (q.budget_ms < 0 || q.budget_ms > kMaxImproveMs) {
    bad_field("budget_ms", "must be between 0 and 1000");
  }
  q.headings = static_cast<int>(read_integer(p, "", "headings", 1, 64, 16));
  return q;
}

}  // namespace uavroute::protocol
