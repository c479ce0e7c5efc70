// Meaning-carrying aliases and plain values shared by every layer.
//
// Coordinates are metres in a local plane (x east, y north); headings are
// radians, counter-clockwise from +x. Nothing here allocates or throws.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace uavroute {

/// A length in metres (or, for normalised Dubins words, in turning radii).
using Length = double;
/// An angle in radians.
using Angle = double;
/// The index of a vertex in a problem or graph (UAVs, destinations, roots).
using VertexId = std::size_t;

inline constexpr VertexId kNoVertex = std::numeric_limits<VertexId>::max();
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

/// What a fleet plan minimises: the sum of route lengths (the chapter's),
/// or the time at which the last UAV is home (ties broken by total length).
enum class ObjectiveKind { total, makespan };

struct Point {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

struct Pose {
  double x = 0.0;
  double y = 0.0;
  Angle heading = 0.0;
  Point point() const { return {x, y}; }
  friend bool operator==(const Pose&, const Pose&) = default;
};

}  // namespace uavroute
