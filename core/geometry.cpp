#include "core/geometry.hpp"

#include "core/error.hpp"

namespace uavroute {

void throw_non_finite(const std::string& field, const char* member) {
  throw Error(Errc::non_finite, field + member, "must be a finite number");
}

void throw_bad_radius(const std::string& field) {
  throw Error(Errc::bad_radius, field, "turning radius must be finite and > 0");
}

}  // namespace uavroute
