// The MVA spanning forest, maintained under vertex insertions and deletions.
//
// Vertices are UAVs and destinations in the plane plus one virtual root
// joined to every UAV at zero cost; the minimum spanning tree of that graph
// (no UAV–UAV edges: the root already joins them) minus the root is one tree
// per UAV — algorithm MVA's allocation — and its weight W bounds every
// route plan from below.
//
// - insert: Chin & Houck (1978). The new tree is the MST of the old tree
//   plus the new vertex's edges. Start from the star of the new vertex's
//   edges and add the old tree's edges in post-order; each closes one cycle
//   made of the two endpoints' paths to the new vertex, whose heaviest edges
//   a post-order pass carries upwards, so dropping the heaviest costs O(1).
//   O(n) time (n distances, computed on the fly), O(n) memory.
// - remove: the pieces left by a vertex of degree d keep their edges (an
//   MST edge stays the lightest across its cut when vertices go); they are
//   labelled by breadth-first searches run in turn, stopping when one piece
//   is left (the largest, never walked), then reconnected by a Prim over
//   pieces starting from it. A leaf costs O(1); otherwise about
//   n × (size of the smaller pieces) distances.
// Ties are broken by (weight, smaller id, larger id); root edges are always
// the lightest. No n×n matrix exists anywhere.
#pragma once

#include <vector>

#include "core/mst.hpp"
#include "core/types.hpp"

namespace uavroute {

class IncrementalForest {
 public:
  /// The virtual root's id. Vertex ids are never reused.
  static constexpr VertexId kRoot = 0;

  IncrementalForest();

  /// Adds a UAV or a destination at p and updates the tree; returns its id.
  /// A destination needs at least one UAV (Error infeasible otherwise).
  VertexId insert(Point p, bool is_uav);
  /// Removes a vertex (not the root) and reconnects what it held together.
  /// The last UAV cannot go while destinations remain (Error infeasible).
  void remove(VertexId v);

  bool alive(VertexId v) const { return v < slots_.size() && slots_[v].alive; }
  bool is_uav(VertexId v) const { return slots_[v].uav; }
  Point position(VertexId v) const { return slots_[v].p; }
  std::size_t uav_count() const { return uavs_; }
  std::size_t destination_count() const { return destinations_; }
  /// Tree neighbours (the root appears among a UAV's).
  const std::vector<VertexId>& neighbours(VertexId v) const { return slots_[v].adj; }

  /// The forest's edges (root edges excluded), sorted by edge_less, and W.
  SpanningTree forest() const;
  /// Distance evaluations made by the last insert or remove (for benchmarks).
  std::size_t last_cost_evaluations() const { return evaluations_; }

 private:
  struct Slot {
    Point p;
    bool uav = false;
    bool alive = false;
    std::vector<VertexId> adj;
  };
  // +infinity for pairs that are not edges (root–destination, UAV–UAV).
  Length weight(VertexId a, VertexId b) const;
  // edge_less with root edges first.
  static bool lighter(const Edge& a, const Edge& b);
  void link(VertexId a, VertexId b);
  void unlink(VertexId a, VertexId b);

  std::vector<Slot> slots_;
  std::size_t uavs_ = 0;
  std::size_t destinations_ = 0;
  mutable std::size_t evaluations_ = 0;
};

}  // namespace uavroute
