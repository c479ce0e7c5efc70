// MDMTSP: UAV i starts at its depot and ends at one of m terminals, each
// terminal used once, every destination visited once; algorithm CF of the
// routing chapter.
//
// A minimum constrained forest (every tree has exactly one depot and one
// terminal) is a minimum-weight common basis of two graphic matroids, the
// graph with the depots identified and the graph with the terminals
// identified; core/constrained_forest.hpp computes it exactly for
// thousands of points, with a certificate. Each tree is doubled minus one
// copy of its depot–terminal path, which leaves an Euler trail from the
// depot to the terminal; walk it, shortcut, end at the terminal (straight
// legs). Guarantee: ≤ 2 × the optimum (the optimal routes are paths, hence
// a constrained forest F ≤ OPT, and the trail is ≤ 2F); lower bound: F.
//
// Validates the problem; needs at least one UAV and exactly one terminal
// per UAV (Error naming "terminals"); at most kCfMaxPoints UAVs +
// terminals + destinations (limit_exceeded naming "destinations").
// Complexity: the forest's (O(N²) for its certificate, N points), then
// O(N) per route.
//
// Usage:
//   Solution s = solve_cf(problem);  // s.routes[i].terminal: the terminal UAV i ends at
#pragma once

#include <cstddef>
#include <vector>

#include "core/constrained_forest.hpp"
#include "core/problem.hpp"

namespace uavroute {

Solution solve_cf(const Problem& problem);

/// CF's routes on a given constrained forest of the problem's points
/// (vertices as CfPoints numbers them: UAVs, terminals, destinations): UAV
/// i's tree doubled minus its depot–terminal path, walked, shortcut and
/// flown from the UAV's pose with free headings to its tree's terminal:
/// algorithm S legs when `dubins` (what a live mission flies), straight
/// ones otherwise (solve_cf).
/// The problem is not validated again (a live mission's forest, whose
/// depots are where it holds the UAVs, flown from their latest poses).
/// O(N) per route.
std::vector<Route> cf_routes(const Problem& problem, const ConstrainedForest& forest, bool dubins);

}  // namespace uavroute
