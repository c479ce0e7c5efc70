// The protocol's methods: one table naming each method, what kind of call
// it is, and the typed params of the queries. The server dispatches through
// its own table indexed by Method (no chain of string comparisons); clients
// use the names from here.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace uavroute::protocol {

enum class Method : std::uint8_t {
  mission_create,
  mission_delete,
  mission_list,
  mission_verify,
  mission_improve,
  mission_subscribe,
  mission_unsubscribe,
  routes_get,
  destinations_add,
  destinations_remove,
  uavs_add,
  uavs_remove,
  uavs_update,
  uavs_set_home,
  mission_set_objective,
  server_stats,
  session_auth,
  mission_map,
  terminals_add,
  terminals_remove,
};

enum class MethodKind : std::uint8_t {
  change,   // a typed command on a mission: logged, then applied
  query,    // reads (or improves the plan of) one mission; not logged
  server,   // about the server (no mission)
  session,  // handled by the connection itself
};

struct MethodInfo {
  std::string_view name;
  Method method;
  MethodKind kind;
};

inline constexpr std::size_t kMethodCount = 20;
std::span<const MethodInfo> methods();
const MethodInfo* find_method(std::string_view name);
std::string_view method_name(Method m);

/// routes.get: which UAVs (all when empty), where to resume, how much.
struct RoutesQuery {
  struct Cursor {
    std::string uav;
    std::size_t offset = 0;  // legs of that UAV's route already read
  };
  std::vector<std::string> uavs;
  std::optional<Cursor> after;
  std::size_t max_legs = 0;
};
/// The most legs one routes.get answer holds; larger missions are paged.
inline constexpr std::size_t kMaxLegsPerAnswer = 10'000;
RoutesQuery routes_query_from_json(const nlohmann::json& params);

/// mission.improve
struct ImproveQuery {
  double budget_ms = 50.0;
  int headings = 16;
};
inline constexpr double kMaxImproveMs = 1000.0;
ImproveQuery improve_query_from_json(const nlohmann::json& params);

}  // namespace uavroute::protocol
