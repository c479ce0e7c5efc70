// The certificate of a mission that caps the UAVs it flies (max_uavs = p):
// algorithm CT's tree, kept up to date change by change
// (docs/incremental.md, "At most p UAVs").
//
// CT (core/gmtsp.hpp) contracts the UAVs into one root whose edge to a
// destination costs the distance to the nearest UAV, and takes the lightest
// spanning tree with root degree <= p; its weight T bounds every plan that
// flies at most p UAVs from below (each route minus its way home is a path
// from the root, so the routes minus one edge each are such a tree). The
// exchange method (core/degree_constrained_mst.hpp) finds that tree from a
// minimum spanning tree of the destinations alone and the root costs in
// O(p·n). That MST is what is maintained here, incrementally: an
// IncrementalForest over the destinations in which one destination, the
// anchor, stands as the forest's only UAV (its root edge is free and a
// UAV–destination edge is the plain distance, so the forest is exactly the
// destinations' MST). When the anchor goes, another destination takes its
// place: a UAV vertex inserted at that destination's point, then the old
// anchor and the destination's own vertex removed.
//
// A change therefore costs the forest's local update (Delaunay neighbours,
// as the mission's own forest), then update(): O(n) to read the tree,
// O(m·n) root costs and O(p·n) exchanges, never a triangulation or an MST
// built from scratch. Keys are the mission's destination vertices; every
// order below (root children, children in the preorders, ties in the
// exchanges) is by key.
#pragma once

#include <functional>
#include <map>
#include <vector>

#include "incremental/forest.hpp"

namespace uavroute {

class CtForest {
 public:
  /// A destination (the mission's vertex `key`) at p.
  void add(VertexId key, Point p);
  /// A destination leaves.
  void remove(VertexId key);
  /// The mission renumbered its vertices (keeping their order).
  void rekey(const std::function<VertexId(VertexId)>& fresh);

  /// CT's tree for the UAVs at `uavs` (the mission's anchors, in the
  /// mission's UAV order) and the cap: its weight and each UAV's order.
  void update(const std::vector<Point>& uavs, std::size_t max_uavs);
  /// T, the tree's weight (all its edges, the root's included).
  Length weight() const { return weight_; }
  /// UAV i's destinations (keys) in CT's order: the preorder of the trees
  /// joined to the root through it.
  const std::vector<VertexId>& order(std::size_t uav) const { return orders_[uav]; }
  std::size_t destination_count() const { return vertex_of_.size(); }
  /// The destinations' MST weight (the maintained forest's).
  Length mst_weight() const { return mst_.weight(); }

  /// T from scratch: solve_ct's tree over the same UAVs, destinations (in
  /// key order) and cap (verification).
  Length rebuilt_weight(const std::vector<Point>& uavs, std::size_t max_uavs) const;

 private:
  void replace_anchor();
  void compact_if_sparse();

  IncrementalForest mst_;
  std::map<VertexId, VertexId> vertex_of_;  // key → forest vertex, sorted by key
  std::vector<VertexId> key_of_;            // forest vertex → key
  VertexId anchor_ = kNoVertex;             // the forest vertex standing as its UAV
  Length weight_ = 0.0;
  std::vector<std::vector<VertexId>> orders_;
};

}  // namespace uavroute
