#include "core/error.hpp"

namespace uavroute {

std::string_view errc_name(Errc code) {
  switch (code) {
    case Errc::invalid_argument:
      return "invalid_argument";
    case Errc::bad_radius:
      return "bad_radius";
    case Errc::non_finite:
      return "non_finite";
    case Errc::out_of_range:
      return "out_of_range";
    case Errc::no_path:
      return "no_path";
    case Errc::infeasible:
      return "infeasible";
    case Errc::limit_exceeded:
      return "limit_exceeded";
    case Errc::unknown_id:
      return "unknown_id";
    case Errc::duplicate_id:
      return "duplicate_id";
  }
  return "unknown";
}

}  // namespace uavroute
