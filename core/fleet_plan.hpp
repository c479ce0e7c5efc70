// A plan for a fleet during the search: one route per vehicle with cached
// route data (HGS style), so that a move's effect on a route's length is
// computed in O(1) before anything changes.
//
// Route r is the node sequence start(r), its destinations, end(r); "slot" i
// of a route is its i-th node in that sequence (0 = the start, size + 1 =
// the end). prefix(r, i) is the length flown from the start to slot i, so
// the length of any piece between two slots is a difference of prefixes
// (costs are symmetric: a reversed piece has the same length).
#pragma once

#include <cstdint>
#include <vector>

#include "core/search_instance.hpp"

namespace uavroute {

class FleetPlan {
 public:
  using Node = std::uint32_t;
  static constexpr Node kUnassigned = static_cast<Node>(-1);

  /// routes[v] lists vehicle v's destinations in flying order; each
  /// destination at most once (those in no route are unassigned).
  FleetPlan(const SearchInstance& instance, const std::vector<std::vector<Node>>& routes);

  const SearchInstance& instance() const { return *inst_; }
  std::size_t route_count() const { return routes_.size(); }
  const std::vector<Node>& stops(std::size_t r) const { return routes_[r].stops; }
  std::size_t size(std::size_t r) const { return routes_[r].stops.size(); }
  double length(std::size_t r) const { return lengths_[r]; }
  /// Every route's length, by vehicle (what the Objective judges).
  const std::vector<double>& lengths() const { return lengths_; }
  /// The objective's value (the total length for ObjectiveKind::total,
  /// kept up to date with every change).
  double cost() const {
    return inst_->objective().kind() == ObjectiveKind::total ? total_
                                                             : inst_->objective().value(lengths_);
  }

  /// The node at slot i of route r (0: start, size + 1: end).
  Node at(std::size_t r, std::size_t slot) const {
    const Route& x = routes_[r];
    if (slot == 0) return inst_->start_node(r);
    if (slot > x.stops.size()) return inst_->end_node(r);
    return x.stops[slot - 1];
  }
  double prefix(std::size_t r, std::size_t slot) const { return routes_[r].prefix[slot]; }

  Node route_of(Node d) const { return route_of_[d]; }
  /// The slot of an assigned destination in its route (1 .. size).
  std::size_t slot_of(Node d) const { return slot_of_[d]; }
  const std::vector<Node>& unassigned() const { return unassigned_; }

  /// Replaces route r's stops and recomputes its cached data: O(size).
  /// Destinations newly in the route leave wherever they were before
  /// only when the caller also rewrites that route (set_routes keeps
  /// every destination in at most one route).
  void set_route(std::size_t r, std::vector<Node> stops);
  /// Takes destination d out of its route (it becomes unassigned).
  void remove(Node d);
  /// Inserts an unassigned destination d into route r before slot `slot`
  /// (1 .. size + 1).
  void insert(Node d, std::size_t r, std::size_t slot);

  double cost_of(Node a, Node b) const { return inst_->cost(a, b); }

  /// A journal of changes: after begin_trial(), rollback() restores every
  /// route (and the unassigned list) as it was, in time proportional to the
  /// routes changed; commit() keeps the changes.
  void begin_trial();
  void rollback();
  void commit() { trial_ = false; }
  /// Recomputes every cached value from scratch and returns the largest
  /// difference from the cached ones (for tests).
  double check() const;

 private:
  struct Route {
    std::vector<Node> stops;
    std::vector<double> prefix;  // size + 2 entries
    int shifted = 0;             // incremental updates since the last full refresh
  };
  void refresh(std::size_t r);
  void reslot(std::size_t r, std::size_t from);
  void save(std::size_t r);

  const SearchInstance* inst_;
  std::vector<Route> routes_;
  std::vector<double> lengths_;  // routes_[r].prefix.back(), by route
  std::vector<Node> route_of_;
  std::vector<std::uint32_t> slot_of_;
  std::vector<Node> unassigned_;
  double total_ = 0.0;
  // The journal.
  bool trial_ = false;
  std::vector<char> saved_;
  std::vector<std::pair<std::size_t, Route>> journal_;
  std::vector<Node> saved_unassigned_;
  double saved_total_ = 0.0;
};

}  // namespace uavroute
