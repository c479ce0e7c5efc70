// The route optimiser: one code path for offline `best` and for the live
// plan, which differ only in their budgets.
//
// From a start plan (a route per vehicle; destinations in no route are
// inserted first, at their cheapest allowed position), it searches:
//  - one vehicle: Or-opt and Lin–Kernighan moves, then iterated local
//    search with segment-swap kicks (tour_search.hpp); one iteration = one
//    kick;
//  - several: inter- and intra-route local search (fleet_search.hpp), each
//    route polished by the single-route moves, then ruin and recreate with
//    string removals (ruin_recreate.hpp) accepted by simulated annealing,
//    followed by local search around the step when it beat the current
//    plan; one iteration = one ruin-and-recreate step. The temperature
//    falls from `temperature` to `temperature` / 100 (× the instance's
//    length scale, the mean nearest-neighbour distance) over one epoch:
//    with an iteration count, the whole run; with a time limit only,
//    20 · n iterations, and each later epoch, twice as long, restarts from
//    the best plan (so the schedule never depends on the clock).
// Then each Dubins vehicle's order is flown with arrival headings by
// dynamic programming (and, where legs are a few turning radii, its order
// is improved again by real flight lengths, dubins_moves.hpp).
//
// Guarantees: anytime — the flag, the deadline or the iteration count may
// end it at any moment, and the result is the best plan found, never
// costlier than the start as flown (real Dubins lengths for Dubins
// vehicles); every destination of the start is in exactly one route, and
// no route is longer than its vehicle's max_length unless the start's
// already was (ranges are judged on straight lengths while searching and on
// the flown lengths at the end: a plan whose flight breaks a range gives
// way to the start). Deterministic: the same instance, start, seed and iteration
// count give the same plan; a deadline or a stop flag can only end the
// same sequence earlier.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/problem.hpp"
#include "core/search_instance.hpp"

namespace uavroute {

struct OptimiserOptions {
  std::uint64_t seed = 1;
  std::uint64_t iterations = std::numeric_limits<std::uint64_t>::max();
  double time_limit = 1.0;                  // seconds; ≤ 0: no deadline
  const std::atomic<bool>* stop = nullptr;  // raised by another thread: stop now
  int headings = 16;                        // per destination, for the heading DP
  double temperature = 3.0;                 // the annealing's start (× instance scale)
  std::uint64_t epoch = 0;                  // the first cooling's iterations; 0: see above
  /// The start has been searched before (the live plan): skip the first
  /// sweep of local search over every destination, start ruin and recreate
  /// at once. Saves a few milliseconds per call at 1,000 destinations.
  bool warm = false;
};

/// A start plan: routes[v] is vehicle v's destinations in flying order.
/// headings[v], when not empty, holds the arrival heading at each of them
/// as flown now (so that the start's cost is what is served); otherwise a
/// Dubins vehicle's start is flown with free arrival headings (algorithm S).
/// settled[v], when given and true, says that headings[v] already are the
/// flight plan_route (route_flight.hpp) chose for this order — the live
/// plan's routes the optimiser flew before: a route the search leaves in
/// that order is kept as flown now, without the heading DP again.
struct StartPlan {
  std::vector<std::vector<std::uint32_t>> routes;
  std::vector<std::vector<Angle>> headings;
  std::vector<char> settled;
};

struct OptimiserResult {
  std::vector<Route> routes;  // one per vehicle (empty ones included), legs flown
  /// Destinations of no start route that no vehicle can take within its
  /// range (they stay out of every route).
  std::vector<std::uint32_t> unassigned;
  double cost = 0.0;        // total flown length of `routes`
  double start_cost = 0.0;  // the start plan's, flown the same way
  std::uint64_t iterations = 0;
  bool improved = false;  // the objective's value below the start's
};

OptimiserResult optimise_plan(const SearchInstance& instance, const StartPlan& start,
                              const OptimiserOptions& options = {});

}  // namespace uavroute
