// An independent Dubins solver for tests: tangent lines and tangent circles
// constructed in world coordinates (no normalised frame, no closed-form
// word formulas), every candidate of every word, both CCC branches. Slow and
// plain on purpose; used to generate and check the reference table.
#pragma once

#include <string>

#include "core/types.hpp"

namespace uavroute::oracle {

struct DubinsAnswer {
  double length;
  std::string word;
};

DubinsAnswer geometric_dubins(const Pose& a, const Pose& b, double r);

}  // namespace uavroute::oracle
