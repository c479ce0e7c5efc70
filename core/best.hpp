// The best routes uavroute knows, beyond the chapter's guarantees: the
// optimiser of core/optimiser.hpp started from the chapter's routes, with
// the tightest certified lower bound (core/best_search.hpp; details in
// docs/algorithms.md, "The search").
//
// One UAV: MVA's route or the alternating algorithm's, whichever is
// shorter, improved by Or-opt, Lin–Kernighan and iterated local search.
// m UAVs: MVA's routes improved by inter-route moves and ruin and recreate
// under simulated annealing. Dubins UAVs: headings by dynamic programming,
// and where legs are a few radii the order improved again by real flight
// lengths. Never worse than the chapter's routes on the same problem.
// Lower bound: the larger of the MVA forest weight and the Lagrangian
// root-joined forest bound (for one UAV, the Held–Karp bound of its path).
//
// Validates the problem; needs at least one UAV. The search runs until
// `time_limit` seconds (bound included) or `iterations` iterations; for a
// fixed seed and iteration count the routes are the same in every run (a
// time limit can only end that run earlier).
//
// Usage:
//   Solution s = solve_best(problem, BestOptions{.time_limit = 1.0});
#pragma once

#include <cstdint>
#include <limits>

#include "core/problem.hpp"

namespace uavroute {

struct BestOptions {
  int headings = 16;        // k, per destination, for the heading DP
  double time_limit = 1.0;  // seconds, bound and search together; 0: no deadline
  std::uint64_t seed = 1;
  std::uint64_t iterations = std::numeric_limits<std::uint64_t>::max();
};

Solution solve_best(const Problem& problem, const BestOptions& options = {});

}  // namespace uavroute
