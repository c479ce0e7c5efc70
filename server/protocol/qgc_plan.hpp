// QGroundControl plan files (.plan, JSON; the format of QGroundControl's
// developer guide): one UAV's route as MAVLink mission items, and the
// waypoints of a plan read back as destinations.
//
// Written (plan_from_map), for one UAV of a geographic view:
//   - MAV_CMD_NAV_TAKEOFF (22) at the UAV's position when it is at its home
//     (on the ground, about to start) and take-off is asked;
//   - MAV_CMD_NAV_WAYPOINT (16) per destination, in flying order, and,
//     between them, intermediate waypoints along the planned arcs: one each
//     time the planned track has turned by `arc_step_degrees` since the last
//     waypoint, so that an autopilot flying straight between waypoints stays
//     close to the Dubins path (none on straights; 0 turns them off);
//   - MAV_CMD_NAV_RETURN_TO_LAUNCH (20) at the end.
// Waypoints are MAV_FRAME_GLOBAL_RELATIVE_ALT (3) at `altitude` metres
// above home; plannedHomePosition is the UAV's home; vehicleType is fixed
// wing (1) for a UAV with a turning radius, a multirotor (2) without.
//
// Read (waypoints_from_plan): the NAV_WAYPOINT items of a plan, in order,
// with the same hostile-input rules as the GeoJSON reader (the fuzzer
// `plan_fuzzer`). Intermediate waypoints are waypoints like any other: to
// round-trip destinations, export with arc_step_degrees 0.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "server/protocol/geojson.hpp"
#include "server/protocol/map_view.hpp"

namespace uavroute::protocol {

struct PlanOptions {
  double altitude = 50.0;          // metres above home
  double arc_step_degrees = 30.0;  // intermediate waypoints; 0: none
  bool takeoff = true;             // when the UAV is at its home
  double cruise_speed = 15.0;      // m/s, QGroundControl's default
  double hover_speed = 5.0;
  int firmware_type = 12;  // MAV_AUTOPILOT_PX4; 3: ArduPilot
};

/// The plan of UAV `uav` (its route, if it has one; else take-off and
/// return). invalid_params naming "frame" for a planar view, unknown_id
/// naming "uav" for an id that is not in it.
json plan_from_map(const MapView& view, const std::string& uav, const PlanOptions& options = {});

/// The waypoints of a .plan's mission, named "wp1", "wp2", ... in order.
std::vector<GeoPoint> waypoints_from_plan(const json& plan);

/// What a plan breaks of the fields QGroundControl reads (empty: nothing):
/// fileType "Plan", version 1, a mission of version 2 with firmwareType,
/// vehicleType, cruiseSpeed, hoverSpeed, plannedHomePosition [lat, lon,
/// alt] and items; each SimpleItem with autoContinue, command, frame and
/// seven params, positions in range, doJumpId counting from 1.
std::vector<std::string> plan_problems(const json& plan);

}  // namespace uavroute::protocol
