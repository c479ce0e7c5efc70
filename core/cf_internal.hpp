// Internal to the constrained-forest solver (core/constrained_forest*.cpp):
// the matroids, the candidate edges, the certificate against every pair,
// and the forest read from a common basis. Not a public API.
#pragma once

#include <cstdint>
#include <vector>

#include "core/cf_local_index.hpp"
#include "core/common_basis.hpp"
#include "core/constrained_forest.hpp"
#include "core/matroid_intersection.hpp"

namespace uavroute::detail {

std::size_t cf_find(std::vector<std::size_t>& parent, std::size_t v);

/// Errors naming the field for a bad instance (counts, limit, finiteness).
void check_cf_points(const CfPoints& p);

/// M1: the depots identified (class 0); M2: the terminals identified.
struct CfMatroids {
  GraphicMatroid m1, m2;
};
CfMatroids cf_matroids(const CfPoints& p);

/// Depot–depot and terminal–terminal pairs: loops in one of the matroids.
bool cf_loop(const CfPoints& p, VertexId a, VertexId b);

/// The candidate edges, sorted by (u, v), no loops.
std::vector<Edge> cf_candidates(const CfPoints& p, const CfOptions& o);

/// Whether e is among the candidates (sorted by (u, v)).
bool cf_is_candidate(const std::vector<Edge>& cand, const Edge& e);

/// f.terminal_of from f.edges: the terminal in each depot's tree.
void cf_assign_terminals(const CfPoints& p, ConstrainedForest& f);

/// The pairs whose dual constraint fails for `forest` (a constrained
/// forest) and its split `w1`: at most `limit`; `checked` counts the pairs.
std::vector<Edge> cf_violations(const CfPoints& p, const std::vector<Edge>& forest,
                                const std::vector<std::int64_t>& w1, double scale,
                                std::size_t limit, std::size_t& checked);

/// Completes the certificate of `forest`, in which every edge but those of
/// `fresh` (at most 24) carries a split that a previous certificate proved
/// and the `fresh` ones are new or free to change (every other difference
/// from that forest a removal): finds w1 on them against the pairs whose
/// tree paths cross one (near their w1 as given). False when none exists,
/// the forest is no common basis, or more than `max_sources` points lie
/// below the `fresh` edges; `blame` then receives the edges whose old
/// splits made a pair fail whatever the new ones, or (`*infeasible` set)
/// those whose path maxima set the bounds on a contradiction of the new
/// splits' system, if any (freeing them too may succeed). `checked`
/// counts the pairs examined.
/// `geometry` is the instance's (built once for every call on it);
/// `counts`, when given, what the check did (for the tests).
struct CfLocalCounts {
  std::size_t by_grid = 0;  // sources whose pairs came from the grid
  std::size_t pruned = 0;   // subtrees the walks passed over
};
struct CfLocalGeometry {
  std::vector<Point> at;  // per vertex
  // A uniform grid of side × side cells (about two cells a point) over the
  // points' bounding square: cell (i, j) at row j holds
  // by_cell[cell_start[j·side + i] .. cell_start[j·side + i + 1]); the
  // points of row j lie within [row_lo[j], row_hi[j]] in y.
  double x0 = 0.0, y0 = 0.0, cell = 1.0;
  std::size_t side = 1;
  std::vector<std::size_t> cell_start;
  std::vector<VertexId> by_cell;
  std::vector<double> row_lo, row_hi;
  explicit CfLocalGeometry(const CfPoints& p);
  // The cells meeting the square of half-width r about c: columns
  // [i0, i1], rows [j0, j1]. A point's cell is (column(x), row(y)); the
  // cell of every point in the square is in the range (each step is
  // monotone).
  struct Cells {
    std::size_t i0, i1, j0, j1;
  };
  std::size_t column(double x) const { return at_most((x - x0) / cell); }
  std::size_t row(double y) const { return at_most((y - y0) / cell); }
  Cells box(Point c, double r) const {
    return {column(c.x - r), column(c.x + r), row(c.y - r), row(c.y + r)};
  }
  // The points in cells b (one step a row).
  std::size_t count(const Cells& b) const {
    std::size_t n = 0;
    for (std::size_t j = b.j0; j <= b.j1; ++j)
      n += cell_start[j * side + b.i1 + 1] - cell_start[j * side + b.i0];
    return n;
  }
  // Every point within r of c to f, and some beyond (in each row of
  // box(c, r), the columns within r of c at that row's least distance in
  // y, widened far beyond the rounding of the square root), until f
  // returns false; false then.
  template <class F>
  bool each_near(Point c, double r, F&& f) const {
    const Cells b = box(c, r);
    for (std::size_t j = b.j0; j <= b.j1; ++j) {
      const double dy = std::max(std::max(row_lo[j] - c.y, c.y - row_hi[j]), 0.0);
      if (!(dy <= r)) continue;  // beyond r, or an empty row
      const double h = std::sqrt(std::max(0.0, r * r - dy * dy)) + 1e-6 * r;
      const std::size_t lo = cell_start[j * side + column(c.x - h)];
      const std::size_t hi = cell_start[j * side + column(c.x + h) + 1];
      for (std::size_t k = lo; k < hi; ++k) {
        if (!f(by_cell[k])) return false;
      }
    }
    return true;
  }

  // The points cell ring by cell ring about c's cell (ring r: the cells r
  // columns or rows away) to f, until stop(d) holds for d at most the
  // distance from c to any point of the rings left (a cell's points lie
  // in it up to a rounding far below the margin).
  template <class F, class S>
  void each_by_rings(Point c, F&& f, S&& stop) const {
    const auto ci = static_cast<std::ptrdiff_t>(column(c.x)),
               cj = static_cast<std::ptrdiff_t>(row(c.y));
    const auto n = static_cast<std::ptrdiff_t>(side);
    const auto cells = [&](std::ptrdiff_t j, std::ptrdiff_t i0, std::ptrdiff_t i1) {
      if (j < 0 || j >= n) return;
      i0 = std::max<std::ptrdiff_t>(i0, 0), i1 = std::min(i1, n - 1);
      if (i0 > i1) return;
      const std::size_t row_at = static_cast<std::size_t>(j) * side;
      for (std::size_t k = cell_start[row_at + static_cast<std::size_t>(i0)];
           k < cell_start[row_at + static_cast<std::size_t>(i1) + 1]; ++k)
        f(by_cell[k]);
    };
    for (std::ptrdiff_t r = 0; r < n; ++r) {  // ring n - 1 reaches every cell
      if (r >= 2 && stop((static_cast<double>(r - 1) - 1e-9) * cell)) return;
      if (r == 0) {
        cells(cj, ci, ci);
        continue;
      }
      cells(cj - r, ci - r, ci + r);
      cells(cj + r, ci - r, ci + r);
      for (std::ptrdiff_t j = cj - r + 1; j <= cj + r - 1; ++j) {
        cells(j, ci - r, ci - r);
        cells(j, ci + r, ci + r);
      }
    }
  }

 private:
  std::size_t at_most(double v) const {
    if (!(v > 0.0)) return 0;
    return v >= static_cast<double>(side - 1) ? side - 1 : static_cast<std::size_t>(v);
  }
};
/// `index` is the kept index of `forest` but for the trees of the `fresh`
/// edges' ends and `changed_tree` (a depot's index, or none: beyond the
/// depots), which are indexed again; invalid or of another size, every
/// tree is. On success it is the index of `forest` with its new splits.
bool cf_split_new_edges(const CfPoints& p, const CfLocalGeometry& geometry,
                        const std::vector<Edge>& forest, std::vector<std::int64_t>& w1,
                        const std::vector<std::size_t>& fresh, double scale,
                        std::size_t max_sources, std::size_t& checked, CfLocalIndex& index,
                        std::uint32_t changed_tree, std::vector<std::size_t>* blame = nullptr,
                        bool* infeasible = nullptr, CfLocalCounts* counts = nullptr);

/// The forest of a common basis of the candidates, with its split.
ConstrainedForest cf_forest_of(const CfPoints& p, const std::vector<Edge>& cand,
                               const CommonBasis& basis, double scale);

}  // namespace uavroute::detail
