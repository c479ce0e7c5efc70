// The geometry of flown legs, for drawing and exporting routes: each leg's
// Dubins path rebuilt from what a route records (target, word, arrival
// heading) by the rule that flew it (core/route_build.hpp), its segments
// (arcs with their centre and turn, straights), and polylines sampled along
// them with bounded work.
//
// Bounds. A leg may be ~2·10⁷ m long with a radius down to 0.01 m, so a
// polyline at a fixed spacing could need 10⁹ points. Sampling therefore
// takes a spacing for arcs and one for straights (straights need no
// interior point in the plane: infinity keeps only their ends) and a cap
// on interior points; when the spacings would need more, both are widened
// by one factor until they fit, and the Polyline says so (`capped`, and the
// spacings used). Segment ends are always points of the polyline, so it
// passes exactly through every join and every destination; a polyline has
// at most (3 × paths + 1) + max_interior points. At an arc spacing of r/4
// an arc never needs a cap: arcs of a Dubins path add up to less than 3·2πr,
// i.e. at most 76 interior points a leg.
//
// Errors (uavroute::Error): invalid_argument naming "spacing" for a spacing
// that is not > 0 (or not finite for arcs); those of DubinsPath for bad
// poses or radii.
//
// Usage:
//   std::vector<DubinsPath> legs = route_paths(uav.pose, uav.turn_radius, flown);
//   Polyline line = sample_paths(legs, {.arc = r / 4});
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "core/dubins_path.hpp"
#include "core/types.hpp"

namespace uavroute {

/// One segment of a path: an arc (left: counter-clockwise, right:
/// clockwise) about `centre` with radius r, or a straight.
struct SegmentGeometry {
  Segment kind = Segment::straight;
  Pose start;
  Pose end;
  Point centre;         // arcs only (the start point for a straight)
  double radius = 0.0;  // arcs only
  Length length = 0.0;  // metres along the path
};

/// The segments of a path that have a length (zero-length ones are left out).
std::vector<SegmentGeometry> path_segments(const DubinsPath& path);

/// A leg as a route records it.
struct FlownLeg {
  Point to;
  DubinsWord word = DubinsWord::S;
  Angle arrival_heading = 0.0;
};

/// The path of one leg from `from`: straight (radius 0 or word S, heading
/// toward the target), the pose-to-point path for LS/RS/LR/RL (algorithm S),
/// or the given pose-to-pose word through (to, arrival_heading).
/// no_path when the word has no path between these poses.
DubinsPath leg_path(const Pose& from, double radius, const FlownLeg& leg);

/// The paths of a route's legs, each from the previous leg's target with
/// its arrival heading (the first from `start`).
std::vector<DubinsPath> route_paths(const Pose& start, double radius,
                                    std::span<const FlownLeg> legs);

struct SampleSpacing {
  Length arc = 0.0;  // > 0 and finite: the most metres between points along arcs
  Length straight = std::numeric_limits<double>::infinity();  // along straights
  std::size_t max_interior = 100'000;                         // interior points at most
};

struct Polyline {
  std::vector<Point> points;
  Length arc_spacing = 0.0;  // the spacings used (wider than asked when capped)
  Length straight_spacing = 0.0;
  bool capped = false;
};

/// The points of the paths, one after the other (a path starting where the
/// previous one ended does not repeat that point): every segment's ends,
/// and interior points evenly spread at most the spacing apart. With
/// `targets` (one per path), each path's last point is its target exactly
/// (a path's computed end differs from it by rounding).
Polyline sample_paths(std::span<const DubinsPath> paths, const SampleSpacing& spacing,
                      std::span<const Point> targets = {});

/// A route's polyline: route_paths, sampled, through every target exactly.
Polyline route_polyline(const Pose& start, double radius, std::span<const FlownLeg> legs,
                        const SampleSpacing& spacing);

/// The point `t` metres along a segment (0 ≤ t ≤ length), computed from
/// its centre for arcs (so that it lies on the circle to rounding).
Point segment_point(const SegmentGeometry& s, Length t);

}  // namespace uavroute
