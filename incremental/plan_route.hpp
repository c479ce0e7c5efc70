// One UAV's served route in the plan, and the local repairs of it.
//
// A served route is an order of destinations and an arrival heading at each
// (Leg::arrival_heading): leg i flies pose-to-pose from stop i−1 (the
// UAV's pose for i = 0) to stop i arriving with its heading; the last leg
// flies home with a free heading. Every leg depends only on its two ends, so
// a change re-flies the legs next to it and nothing else: the headings the
// optimiser chose elsewhere stay as they were.
//
// Gaps: gap g (0 ≤ g ≤ size) is between stop g−1 (or the start) and stop g
// (or home), the place of leg g.
#pragma once

#include <vector>

#include "core/problem.hpp"
#include "incremental/forest.hpp"
#include "incremental/legs.hpp"

namespace uavroute {

struct PlanRoute {
  std::vector<VertexId> stops;
  std::vector<Leg> legs;  // stops.size() + 1
  Length length = 0.0;
  /// The arrival headings are the optimiser's flight of this order
  /// (StartPlan::settled); an insertion or a removal unsettles them.
  bool settled = false;
};

/// A place to insert a destination and what it costs.
struct Insertion {
  std::size_t gap = 0;
  Length delta = 0.0;  // the route's new length minus its old one
  Leg in, out;         // the legs into the destination and out of it
};

class RouteFlyer {
 public:
  RouteFlyer(const IncrementalForest& forest, const Uav& uav) : forest_(forest), uav_(uav) {}

  /// The pose a leg in gap g leaves from.
  Pose departure(const PlanRoute& r, std::size_t gap) const;
  /// Flies every leg: with the given arrival headings (one per stop), or
  /// with free headings when `headings` is empty.
  void fly(PlanRoute& r, const std::vector<Angle>& headings = {}) const;
  /// The cheapest way to put destination z into gap g.
  Insertion insertion(const PlanRoute& r, std::size_t gap, VertexId z) const;
  /// A lower bound on insertion(r, gap, z).delta, in O(1): a Dubins leg is
  /// no shorter than the straight segment between its ends, so the legs into
  /// and out of z cost at least the two distances (less a relative 1e-9, for
  /// rounding), minus the leg they replace.
  Length insertion_bound(const PlanRoute& r, std::size_t gap, VertexId z) const;
  void insert(PlanRoute& r, VertexId z, const Insertion& at) const;
  /// Takes out the stop at `index`, re-flying the leg that bridges the gap.
  void remove(PlanRoute& r, std::size_t index) const;
  /// What removing the stop at `index` would save (old − new length).
  Length removal_gain(const PlanRoute& r, std::size_t index) const;
  /// Re-flies the first leg (the UAV moved) and the last (the home moved).
  void refly_ends(PlanRoute& r) const;

 private:
  // The leg in gap g ending at `to` (a stop with its heading, or home).
  Leg leg_to(Pose from, const PlanRoute& r, std::size_t next_stop) const;
  static void total(PlanRoute& r);

  const IncrementalForest& forest_;
  const Uav& uav_;
};

}  // namespace uavroute
