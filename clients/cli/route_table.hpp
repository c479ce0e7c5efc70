// Routes as people read them: a summary line and one row per UAV. Works on
// the JSON of `routes.get`, `routes.changed` and `uavroute solve` alike
// (they share the route shape of docs/protocol.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace uavroute::cli {

/// "cost 21243.7 m  lower bound 13285.4 m  gap 59.9%" from a result with
/// cost and lower_bound (and gap, computed when absent).
std::string cost_summary(const nlohmann::json& result);

/// The header row and one row per route: uav, stops, length, the end when
/// any route ends elsewhere than home, and the first destinations.
void print_route_rows(const nlohmann::json& routes);

/// "unassigned: d7 (range), ..." when the result lists any.
void print_unassigned(const nlohmann::json& result);

/// `title` and the cost summary on one line, then the rows, then what is
/// unassigned.
void print_routes_table(const std::string& title, const nlohmann::json& result);

/// One line: "verify: ok (incremental W ..., rebuilt W ...; ...)".
void print_verify(const nlohmann::json& report);

}  // namespace uavroute::cli
