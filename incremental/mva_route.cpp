#include "incremental/mva_route.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry.hpp"

namespace uavroute {

std::vector<VertexId> mva_order(const IncrementalForest& forest, VertexId uav) {
  std::vector<VertexId> seq;
  std::vector<std::pair<VertexId, VertexId>> stack{{uav, IncrementalForest::kRoot}};
  std::vector<VertexId> kids;
  while (!stack.empty()) {
    const auto [v, from] = stack.back();
    stack.pop_back();
    if (v != uav) seq.push_back(v);
    kids.clear();
    for (VertexId w : forest.neighbours(v)) {
      if (w != from && w != IncrementalForest::kRoot) kids.push_back(w);
    }
    std::sort(kids.begin(), kids.end(), std::greater<>());  // smallest popped first
    for (VertexId w : kids)
      stack.emplace_back(w, v);
  }
  return seq;
}

bool refresh_mva_route(MvaRoute& route, const IncrementalForest& forest, VertexId uav_vertex,
                       const Uav& uav) {
  return refresh_route(route, mva_order(forest, uav_vertex), forest, uav);
}

bool refresh_route(MvaRoute& route, std::vector<VertexId> seq, const IncrementalForest& forest,
                   const Uav& uav) {
  const std::size_t n_new = seq.size();
  const std::size_t n_old = route.sequence.size();
  // The first leg starts from the pose, which may have changed: re-fly from
  // the start, and resume the old legs where the route falls into step.
  std::size_t suffix = 0;
  while (suffix < n_new && suffix < n_old &&
         seq[n_new - 1 - suffix] == route.sequence[n_old - 1 - suffix]) {
    ++suffix;
  }
  std::vector<Leg> old_legs = std::move(route.legs);
  const Length old_length = route.length;
  route.legs.clear();
  route.legs.reserve(n_new + 1);
  Pose pose = uav.pose;
  bool resumed = false;
  for (std::size_t i = 0; i < n_new; ++i) {
    route.legs.push_back(fly_free(pose, forest.position(seq[i]), uav.turn_radius, seq[i]));
    // In the common suffix, new position i is old position i + n_old − n_new;
    // resuming needs a later leg to reuse (the home leg counts).
    if (i + suffix >= n_new && old_legs.size() == n_old + 1) {
      const std::size_t j = i + n_old - n_new;
      if (std::fabs(wrap_pi(route.legs.back().arrival_heading - old_legs[j].arrival_heading)) <
          1e-12) {
        route.legs.insert(route.legs.end(), old_legs.begin() + static_cast<std::ptrdiff_t>(j + 1),
                          old_legs.end());
        resumed = true;
        break;
      }
    }
  }
  // The home leg is always flown again (one path): the home may have moved.
  if (resumed) {
    route.legs.pop_back();
    pose = uav.pose;
    if (!route.legs.empty()) {
      pose = {forest.position(seq.back()).x, forest.position(seq.back()).y,
              route.legs.back().arrival_heading};
    }
  }
  route.legs.push_back(fly_free(pose, uav.home_pose().point(), uav.turn_radius, kNoVertex));
  const bool sequence_changed = seq != route.sequence;
  route.sequence = std::move(seq);
  route.length = 0.0;
  for (const Leg& l : route.legs)
    route.length += l.length;
  return sequence_changed || route.length != old_length;
}

}  // namespace uavroute
