// The certificate's routes: for each UAV, MVA's route — the preorder of its
// tree in the forest (children in vertex order, as core's tree_preorder),
// flown with free arrival headings (algorithm S) from its latest pose and
// back home. They are the guarantee the served plan never exceeds, and the
// fallback it returns to.
//
// A refresh re-flies legs from the first position whose stop changed until
// the route falls back into step with the old one: where the rest of the
// sequence is the old rest and the arrival heading is the old one (to
// 1e-12 rad), every later leg would be flown as before. Heading differences
// shrink by about r / leg length at each leg, so a change re-flies a few
// dozen legs, not the route.
#pragma once

#include <vector>

#include "core/problem.hpp"
#include "incremental/forest.hpp"
#include "incremental/legs.hpp"

namespace uavroute {

struct MvaRoute {
  std::vector<VertexId> sequence;  // destination vertices in flying order
  std::vector<Leg> legs;           // sequence.size() + 1 (the last one home)
  Length length = 0.0;
};

/// The preorder of the tree hanging from `uav` (its destinations only).
std::vector<VertexId> mva_order(const IncrementalForest& forest, VertexId uav);

/// Brings `route` up to date with the forest and the UAV's pose and home.
/// Returns whether its sequence or length changed.
bool refresh_mva_route(MvaRoute& route, const IncrementalForest& forest, VertexId uav_vertex,
                       const Uav& uav);
/// The same for a route of the given order (CT's, incremental/ct_forest.hpp):
/// re-flies from the start until it falls into step with the old legs.
bool refresh_route(MvaRoute& route, std::vector<VertexId> seq, const IncrementalForest& forest,
                   const Uav& uav);

}  // namespace uavroute
