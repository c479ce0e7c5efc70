#include "core/checks.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/error.hpp"
#include "core/limits.hpp"

namespace uavroute {

namespace {

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string join(const std::string& field, const char* member) {
  return field.empty() ? std::string(member + 1) : field + member;
}

void check_coordinate(double v, const std::string& field, const char* member) {
  if (!std::isfinite(v)) throw Error(Errc::non_finite, join(field, member), "must be finite");
  if (std::fabs(v) > limits::kMaxCoordinate) {
    throw Error(Errc::out_of_range, join(field, member),
                "must be within ±1e7 m (got " + short_number(v) + ")");
  }
}

// Code points below U+0020 and U+007F–U+009F.
bool has_control(std::string_view s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) return true;
    // U+0080–U+009F are encoded as C2 80 – C2 9F.
    if (c == 0xc2 && i + 1 < s.size()) {
      const auto d = static_cast<unsigned char>(s[i + 1]);
      if (d >= 0x80 && d <= 0x9f) return true;
    }
  }
  return false;
}

void check_text(std::string_view s, std::size_t most, const std::string& field) {
  if (s.empty()) throw Error(Errc::invalid_argument, field, "must not be empty");
  if (s.size() > most) {
    throw Error(Errc::out_of_range, field, "must be at most " + std::to_string(most) + " bytes");
  }
  if (!is_valid_utf8(s)) throw Error(Errc::invalid_argument, field, "must be valid UTF-8");
  if (has_control(s)) {
    throw Error(Errc::invalid_argument, field, "must not contain control characters");
  }
}

}  // namespace

bool is_valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xe0) == 0xc0) {
      n = 1, cp = c & 0x1fu;
    } else if ((c & 0xf0) == 0xe0) {
      n = 2, cp = c & 0x0fu;
    } else if ((c & 0xf8) == 0xf0) {
      n = 3, cp = c & 0x07u;
    } else {
      return false;  // a continuation byte first, or 0xf8 and above
    }
    if (i + n >= s.size()) return false;  // cut short
    for (std::size_t k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3fu);
    }
    static constexpr std::uint32_t kLeast[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < kLeast[n]) return false;                // overlong
    if (cp > 0x10ffff) return false;                 // beyond Unicode
    if (cp >= 0xd800 && cp <= 0xdfff) return false;  // surrogates
    i += n + 1;
  }
  return true;
}

void check_id(std::string_view id, const std::string& field) {
  check_text(id, limits::kMaxIdBytes, field);
  if (id == "home") throw Error(Errc::invalid_argument, field, "'home' is reserved");
}

void check_name(std::string_view name, const std::string& field) {
  check_text(name, limits::kMaxNameBytes, field);
}

void check_point(const Point& p, const std::string& field) {
  check_coordinate(p.x, field, ".x");
  check_coordinate(p.y, field, ".y");
}

void check_pose(const Pose& p, const std::string& field) {
  check_point(p.point(), field);
  if (!std::isfinite(p.heading)) {
    throw Error(Errc::non_finite, join(field, ".heading"), "must be finite");
  }
  if (std::fabs(p.heading) > limits::kMaxHeading) {
    throw Error(Errc::out_of_range, join(field, ".heading"), "must be within ±1e4 rad");
  }
}

void check_turn_radius(double r, const std::string& field) {
  if (!std::isfinite(r)) throw Error(Errc::bad_radius, field, "must be finite");
  if (r == 0.0) return;
  if (r < limits::kMinTurnRadius || r > limits::kMaxTurnRadius) {
    throw Error(
        Errc::bad_radius, field,
        "must be 0 (no turning constraint) or within [0.01, 1e5] m (got " + short_number(r) + ")");
  }
}

void check_speed(double speed, const std::string& field) {
  if (!std::isfinite(speed)) throw Error(Errc::non_finite, field, "must be finite");
  if (speed < limits::kMinSpeed || speed > limits::kMaxSpeed) {
    throw Error(Errc::out_of_range, field,
                "must be within [0.001, 1e4] m/s (got " + short_number(speed) + ")");
  }
}

void check_range(double max_length, const std::string& field) {
  if (!std::isfinite(max_length)) throw Error(Errc::non_finite, field, "must be finite");
  if (max_length < 0.0 || max_length > limits::kMaxRange) {
    throw Error(Errc::out_of_range, field,
                "must be within [0, 1e12] m (got " + short_number(max_length) + ")");
  }
}

void check_priority(unsigned long long priority, const std::string& field) {
  if (priority > limits::kMaxPriority) {
    throw Error(Errc::out_of_range, field,
                "must be a whole number from 0 to " + std::to_string(limits::kMaxPriority));
  }
}

void check_count(std::size_t n, std::size_t most, const std::string& field) {
  if (n > most) {
    throw Error(Errc::limit_exceeded, field,
                "at most " + std::to_string(most) + " (got " + std::to_string(n) + ")");
  }
}

}  // namespace uavroute
