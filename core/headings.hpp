// Arrival headings for a fixed visiting order, by dynamic programming over
// discretised headings (a layered graph: k headings per destination, edges
// weighted by shortest Dubins lengths). O(n · k²) Dubins evaluations,
// O(n · k) memory.
#pragma once

#include <vector>

#include "core/dubins.hpp"
#include "core/types.hpp"

namespace uavroute {

struct HeadingPlan {
  std::vector<Angle> headings;   // the arrival heading at each point
  std::vector<DubinsPath> legs;  // start → p0 → p1 → … → pn-1, then → end (free heading)
  Length length = 0.0;
};

/// The shortest flight from `start` through `points` in order and then to
/// `end` (free arrival heading there), choosing each arrival heading among
/// k evenly spaced ones plus `extra[i]` (may be empty; else one list per point).
HeadingPlan plan_headings(const Pose& start, const std::vector<Point>& points, Point end,
                          double radius, int k, const std::vector<std::vector<Angle>>& extra = {});

}  // namespace uavroute
