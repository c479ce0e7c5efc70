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

/// The layered graph's forward values, kept between calls so that a route
/// changed from position f on is re-planned from layer f only.
struct HeadingCache {
  Pose start{};
  double radius = 0.0;
  int k = 0;
  std::vector<Point> points;              // the order the layers were built for
  std::vector<std::vector<Angle>> cand;   // headings per layer
  std::vector<std::vector<double>> cost;  // best flight to layer i, heading h
  std::vector<std::vector<std::size_t>> from;
  std::size_t reused = 0;  // layers taken over by the last call (for tests)
};

/// How many layers plan_headings_cached would take over from `cache`.
std::size_t reusable_layers(const HeadingCache& cache, const Pose& start,
                            const std::vector<Point>& points, double radius, int k);

/// plan_headings with k evenly spaced headings, reusing `cache`: layers
/// before the first point that differs from the cached order (all of them
/// when the start pose, radius or k differ) are kept; the rest are
/// recomputed. Gives exactly plan_headings(start, points, end, radius, k).
HeadingPlan plan_headings_cached(const Pose& start, const std::vector<Point>& points, Point end,
                                 double radius, int k, HeadingCache& cache);

}  // namespace uavroute
