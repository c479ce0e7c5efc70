// Plane geometry helpers: distances, angle normalisation, input checks.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/types.hpp"

namespace uavroute {

/// Angles this close below 2π are taken as 0: they come from rounding, and
/// keeping them would add a spurious full loop to a Dubins arc.
inline constexpr double kAngleSnap = 1e-12;

/// 1.0 when the sign bit of x is set (x < 0, or -0.0), else 0.0. Comparing
/// doubles makes x86 compilers branch; the sign bit does not, and in the hot
/// geometry these tests are coin flips that a branch predictor cannot learn.
inline double negative_flag(double x) {
  return static_cast<double>(static_cast<int>(std::bit_cast<std::uint64_t>(x) >> 63));
}

/// The angle in [0, 2π) equivalent to a.
inline Angle mod2pi(Angle a) {
  constexpr double kInvTwoPi = 1.0 / kTwoPi;
  const double k = a * kInvTwoPi;
  double fl;
  if (std::fabs(k) < 1e15) {
    // floor without a library call or a data-dependent branch.
    fl = static_cast<double>(static_cast<long long>(k));
    fl -= negative_flag(k - fl);  // truncation rounded a negative k up
  } else {
    fl = std::floor(k);
  }
  const double r = a - kTwoPi * fl;
  // Rounding can leave r a hair below 0 or at 2π: both mean no turn.
  return r * (1.0 - negative_flag(r)) * negative_flag(r - (kTwoPi - kAngleSnap));
}

/// The angle in (-π, π] equivalent to a.
inline Angle wrap_pi(Angle a) {
  double r = mod2pi(a);
  return r > kPi ? r - kTwoPi : r;
}

inline double squared_distance(Point a, Point b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return dx * dx + dy * dy;
}

inline Length distance(Point a, Point b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

inline bool is_finite(Point p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}
inline bool is_finite(const Pose& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.heading);
}

/// Throws Error{non_finite} naming `field` when p has a NaN or infinite member.
/// The checks are inline and build no string unless they fail: they sit on
/// the hot path of every Dubins call.
[[noreturn]] void throw_non_finite(const std::string& field, const char* member);
[[noreturn]] void throw_bad_radius(const std::string& field);

inline void require_finite(const Point& p, const char* field) {
  if (!std::isfinite(p.x)) throw_non_finite(field, ".x");
  if (!std::isfinite(p.y)) throw_non_finite(field, ".y");
}
inline void require_finite(const Pose& p, const char* field) {
  require_finite(p.point(), field);
  if (!std::isfinite(p.heading)) throw_non_finite(field, ".heading");
}
/// Throws Error{bad_radius} unless r is finite and > 0.
inline void require_radius(double r, const char* field) {
  if (!(std::isfinite(r) && r > 0.0)) throw_bad_radius(field);
}

}  // namespace uavroute
