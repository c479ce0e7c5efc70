// The routing chapter's algorithms on a Problem (Rathinam & Sengupta).
//
// | function          | problem                          | guarantee (metric)        |
// |-------------------|----------------------------------|---------------------------|
// | solve_double_tree | one UAV, closed tour             | 2 × optimum               |
// | solve_christofides| one UAV, closed tour             | 1.5 × optimum             |
// | solve_alternating | RAP(1): one Dubins UAV           | see docs/algorithms.md    |
// | solve_mva         | RAP(m): m Dubins UAVs, return    | ≈ 6.07 W when points ≥ 2r |
// | solve_ct          | GMTSP: at most p UAVs, return    | 2 × optimum               |
// | solve_cf          | MDMTSP: depots to m terminals    | 2 × optimum               |
// | solve_sdtsp       | one depot, fixed costs per UAV   | exact reduction to a TSP  |
//
// Except for alternating and mva, legs are straight (the variants are
// metric TSPs; turning radii are not used). Every solution carries a lower
// bound on the optimum of its own problem. All functions validate their
// input and throw Error naming the field at fault.
#pragma once

#include <vector>

#include "core/mst.hpp"
#include "core/problem.hpp"

namespace uavroute {

Solution solve_double_tree(const Problem& problem);
Solution solve_christofides(const Problem& problem);
Solution solve_alternating(const Problem& problem);
Solution solve_mva(const Problem& problem);
Solution solve_ct(const Problem& problem);
Solution solve_cf(const Problem& problem);
Solution solve_sdtsp(const Problem& problem);

/// A lower bound on any path start → (all of `points`) → end in the plane:
/// the Held–Karp bound of the tour over them minus |end − start| (Euclidean,
/// so it bounds Dubins paths too). `known` is the length of some such path.
Length held_karp_path_bound(Point start, const std::vector<Point>& points, Point end, Length known);

struct BestOptions {
  int headings = 16;         // k, per destination, for the heading DP
  double search_ms = 400.0;  // time for local search, split over the routes
};
/// The best routes uavroute knows: for one UAV, a Christofides tour
/// improved by 2-opt/Or-opt, with headings by dynamic programming (and the
/// alternating algorithm's routes when those are shorter); for m UAVs, the
/// MVA allocation with each route improved the same way, never worse than
/// MVA's own route. Lower bound: Held–Karp for one UAV, the forest for m.
Solution solve_best(const Problem& problem, const BestOptions& options = {});

/// The MVA spanning forest: vertices are UAVs 0 .. m-1 then destinations
/// m .. m+n-1; UAVs are joined to a virtual root at zero cost, so each
/// destination hangs in exactly one UAV's tree. Returns the non-root edges
/// (sorted by edge_less); their weight W bounds every solution from below.
SpanningTree mva_forest(const std::vector<Point>& uavs, const std::vector<Point>& destinations);

/// Legs for a UAV flying `sequence` and then to `end` (home or terminal).
/// With turn_radius > 0 and `dubins`, each leg is the shortest Dubins path
/// with free arrival heading from the pose reached (algorithm S); otherwise
/// straight. Returns the route with legs and length filled in.
Route fly_free_headings(const Problem& problem, std::size_t uav, std::vector<std::size_t> sequence,
                        Point end, bool dubins);

/// The largest problem (UAVs + destinations + terminals) solve_cf accepts:
/// weighted matroid intersection on the complete graph costs about
/// O(N⁵) in the worst case.
inline constexpr std::size_t kCfMaxVertices = 120;

}  // namespace uavroute
