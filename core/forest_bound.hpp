// A Lagrangian lower bound on the total length of any plan for a fleet
// (every vehicle flies start → its destinations → end, each destination
// served by exactly one vehicle), valid for Euclidean and hence Dubins
// lengths; for one vehicle it is the Held–Karp bound of the path.
//
// Relaxation. Join every start to one root. A plan's legs then form a
// spanning tree of {root, destinations, ends} — each vehicle's path hangs
// from the root at its start — in which every destination has degree 2,
// every end degree 1 and every start one leg besides its root edge (a
// vehicle with no destinations flies start → end directly). Edges no plan
// has (end–end, a start to another vehicle's end) are left out. Pricing
// the degrees with π, w(π) = MST under c_ij + π_i + π_j − 2 Σ_d π_d −
// Σ_e π_e − Σ_s π_s is at most any plan's length for every π (the π
// terms of a plan's own tree cancel), and subgradient ascent raises it.
//
// Computation. The ascent runs on a sparse candidate graph (Delaunay
// edges, k nearest neighbours, nearest starts and ends), where a spanning
// tree costs O(E log E); a sparse tree may be heavier than the complete
// graph's, so the bound returned is w(π_best) evaluated once more on the
// complete graph (O(N²) time, O(N) memory), then lowered by a relative
// 1e-9 against rounding. Above `dense_limit` vertices no certified value is
// computed (bound = 0; the caller keeps the forest bound).
#pragma once

#include <vector>

#include "core/search_budget.hpp"
#include "core/search_instance.hpp"

namespace uavroute {

struct ForestBoundOptions {
  std::size_t neighbours = 10;  // candidate edges per destination (plus Delaunay)
  int max_iterations = 0;       // 0: the full schedule
  int period = 0;               // the ascent's initial period; 0: automatic
  /// Stop when a period gains less than this fraction of the bound (the
  /// ascent's tail; subgradient.hpp); 0: run the whole schedule.
  double stall = 1e-5;
  std::size_t dense_limit = 20000;  // the complete-graph check's size limit (vertices)
  /// π from an earlier call, indexed by node (instance.nodes() entries;
  /// any other size is ignored), finite. A warm start reaches a good bound
  /// in fewer iterations.
  std::vector<double> warm;
};

struct ForestBound {
  double bound = 0.0;      // certified (complete graph)
  double sparse = 0.0;     // the ascent's best on the candidate graph (not certified)
  std::vector<double> pi;  // by node; feed back as `warm`
  int iterations = 0;
  bool optimal = false;  // the tree at π was a plan: bound = the optimum
};

ForestBound forest_bound(const SearchInstance& instance, const SearchBudget& budget,
                         const ForestBoundOptions& options = {});

/// w(π) on the complete graph (the certified evaluation), for tests and
/// for re-checking a stored π against a changed instance.
double forest_bound_at(const SearchInstance& instance, const std::vector<double>& pi);

}  // namespace uavroute
