// What `best` adds for fleets that share the work (docs/algorithms.md,
// "Objectives, ranges and priorities"): a start that spreads work over the
// fleet, range repair of flown routes, unassigned destinations with their
// reasons, and the certified lower bound of each objective.
#pragma once

#include <cstdint>
#include <vector>

#include "core/optimiser.hpp"
#include "core/problem.hpp"
#include "core/search_instance.hpp"

namespace uavroute {

/// Whether a problem needs more than the chapter's total-length search:
/// the makespan objective, or a range on some UAV.
bool constrained(const Problem& problem);

/// A start by insertion judged by the instance's Objective: destinations in
/// order of priority (highest first), then farthest from their nearest
/// vehicle first, each at its cheapest allowed position next to one of its
/// neighbours or at the start or end of any route (so every vehicle can
/// take work: under makespan the work spreads over the fleet). Those with
/// no allowed position stay out.
StartPlan insertion_start(const SearchInstance& instance);

/// Whether every route of `start` keeps its vehicle's range (straight
/// lengths).
bool start_within_ranges(const SearchInstance& instance, const StartPlan& start);

/// Flown routes (one per vehicle) that break a range lose stops — the
/// lowest priority first, then the one whose removal saves most — and are
/// flown again until they fit; the stops removed are appended to
/// `unassigned`. A vehicle whose empty route does not fit keeps no stops.
void fit_flown_ranges(const SearchInstance& instance, std::vector<Route>& routes,
                      std::vector<std::uint32_t>& unassigned, int headings);

/// The destinations no vehicle can serve alone within its range (straight
/// round trip start → d → end longer than max_length for every vehicle):
/// out of every plan.
std::vector<std::uint32_t> unreachable(const SearchInstance& instance);

/// The certified makespan lower bound, in seconds, for plans that serve
/// the destinations `served` (true) and possibly others: every UAV flies
/// home (its straight distance over its speed), every served destination
/// forces a round trip of its best vehicle that can take it, and a lower
/// bound `total` on the sum of the lengths is spread over the fleet's
/// speeds (Σ length_v ≤ T · Σ speed_v).
double makespan_bound(const SearchInstance& instance, const std::vector<char>& served,
                      double total);

/// Σ over vehicles of the straight distance from start to end: a lower
/// bound on any plan's total length.
double idle_length(const SearchInstance& instance);

}  // namespace uavroute
