// mission.map: a live mission as a map view (docs/maps.md, "Exports of a
// live mission"), the same view the live map draws: UAVs with their poses
// and homes, destinations with the UAV that serves them, unassigned
// destinations, and every route's polyline sampled along its flown Dubins
// arcs (core/leg_geometry.hpp), in the mission's plane. Read through the
// mission's public API under its lock (the copy), built outside it.
//
// Bounds: at most kMaxViewDestinations destinations are listed (all of
// them still count as assigned or unassigned), and every route's line has
// at most 20,000 interior points (protocol::default_spacing).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "incremental/mission.hpp"
#include "server/protocol/map_view.hpp"

namespace uavroute::server {

class Service;

inline constexpr std::size_t kMaxViewDestinations = 50'000;

/// The view of a live mission's problem and routes, in the plane.
protocol::MapView map_from_mission(const std::string& name, const Problem& problem,
                                   const std::vector<MissionRoute>& routes, std::uint64_t version,
                                   double cost, double lower_bound);

/// The view of mission `name` when it is live (copied under its lock), in
/// its frame (lon/lat for a WGS84 mission); false when it is not (unknown,
/// restoring, unavailable, deleted).
bool live_mission_view(Service& service, const std::string& name, protocol::MapView& out);

/// mission.map's answer: params {mission}; the view as protocol::map_to_json
/// writes it. Errors as routes.get's (unknown mission, restoring, ...).
nlohmann::json mission_map(Service& service, const nlohmann::json& params);

}  // namespace uavroute::server
