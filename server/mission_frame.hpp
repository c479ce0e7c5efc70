// The frame a live mission speaks on the wire (docs/maps.md, "Live
// missions in WGS84"): the plane for a planar mission, WGS84 around the
// origin it was created with for a geographic one. Every method of the
// mission reads positions and headings in it and answers in it; the
// engine and the store only ever see the plane.
#pragma once

#include <optional>

#include "core/geo_frame.hpp"
#include "incremental/mission.hpp"
#include "server/protocol/frame_json.hpp"
#include "server/protocol/values_json.hpp"

namespace uavroute::server {

/// The frame of a mission created around `origin` (none: the plane).
protocol::Frame frame_of(const std::optional<LatLon>& origin);

/// The mission's frame and, when it is geographic, where each route's legs
/// end (a destination, or the UAV's home), to give arrival headings in
/// degrees at the right place. Built from the mission under its lock; the
/// ends are a copy and stay valid after it.
struct WireFrame {
  protocol::Frame frame;
  protocol::LegEnd end;  // empty for the plane
};
WireFrame wire_frame(const Mission& mission);

}  // namespace uavroute::server
