// JSON ⇄ core values for the CLI (the core never sees JSON).
//
// Problem JSON:
//   {"uavs":[{"id":"u1","x":0,"y":0,"heading":0,"turn_radius":50,"fixed_cost":0,
//             "home":{"x":0,"y":0,"heading":0}}],
//    "destinations":[{"id":"d1","x":500,"y":250}],
//    "terminals":[{"id":"t1","x":0,"y":900}], "max_uavs":2}
// Only ids and coordinates are required; unknown fields are errors (they
// are usually typos). Every error names the field: "uavs[0].x: expected a
// number".
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/problem.hpp"

namespace uavroute::cli {

Problem problem_from_json(const nlohmann::json& j);
nlohmann::json solution_to_json(const Problem& problem, const Solution& solution);

/// A TSPLIB EUC_2D file as one UAV (r = 0) at the first city and the other
/// cities as destinations named by their numbers. Throws Error naming the
/// line at fault.
Problem problem_from_tsplib(const std::string& text);

/// TSPLIB's length of the solution's single route: each edge's Euclidean
/// length rounded to the nearest integer, summed.
long long tsplib_length(const Problem& problem, const Solution& solution);

}  // namespace uavroute::cli
