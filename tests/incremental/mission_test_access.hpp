// Test access to a Mission's state: what no valid change can do, done on
// purpose, so that the tests reach what verify does when a check fails (it
// rebuilds the state from scratch and reports it replaced; the server then
// publishes the replacement as a version of its own). Tests only.
#pragma once

#include <string>

#include "incremental/mission.hpp"

namespace uavroute {

struct MissionTestAccess {
  // UAV `id`'s served route said `by` metres longer than its flight: the
  // served state no longer what flying it gives.
  static void lengthen_served_route(Mission& m, const std::string& id, double by) {
    m.uav_by_id_.at(id).plan.length += by;
  }
};

}  // namespace uavroute
