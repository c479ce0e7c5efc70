// The optimiser (core/optimiser.hpp) on a copy of a mission's plan: what
// Mission::improve runs under the mission's lock, and what the server's
// background optimiser runs without it (taking the job under the lock and
// handing the result back with Mission::apply_plan).
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "incremental/mission.hpp"

namespace uavroute {

struct PlanSearchOptions {
  double seconds = 0.05;  // wall-clock budget
  std::uint64_t iterations = static_cast<std::uint64_t>(-1);
  std::uint64_t seed = 1;
  int headings = 16;                        // per destination, for the heading DP
  double temperature = 0.1;                 // warm starts: a cool annealing
  const std::atomic<bool>* stop = nullptr;  // raised by another thread: stop now
  /// The plan has been searched before (the background optimiser's later
  /// slices): skip the optimiser's first sweep over every destination and
  /// go straight to ruin and recreate (OptimiserOptions::warm).
  bool warm = false;
  /// While the ranges leave destinations out, the searches whose seed is a
  /// multiple of this start from scratch (insertion by priority, as `best`
  /// does) instead of from the served plan; 0: never.
  std::uint64_t restart_every = 3;
  /// Start from scratch whatever the plan leaves out (the server's long
  /// cold searches, applied with Mission::apply_rebased_plan).
  bool cold = false;
};

struct PlanSearchResult {
  std::vector<std::vector<std::uint32_t>> routes;  // by destination index, per vehicle
  std::vector<std::vector<Angle>> headings;        // arrival headings at each stop
  Length cost = 0.0;                               // as the optimiser flew it
  bool improved = false;                           // shorter than the job's plan
};

/// Searches from the job's plan (or from scratch, see restart_every). The
/// routes keep their ranges as flown; the mission judges the result
/// (Mission::apply_plan: more priority served first, then the objective).
PlanSearchResult search_plan(const PlanJob& job, const PlanSearchOptions& options);

}  // namespace uavroute
