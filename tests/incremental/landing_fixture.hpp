// The landing tests' mission: UAVs, sites and destinations uniform in a
// square (landing_local_test.cpp, landing_stream_test.cpp).
#pragma once

#include <random>
#include <string>

#include "incremental/commands.hpp"

namespace uavroute::landing_test {

// A landing mission's create: `uavs` UAVs of turn radius `radius`, as many
// sites and a spare one at the centre, `n` destinations, all uniform in a
// square of side `side`.
inline CreateMission landing_create(std::mt19937& rng, int uavs, double side, double radius,
                                    int n) {
  CreateMission c;
  std::uniform_real_distribution<double> coord(0.0, side);
  for (int i = 0; i < uavs; ++i) {
    Uav u;
    u.id = "u" + std::to_string(i);
    u.pose = {coord(rng), coord(rng), 0.0};
    u.turn_radius = radius;
    c.uavs.push_back(u);
    c.terminals.push_back({"t" + std::to_string(i), {coord(rng), coord(rng)}});
  }
  c.terminals.push_back({"spare", {side / 2.0, side / 2.0}});
  for (int i = 0; i < n; ++i)
    c.destinations.push_back({"d" + std::to_string(i), {coord(rng), coord(rng)}});
  return c;
}

}  // namespace uavroute::landing_test
