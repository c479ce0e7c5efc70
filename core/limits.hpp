// The documented value ranges of a live mission (docs/protocol.md, "Limits").
//
// Every value that reaches the engine has been checked against these: the
// geometry stays well inside double precision (distances, their squares and
// Dubins lengths in radii are exact to far below a millimetre), and no
// request can ask for unbounded work or memory.
#pragma once

#include <cstddef>

namespace uavroute::limits {

/// |x| and |y| of every planar position, in metres (10,000 km).
inline constexpr double kMaxCoordinate = 1e7;
/// |heading| in radians (normalised modulo 2π once accepted).
inline constexpr double kMaxHeading = 1e4;
/// A turning radius is 0 (no kinematic constraint) or within these, in metres.
inline constexpr double kMinTurnRadius = 0.01;
inline constexpr double kMaxTurnRadius = 1e5;
/// SDTSP fixed cost per UAV (offline problems), in metres.
inline constexpr double kMaxFixedCost = 1e9;
/// A UAV's speed in m/s (time = length / speed).
inline constexpr double kMinSpeed = 1e-3;
inline constexpr double kMaxSpeed = 1e4;
/// A UAV's range (max_length), in metres: 0 up to this.
inline constexpr double kMaxRange = 1e12;
/// A destination's priority: an integer from 0 to this.
inline constexpr unsigned kMaxPriority = 1'000'000;
/// Ids of UAVs and destinations: 1 to this many bytes of UTF-8, no control
/// characters; "home" is reserved.
inline constexpr std::size_t kMaxIdBytes = 128;
/// Mission names: 1 to this many bytes of UTF-8, no control characters.
inline constexpr std::size_t kMaxNameBytes = 200;
/// UAVs and destinations a mission may hold.
inline constexpr std::size_t kMaxUavs = 10'000;
inline constexpr std::size_t kMaxDestinations = 1'000'000;
/// Items (destinations, ids, visited ids) in one change.
inline constexpr std::size_t kMaxItemsPerChange = 100'000;

}  // namespace uavroute::limits
