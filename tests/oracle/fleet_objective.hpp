// The exact optimum of a small fleet problem under the fleet's rules (tests
// only): straight legs; vehicle v flies starts[v] → its destinations →
// ends[v] at speeds[v], at most max_length[v] (+infinity: no range; a
// vehicle with nothing to do flies straight home whatever its range). The
// plan serves the most total priority first, then minimises the objective:
// the sum of lengths, or the makespan (the largest length / speed).
//
// Brute force in two parts that share nothing with the search: the
// shortest path through every subset for every vehicle (Held–Karp,
// paths_to), then every assignment of subsets to vehicles by a DP over
// subsets (min of sums, or min of maxima: both exact), and the best served
// set. O(m · 3ⁿ); n ≤ 10.
#pragma once

#include <cstdint>
#include <vector>

#include "core/problem.hpp"
#include "core/types.hpp"

namespace uavroute::oracle {

struct FleetOptimum {
  double priority = 0.0;  // the most priority any plan serves
  double value = 0.0;     // the least objective value among plans serving that much
};

struct FleetCase {
  std::vector<Point> destinations;
  std::vector<std::uint32_t> priorities;  // one per destination
  std::vector<Point> starts, ends;
  std::vector<double> speeds, max_length;  // one per vehicle
};

FleetOptimum exact_fleet_objective(const FleetCase& c, ObjectiveKind objective);
/// The oracle's view of a problem: points, priorities, starts, homes,
/// speeds and ranges (unset: no limit).
FleetCase fleet_case(const Problem& p);

}  // namespace uavroute::oracle
