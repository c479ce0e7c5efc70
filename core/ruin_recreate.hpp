// Ruin and recreate with string removals (SISR: Christiaens & Vanden
// Berghe, 2020). Ruin: from a random seed destination, walk its nearest
// destinations and cut one string (a run of consecutive stops) out of each
// route met, until a random number of routes (about mean_removed / string
// length of them) is cut. Recreate: put the removed destinations back one
// by one (in random order, or farthest from a depot first, or nearest
// first) at the cheapest allowed position next to one of their nearest
// destinations (the instance's wide neighbour lists) or at a nearby vehicle's start or end,
// skipping each candidate position with probability `blink` (the "blinks" that keep the greedy
// insertion from always making the same choice). Positions are judged by the instance's Objective
// and range rules.
#pragma once

#include <vector>

#include "core/fleet_plan.hpp"
#include "core/search_random.hpp"

namespace uavroute {

struct RuinOptions {
  double mean_removed = 10.0;    // c̄: destinations removed on average
  std::size_t max_string = 10;   // L_max: the longest string cut
  double blink = 0.01;           // probability of skipping a candidate position
  std::size_t insert_near = 12;  // of the instance's wide neighbours, those an insertion tries
};

class RuinRecreate {
 public:
  using Node = FleetPlan::Node;

  RuinRecreate(const SearchInstance& instance, const RuinOptions& options = {});

  /// Removes strings of destinations from `plan` (they become unassigned);
  /// returns them.
  std::vector<Node> ruin(FleetPlan& plan, SearchRandom& rng) const;
  /// Inserts every unassigned destination; returns the ones that found no
  /// allowed position (left unassigned). `selective`: the plan being
  /// searched leaves destinations out, and the higher priorities go first
  /// (they claim the room first). Otherwise (it serves everything, and only
  /// steps that serve everything again are kept) the order ignores the
  /// priorities, which would only bias the insertions, and under makespan
  /// every idle vehicle is offered to every destination (see best_position).
  std::vector<Node> recreate(FleetPlan& plan, SearchRandom& rng, bool selective = true) const;

  /// The cheapest allowed position for unassigned d: (route, slot, cost
  /// change), or route = kUnassigned when none is allowed. Nearby positions
  /// first; every position of every route when none of those is allowed.
  struct Position {
    Node route = FleetPlan::kUnassigned;
    std::size_t slot = 0;
    double delta = 0.0;
  };
  /// `idle`: also the start of every vehicle with an empty route.
  Position best_position(const FleetPlan& plan, Node d, SearchRandom* rng, bool idle = false) const;

 private:
  const SearchInstance& inst_;
  RuinOptions options_;
  const std::vector<std::uint32_t>& near(Node d) const { return inst_.wide_neighbours(d); }
  std::vector<double> depot_distance_;
};

}  // namespace uavroute
