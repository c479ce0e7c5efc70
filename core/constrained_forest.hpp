// The minimum constrained forest of algorithm CF at mission scale: m
// depots, m terminals and n destinations in the plane; a spanning forest
// of m trees, each holding exactly one depot and one terminal, of least
// Euclidean weight — the lower bound and the allocation of the MDMTSP
// (core/mdmtsp.hpp). Exact, for thousands of vertices, with a proof.
//
// It is a minimum-weight common basis of two graphic matroids on the
// complete graph, M1 with the depots identified and M2 with the terminals
// identified. Rather than the complete graph (O(N²) edges, which is what
// capped CF at 120 vertices), the solver works on a candidate set from the
// geometry and proves the answer optimal for the complete graph:
//  1. Candidates: the Delaunay edges of all points (they hold the spanning
//     trees), each point's `neighbours` nearest points, its `specials`
//     nearest depots and nearest terminals, and depot i – terminal i for
//     every i (so a constrained forest always exists among them).
//  2. A minimum-weight common basis of the candidates with its dual, the
//     weight splitting w1 + w2 = W on the forest's edges
//     (core/common_basis.hpp).
//  3. The certificate, against every pair of points a, b: the forest is a
//     minimum-w1 basis of M1 and a minimum-w2 basis of M2 on the complete
//     graph iff every pair outside it satisfies
//       W(ab) ≥ max w1 on ab's M1 circuit + max w2 on its M2 circuit
//     (split W(ab) between the two); then for any constrained forest F',
//     W(F') = w1(F') + w2(F') ≥ w1(F) + w2(F) = W(F). Checked exactly in
//     O(N²) time and O(N) memory (a depth-first pass per point).
//  4. Pairs that fail join the candidates and step 2 runs again (not seen
//     on uniform, clustered or duplicate points; tested with candidates
//     chosen too thin).
// Weights are integers: W(ab) = round(|ab| · scale) with scale = 2⁴⁰ / the
// bounding box's diagonal (a relative precision of 1e-12), the same for
// the candidates, the certificate and the complete-graph algorithm it is
// tested against, so "optimal" means exactly optimal for those integers.
//
// Cost (docs/benchmarks.md, CPU time): 55 ms at 1,000 points (10 depots),
// 0.34 s at 2,000 (20 depots), 1.0 s at 4,000, 7.3 s at 8,000 (40 depots)
// — the augmentations after the greedy start grow with the depots and
// their searches with the trees' size; the certificate is O(N²) time.
// Memory: O(N) (~3 KB a point, the candidates included).
// Limit: kCfMaxPoints points (tens of seconds there). Degenerate cases: no
// destinations (depot–terminal pairs), one UAV (the minimum spanning tree),
// duplicate points (zero-length edges), collinear points.
//
// Usage:
//   CfPoints pts{depots, terminals, destinations};
//   ConstrainedForest f = constrained_forest(pts);   // f.edges, f.weight, f.terminal_of
//   assert(check_constrained_forest(pts, f).ok);
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/mst.hpp"
#include "core/types.hpp"

namespace uavroute {

/// Vertices: depots 0 .. m-1, terminals m .. 2m-1, destinations 2m .. .
struct CfPoints {
  std::vector<Point> depots;
  std::vector<Point> terminals;  // as many as depots
  std::vector<Point> destinations;
  std::size_t size() const { return depots.size() + terminals.size() + destinations.size(); }
  Point at(VertexId v) const {
    const std::size_t m = depots.size();
    if (v < m) return depots[v];
    if (v < 2 * m) return terminals[v - m];
    return destinations[v - 2 * m];
  }
};

struct ConstrainedForest {
  std::vector<Edge> edges;               // sorted by edge_less; Euclidean weights
  Length weight = 0.0;                   // Σ of the edges' lengths
  std::int64_t units = 0;                // Σ of their integer weights (what is minimised)
  double scale = 1.0;                    // integer weight = round(length · scale)
  std::vector<std::size_t> terminal_of;  // per depot i: its tree's terminal (0 .. m-1)
  std::vector<std::int64_t> w1;          // per edge: the dual split (w2 = units − w1)
};

struct CfOptions {
  std::size_t neighbours = 8;  // nearest points per point among the candidates
  std::size_t specials = 3;    // nearest depots and nearest terminals per point
  std::size_t max_rounds = 8;  // candidate enlargements before the complete graph
};

/// The local step constrained_forest_local took (none: it gave up).
enum class CfLocal { none, leaf_added, hub_added, leaf_removed, reconnected };

struct CfStats {
  std::size_t candidates = 0;      // candidate edges in the last round
  std::size_t rounds = 0;          // solves (1 + enlargements)
  std::size_t added = 0;           // pairs added because their certificate failed
  std::size_t greedy = 0;          // edges taken by the greedy warm start (last round)
  std::size_t augmentations = 0;   // shortest augmenting paths (last round)
  std::size_t settled = 0;         // elements the searches settled (last round)
  std::size_t arcs = 0;            // arcs they relaxed (last round)
  std::size_t repairs = 0;         // potentials recomputed by Bellman–Ford (last round)
  std::size_t pairs_checked = 0;   // pairs the certificate examined (last round)
  bool warm = false;               // repair: the repaired forest was proven optimal as it was
  CfLocal local = CfLocal::none;   // constrained_forest_local: the step that was proven
  std::size_t freed = 0;           // local: old edges whose splits were freed (every round)
  std::size_t freed_by_cycle = 0;  // of them, freed for a contradiction of the new splits
};

/// The largest instance (depots + terminals + destinations) accepted.
inline constexpr std::size_t kCfMaxPoints = 10'000;

/// The integer weight of a segment: round(√(Δx² + Δy²) · scale), the one
/// definition every part of the solver (and its tests) uses. Rounded half
/// away from zero, as std::llround, inline (the local step sums it over
/// the whole forest): the value is at most 2⁴⁰ for a segment within the
/// points' bounding box, so the truncation is exact and so is the fraction;
/// anything else (negative, 9·10¹⁵ or more, not a number) is std::llround's.
inline std::int64_t cf_units(Point a, Point b, double scale) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  const double x = std::sqrt(dx * dx + dy * dy) * scale;
  if (!(x >= 0.0 && x < 9.0e15)) return std::llround(x);
  const auto t = static_cast<std::int64_t>(x);
  return x - static_cast<double>(t) >= 0.5 ? t + 1 : t;
}
/// scale = 2⁴⁰ / the diagonal of the points' bounding box (1 if it is 0).
double cf_scale(const CfPoints& points);

/// The minimum constrained forest, proven optimal for the complete graph.
/// Errors: invalid_argument naming "terminals" when the counts differ or
/// there is no depot; limit_exceeded beyond kCfMaxPoints.
ConstrainedForest constrained_forest(const CfPoints& points, const CfOptions& options = {},
                                     CfStats* stats = nullptr);

/// A warm start for a live mission's forest after changes. `before` is the
/// forest of the previous instance (its edges, its dual) and previous_of[v]
/// the vertex of that instance each vertex of `points` was, at the same
/// place and of the same kind (kNoVertex: new, or moved). The forest is
/// repaired — the previous edges between surviving vertices kept, the rest
/// completed greedily — given potentials by Bellman–Ford started from the
/// previous dual, and certified against every pair; when the repaired
/// forest is not optimal (or not a constrained forest) it is solved again
/// from scratch. Either way the result is what constrained_forest proves
/// optimal (the same integer weight). O(N²) for the certificate, as
/// constrained_forest; cheaper than it when the change is local (no
/// augmentations, and Bellman–Ford from a nearly feasible dual).
ConstrainedForest constrained_forest_repair(const CfPoints& points, const ConstrainedForest& before,
                                            const std::vector<VertexId>& previous_of,
                                            const CfOptions& options = {},
                                            CfStats* stats = nullptr);

/// The local step after one destination was added to or removed from the
/// instance of `before` (previous_of as for constrained_forest_repair; the
/// depots, the terminals and the integer scale unchanged). Added: hung from
/// its nearest point, then joined to more of its nearest points of the
/// same tree where that makes the tree lighter (Chin–Houck). Removed as a
/// leaf: its edge dropped; removed with more edges: the pieces of its tree
/// joined again by Kruskal over their lightest pairs (a piece with neither
/// depot nor terminal may join another tree). Every other edge keeps its
/// split, and the new edges get splits proven against exactly the pairs
/// whose tree paths cross one — the other pairs' paths and splits are
/// those `before` certified (docs/incremental.md, "The local certificate").
/// O(N) to renumber and to place the edges, O(S · T) for the certificate
/// with S the points below the new edges and T their trees' size.
/// nullopt when the change is not of this kind, the step's forest is not
/// provably optimal, or S is too large to be local: the caller repairs in
/// full. A result is exactly what constrained_forest proves optimal.
std::optional<ConstrainedForest> constrained_forest_local(const CfPoints& points,
                                                          const ConstrainedForest& before,
                                                          const std::vector<VertexId>& previous_of,
                                                          CfStats* stats = nullptr);

struct CfCheck {
  bool ok = false;               // a constrained forest, and the certificate holds
  std::vector<Edge> violations;  // pairs whose dual constraint fails (at most 64)
  std::size_t pairs_checked = 0;
};

/// Verifies `forest` from scratch: every tree holds exactly one depot and
/// one terminal, it spans every point, its integer weight is `units`, and
/// its dual split proves it minimal against every pair of points. O(N²).
CfCheck check_constrained_forest(const CfPoints& points, const ConstrainedForest& forest);

}  // namespace uavroute
