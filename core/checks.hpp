// Range checks of single input values against core/limits.hpp, shared by
// offline problems and live missions. Each throws Error naming the field
// ("destinations[3].x") with the reason; none allocates unless it fails.
#pragma once

#include <string>
#include <string_view>

#include "core/types.hpp"

namespace uavroute {

/// Whether `s` is well-formed UTF-8 (no overlong forms, no surrogates, at
/// most U+10FFFF).
bool is_valid_utf8(std::string_view s);

/// An id of a UAV, destination or terminal: 1 to limits::kMaxIdBytes bytes
/// of UTF-8 without control characters, and not "home".
void check_id(std::string_view id, const std::string& field);
/// A mission name: 1 to limits::kMaxNameBytes bytes of UTF-8 without
/// control characters.
void check_name(std::string_view name, const std::string& field);
/// A finite position with |x|, |y| ≤ limits::kMaxCoordinate.
void check_point(const Point& p, const std::string& field);
/// A position as above and a finite heading with |heading| ≤ limits::kMaxHeading.
void check_pose(const Pose& p, const std::string& field);
/// 0, or within [limits::kMinTurnRadius, limits::kMaxTurnRadius].
void check_turn_radius(double r, const std::string& field);
/// A finite speed within [limits::kMinSpeed, limits::kMaxSpeed] (m/s).
void check_speed(double speed, const std::string& field);
/// A finite range (max_length) within [0, limits::kMaxRange] (m).
void check_range(double max_length, const std::string& field);
/// A priority of at most limits::kMaxPriority.
void check_priority(unsigned long long priority, const std::string& field);
/// A count of items no larger than `most` ("at most N").
void check_count(std::size_t n, std::size_t most, const std::string& field);

}  // namespace uavroute
