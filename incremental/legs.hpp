// The two ways the mission flies a leg, both by core's one leg-flying rule
// (core/route_build.hpp): to a point with a free arrival heading, or to a
// point with a given arrival heading. A leg starts where the previous one
// arrived (the previous stop and its arrival heading, or the UAV's pose), so
// a route is determined by its order and its arrival headings.
#pragma once

#include "core/geometry.hpp"
#include "core/route_build.hpp"

namespace uavroute {

inline Leg fly_free(Pose& from, Point target, double radius, VertexId to) {
  return fly_leg(from, target, radius, to);
}

inline Leg fly_to_pose(Pose& from, Point target, Angle heading, double radius, VertexId to) {
  return fly_leg(from, Pose{target.x, target.y, mod2pi(heading)}, radius, to);
}

}  // namespace uavroute
