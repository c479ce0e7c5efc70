// The instance the optimiser searches: vehicles and destinations as plain
// numbers, neighbour lists, and the rules a plan must keep. Built once per
// problem (or per mission version); the search never changes it.
//
// Nodes: destinations are 0 .. n-1; vehicle v's start is node n + v and its
// end (home) node n + m + v. Costs are Euclidean between node points; a
// vehicle with a turning radius flies Dubins legs, which are never shorter,
// and its routes are judged again by real flight lengths (dubins_moves).
//
// Objectives and constraints live in one place (`Objective`): the moves
// compute new route lengths from cached route data and ask it for the change
// in cost and whether a route is allowed, so a new objective (makespan) or
// route rule plugs in without touching the moves.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/geometry.hpp"
#include "core/types.hpp"

namespace uavroute {

/// A vehicle: Dubins legs leave `start` with its heading (a UAV that may
/// take off in any direction is given the heading it will take).
struct SearchVehicle {
  Pose start;
  Point end;                                                    // where the route ends (home)
  double turn_radius = 0.0;                                     // 0: straight legs
  double speed = 1.0;                                           // m/s (time = length / speed)
  double max_length = std::numeric_limits<double>::infinity();  // range
};

/// The cost of a plan from its routes' lengths, and which routes are
/// allowed. Moves and insertions call only these, with the plan's current
/// route lengths (one per vehicle) and the new lengths of the routes they
/// change, so an objective that looks at every route (makespan: the
/// longest time) plugs in here without touching them.
///
/// total: the sum of the lengths. makespan: the longest route time in
/// "metres at the fastest speed" (max_v length_v · s_max / s_v, so that
/// temperatures and tolerances keep the instance's length scale), plus
/// kTieBreak times the total length, which breaks ties between plans of
/// the same makespan (and guides the search where the longest route stays
/// the same). Destinations carry priorities: when not all fit within the
/// ranges, plans are compared by the priority they leave out first.
class Objective {
 public:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  static constexpr double kTieBreak = 1e-3;

  explicit Objective(ObjectiveKind kind = ObjectiveKind::total,
                     std::vector<std::uint32_t> priorities = {})
      : kind_(kind), priorities_(std::move(priorities)) {}
  ObjectiveKind kind() const { return kind_; }
  /// The plan's cost for these route lengths.
  double value(const std::vector<double>& lengths) const {
    double s = 0.0, most = 0.0;
    for (std::size_t v = 0; v < lengths.size(); ++v) {
      s += lengths[v];
      if (kind_ == ObjectiveKind::makespan) most = std::max(most, lengths[v] * weight(v));
    }
    return kind_ == ObjectiveKind::total ? s : most + kTieBreak * s;
  }
  /// The change in cost when route a becomes new_a long (and route b,
  /// unless kNone, new_b), the others staying as `lengths` has them.
  double delta(const std::vector<double>& lengths, std::size_t a, double new_a,
               std::size_t b = kNone, double new_b = 0.0) const {
    const double sum = (new_a - lengths[a]) + (b == kNone ? 0.0 : new_b - lengths[b]);
    if (kind_ == ObjectiveKind::total) return sum;
    double before = 0.0, others = 0.0;
    for (std::size_t v = 0; v < lengths.size(); ++v) {
      const double t = lengths[v] * weight(v);
      before = std::max(before, t);
      if (v != a && v != b) others = std::max(others, t);
    }
    double after = std::max(others, new_a * weight(a));
    if (b != kNone) after = std::max(after, new_b * weight(b));
    return (after - before) + kTieBreak * sum;
  }
  /// Whether vehicle `v` may fly a route of `length`.
  bool allows(const SearchVehicle& v, double length) const { return length <= v.max_length; }
  /// Destination d's priority (1 unless given).
  std::uint32_t priority(std::uint32_t d) const {
    return d < priorities_.size() ? priorities_[d] : 1u;
  }
  /// Whether some destinations have other priorities than others.
  bool prioritised() const {
    for (std::uint32_t p : priorities_) {
      if (p != priorities_.front()) return true;
    }
    return false;
  }
  /// The priority of these destinations together (what a plan leaves out).
  double priority_of(const std::vector<std::uint32_t>& destinations) const {
    double s = 0.0;
    for (std::uint32_t d : destinations)
      s += priority(d);
    return s;
  }
  /// Called once by the instance: the vehicles' speeds weigh their times.
  void bind(const std::vector<SearchVehicle>& vehicles);

 private:
  double weight(std::size_t v) const { return v < weights_.size() ? weights_[v] : 1.0; }
  ObjectiveKind kind_;
  std::vector<std::uint32_t> priorities_;
  std::vector<double> weights_;  // s_max / s_v
};

struct SearchInstanceOptions {
  std::size_t neighbours = 10;  // per destination, for the moves
  std::size_t depots = 4;       // nearest vehicle starts/ends per destination
  /// A longer list for ruin and recreate (its walk and its insertions); 0:
  /// `neighbours` serves (cheaper to build: for short, repeated searches).
  std::size_t wide_neighbours = 40;
};

class SearchInstance {
 public:
  /// Throws Error naming the field for non-finite points, bad radii,
  /// speeds ≤ 0 or ranges < 0.
  SearchInstance(std::vector<SearchVehicle> vehicles, std::vector<Point> destinations,
                 Objective objective = Objective{}, const SearchInstanceOptions& options = {});

  std::size_t destinations() const { return n_; }
  std::size_t vehicles() const { return vehicles_.size(); }
  std::size_t nodes() const { return points_.size(); }
  std::uint32_t start_node(std::size_t v) const { return static_cast<std::uint32_t>(n_ + v); }
  std::uint32_t end_node(std::size_t v) const {
    return static_cast<std::uint32_t>(n_ + vehicles_.size() + v);
  }
  bool is_destination(std::uint32_t node) const { return node < n_; }

  const Point& point(std::uint32_t node) const { return points_[node]; }
  const std::vector<Point>& points() const { return points_; }
  /// The Euclidean distance (sqrt of the squared one: std::hypot's overflow
  /// guard is not needed for range-checked coordinates and costs several
  /// times more on this hot path).
  double cost(std::uint32_t a, std::uint32_t b) const {
    return std::sqrt(squared_distance(points_[a], points_[b]));
  }

  const SearchVehicle& vehicle(std::size_t v) const { return vehicles_[v]; }
  const Objective& objective() const { return objective_; }

  /// The k nearest other destinations of destination d, nearest first.
  const std::vector<std::uint32_t>& neighbours(std::uint32_t d) const { return neighbours_[d]; }
  /// The wider list (wide_neighbours nearest, or `neighbours(d)`).
  const std::vector<std::uint32_t>& wide_neighbours(std::uint32_t d) const {
    return wide_.empty() ? neighbours_[d] : wide_[d];
  }
  /// The vehicles whose start or end is nearest to destination d.
  const std::vector<std::uint32_t>& near_vehicles(std::uint32_t d) const {
    return near_vehicles_[d];
  }
  /// The mean distance from a destination to its nearest neighbour (a
  /// length scale for tolerances and temperatures); 1 when undefined.
  double scale() const { return scale_; }

 private:
  std::size_t n_;
  std::vector<SearchVehicle> vehicles_;
  std::vector<Point> points_;
  Objective objective_;
  std::vector<std::vector<std::uint32_t>> neighbours_;
  std::vector<std::vector<std::uint32_t>> wide_;
  std::vector<std::vector<std::uint32_t>> near_vehicles_;
  double scale_ = 1.0;
};

}  // namespace uavroute
