// Tour improvement by local search: 2-opt and Or-opt with neighbour lists
// and don't-look bits (Bentley, 1992), for a single closed tour or a path
// with fixed ends. Never makes a tour longer; keeps it a permutation.
//
// Complexity: each pass tries O(n · k) moves (k neighbours); an accepted
// 2-opt reverses the shorter side of the tour, O(n) worst case. Neighbour
// lists: the k nearest (brute force, O(n²) once) up to 5,000 points, the
// Delaunay neighbours beyond.
#pragma once

#include <vector>

#include "core/dubins.hpp"
#include "core/tour.hpp"
#include "core/types.hpp"

namespace uavroute {

struct LocalSearchOptions {
  std::size_t neighbours = 10;
  /// Positions (indices into the tour or path) to examine first: where a
  /// change happened, so a short budget is spent there.
  std::vector<std::size_t> first;
  double time_limit_ms = 1e9;  // stop improving after this long (the tour stays valid)
};

/// Improves a closed tour over `points` (tour[0] stays first).
Tour improve_tour(const std::vector<Point>& points, Tour tour,
                  const LocalSearchOptions& options = {});

/// Improves an open path over `points` from tour.front() to tour.back()
/// (both ends fixed).
Tour improve_path(const std::vector<Point>& points, Tour path,
                  const LocalSearchOptions& options = {});

}  // namespace uavroute

namespace uavroute {

/// The order in which to visit `stops` on a path from `start` to `end`
/// (both fixed), improved by improve_path from the given order: returns a
/// permutation of 0 .. stops.size()-1.
std::vector<std::size_t> improve_order(Point start, const std::vector<Point>& stops, Point end,
                                       const LocalSearchOptions& options = {});

/// Or-opt judged by real flight lengths, for routes whose stops are within
/// a few turning radii of each other (where Euclidean lengths mislead):
/// single stops move next to one of their nearest stops when the whole
/// flight — algorithm S legs (free arrival headings) from `start` through
/// the stops to `end` — gets shorter. O(n) Dubins paths per candidate;
/// bounded by options.time_limit_ms. Returns a permutation of the stops.
std::vector<std::size_t> improve_order_dubins(const Pose& start, const std::vector<Point>& stops,
                                              Point end, double radius,
                                              const LocalSearchOptions& options = {});

/// The length of that flight for a given order.
Length free_heading_flight(const Pose& start, const std::vector<Point>& stops,
                           const std::vector<std::size_t>& order, Point end, double radius);

/// Moves destinations between routes: a destination leaves its route where
/// that saves more than inserting it next to one of its nearest neighbours
/// in another route costs (relocate), or swaps places with such a neighbour
/// when that shortens both routes together (exchange); Euclidean lengths,
/// until no move gains or the time is up. routes[u] lists indices into `points` flown from
/// starts[u] to ends[u]. Returns the new routes (every index still in exactly one); the total
/// Euclidean length never grows.
std::vector<std::vector<std::size_t>> relocate_between_routes(
    const std::vector<Point>& points, const std::vector<Point>& starts,
    const std::vector<Point>& ends, std::vector<std::vector<std::size_t>> routes,
    const LocalSearchOptions& options = {});

}  // namespace uavroute
