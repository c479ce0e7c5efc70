// The fleet part of the optimiser: local search, then ruin and recreate
// accepted by simulated annealing (see optimiser.hpp).
#pragma once

#include <cstdint>

#include "core/fleet_plan.hpp"
#include "core/search_budget.hpp"
#include "core/search_random.hpp"

namespace uavroute {

struct AnnealOptions {
  double temperature = 3.0;  // × the instance's length scale
  /// Iterations of the first cooling; 0: all the iterations of the budget
  /// when it has a count, else 20 · n (at least 1,000), doubling.
  std::uint64_t epoch = 0;
  /// The start is already a good plan (the live plan, searched before):
  /// skip the sweeps of local search over every destination and route
  /// before and after the annealing.
  bool warm = false;
};

/// Improves `plan` (complete: every destination assigned) while the budget
/// lasts; leaves the best plan found in `plan`. Never costlier than its
/// start; every destination stays in exactly one route.
void anneal_fleet(FleetPlan& plan, SearchBudget& budget, SearchRandom& rng,
                  const AnnealOptions& options = {});

/// Or-opt and Lin–Kernighan on one route of the plan (ends fixed), kept
/// when shorter and allowed. Returns whether the route changed.
bool polish_route(FleetPlan& plan, std::size_t r, const SearchBudget& budget, SearchRandom& rng,
                  std::uint64_t kicks = 0);

}  // namespace uavroute
