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
// built from scratch. update() does only what the change needs: nothing
// when neither the destinations (their MST) nor the anchors nor the cap
// changed since the last one (a pose report that keeps the anchor, a home,
// a battery level); without a destination change the tree is not read
// again, and when only some anchors moved only their root costs are
// recomputed (O(k·n) for k moved UAVs). stats() counts each case. A
// restart builds the MST of all destinations at once (build()). Keys are
// the mission's destination vertices; every order below (root children,
// children in the preorders, ties in the exchanges) is by key.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "incremental/forest.hpp"

namespace uavroute {

class CtForest {
 public:
  /// What update() did, counted since construction.
  struct Stats {
    std::uint64_t updates = 0;     // calls of update()
    std::uint64_t skipped = 0;     // nothing changed: the tree and orders kept as they were
    std::uint64_t tree_reads = 0;  // destinations changed: the MST read again, all root costs
    // The destinations as they were (the MST not read again), then the
    // exchanges, after either
    std::uint64_t moved_costs = 0;  // the same UAVs: the root costs of the anchors that moved
    std::uint64_t fleet_costs = 0;  // a UAV came or went: every root cost (every index shifts)
  };

  /// The destinations (keys, sorted and distinct, with their points) at
  /// once: the MST built from scratch (Delaunay edges, Kruskal) rather than
  /// by n insertions; the same forest as add() in key order gives.
  static CtForest build(const std::vector<std::pair<VertexId, Point>>& destinations);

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

  const Stats& stats() const { return stats_; }

  /// T from scratch: solve_ct's tree over the same UAVs, destinations (in
  /// key order) and cap (verification).
  Length rebuilt_weight(const std::vector<Point>& uavs, std::size_t max_uavs) const;

 private:
  void replace_anchor();
  void compact_if_sparse();
  // The parts of update(): the MST as dense edges in key order; the root
  // costs (all of them, or those of the anchors that moved); the exchange
  // method and the orders.
  void read_tree();
  void all_root_costs(const std::vector<Point>& uavs);
  void moved_root_costs(const std::vector<Point>& uavs);
  void solve(std::size_t uav_count, std::size_t max_uavs);

  IncrementalForest mst_;
  std::map<VertexId, VertexId> vertex_of_;  // key → forest vertex, sorted by key
  std::vector<VertexId> key_of_;            // forest vertex → key
  VertexId anchor_ = kNoVertex;             // the forest vertex standing as its UAV
  Length weight_ = 0.0;
  std::vector<std::vector<VertexId>> orders_;
  // What the last update() worked from: valid while !tree_dirty_.
  bool tree_dirty_ = true;  // a destination came or went since
  std::vector<Point> uavs_;
  std::size_t cap_ = 0;
  std::vector<VertexId> keys_;  // dense index → key, increasing
  std::vector<Point> points_;
  std::vector<Edge> edges_;  // the MST over dense indices
  std::vector<Length> root_cost_;
  std::vector<std::uint32_t> root_uav_;
  Stats stats_;
};

}  // namespace uavroute
