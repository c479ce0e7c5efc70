// What a map shows of a mission or a solution, in the coordinates it is
// written in: the input of the GeoJSON, QGroundControl and SVG writers and
// of the live page. Positions are [east, north]: [x, y] metres for a planar
// view, [lon, lat] degrees for a geographic one; headings in the frame's
// unit (radians from +x, or degrees clockwise from north).
//
// Made from an offline problem and its solution (map_from_solution), or
// from the wire's answer about a live mission (map_from_json: mission.map). A planar view can be
// placed on the Earth around an origin (place_on_earth) for the formats that need WGS84.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geo_frame.hpp"
#include "core/leg_geometry.hpp"
#include "core/problem.hpp"
#include "server/protocol/frame_json.hpp"

namespace uavroute::protocol {

using Coord = std::array<double, 2>;  // [east, north]

struct MapView {
  struct Uav {
    std::string id;
    Coord at{};
    double heading = 0.0;
    double turn_radius = 0.0;  // metres
    Coord home{};
  };
  struct Destination {
    std::string id;
    Coord at{};
    std::string uav;        // who serves it; empty when unassigned
    std::size_t order = 0;  // its place in that UAV's sequence (1-based)
  };
  struct Unassigned {
    std::string id;
    std::string reason;
  };
  struct Route {
    std::string uav;
    std::vector<std::string> sequence;
    double length = 0.0;         // metres
    std::optional<double> time;  // seconds, when the UAV's speed is known
    std::vector<Coord> line;     // sampled along the flown legs
    bool capped = false;         // the line is coarser than asked (core/leg_geometry.hpp)
  };

  bool geographic = false;
  std::optional<LatLon> origin;
  std::string mission;  // the mission's name, or the solve algorithm's
  std::optional<std::uint64_t> version;
  double cost = 0.0;
  double lower_bound = 0.0;
  std::vector<Uav> uavs;
  std::vector<Destination> destinations;
  std::vector<Unassigned> unassigned;
  std::vector<Route> routes;
};

/// The polyline spacing a view uses by default: r/4 on arcs (at most, per
/// the export interface), straights cut every `straight` metres so that a
/// long straight drawn in lon/lat stays on the planned track, and at most
/// `max_interior` interior points a route.
SampleSpacing default_spacing(double turn_radius);

/// An offline solution as a view in `frame`.
MapView map_from_solution(const Problem& problem, const Solution& solution, const Frame& frame,
                          const std::string& name);

/// A view as map_to_json writes it (mission.map's answer). ProtocolError
/// naming the member when it does not hold what the server sends.
MapView map_from_json(const json& view);

/// A view as the live page receives it: {mission, version, cost,
/// lower_bound, frame, origin?, uavs: [{id, at, heading, turn_radius,
/// home}], destinations: [{id, at, uav?, order?}], unassigned: [{id,
/// reason}], routes: [{uav, sequence, length, time?, line, capped}]},
/// positions as [east, north].
json map_to_json(const MapView& view);

/// A planar view placed on the Earth with its (0, 0) at `origin`.
MapView place_on_earth(const MapView& plane, const LatLon& origin);

}  // namespace uavroute::protocol
