// The local step's geometry (the points on a uniform grid) and the
// changed trees in preorder (docs/incremental.md, "The local certificate").
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/cf_internal.hpp"
#include "core/cf_local_walk.hpp"

namespace uavroute::detail {

CfLocalGeometry::CfLocalGeometry(const CfPoints& p) {
  const std::size_t nv = p.size();
  at.resize(nv);
  for (VertexId v = 0; v < nv; ++v)
    at[v] = p.at(v);
  // The grid, by a counting sort of the cells in row order (a row's cells
  // are consecutive, so a box's row is one range); with no point, one
  // empty cell.
  if (nv == 0) {
    cell_start.assign(2, 0);
    row_lo.assign(1, std::numeric_limits<double>::infinity());
    row_hi.assign(1, -std::numeric_limits<double>::infinity());
    return;
  }
  double xlo = at[0].x, xhi = at[0].x, ylo = at[0].y, yhi = at[0].y;
  for (VertexId v = 0; v < nv; ++v) {
    xlo = std::min(xlo, at[v].x), xhi = std::max(xhi, at[v].x);
    ylo = std::min(ylo, at[v].y), yhi = std::max(yhi, at[v].y);
  }
  side =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(2.0 * static_cast<double>(nv))));
  x0 = xlo, y0 = ylo;
  cell = std::max(xhi - xlo, yhi - ylo) / static_cast<double>(side);
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;  // one point, or a subnormal spread
  std::vector<std::size_t> of(nv);
  cell_start.assign(side * side + 1, 0);
  for (VertexId v = 0; v < nv; ++v) {
    of[v] = row(at[v].y) * side + column(at[v].x);
    ++cell_start[of[v] + 1];
  }
  for (std::size_t c = 0; c < side * side; ++c)
    cell_start[c + 1] += cell_start[c];
  std::vector<std::size_t> put(cell_start.begin(), cell_start.end() - 1);
  by_cell.resize(nv);
  row_lo.assign(side, std::numeric_limits<double>::infinity());
  row_hi.assign(side, -std::numeric_limits<double>::infinity());
  for (VertexId v = 0; v < nv; ++v) {
    by_cell[put[of[v]]++] = v;
    const std::size_t j = of[v] / side;
    row_lo[j] = std::min(row_lo[j], at[v].y), row_hi[j] = std::max(row_hi[j], at[v].y);
  }
}

Preorder cf_preorder(const CfTrees& trees, const CfLocalIndex& index, const CfLocalGeometry& g,
                     std::size_t m, const std::vector<std::int64_t>& w1,
                     const std::vector<Mask>& bits) {
  Preorder o;
  o.pos.assign(g.at.size(), Preorder::kNone);
  const std::size_t n = trees.members.size();
  o.vert.reserve(n), o.parent.reserve(n), o.edge.reserve(n);
  std::vector<VertexId> stack;
  for (VertexId d = 0; d < m; ++d) {
    if (!trees.member[d]) continue;
    stack.assign(1, d);
    while (!stack.empty()) {
      const VertexId v = stack.back();
      stack.pop_back();
      const VertexId up = index.up1[v];
      o.pos[v] = static_cast<std::uint32_t>(o.vert.size());
      o.vert.push_back(v);
      o.parent.push_back(up == kNoVertex ? Preorder::kNone : o.pos[up]);
      o.edge.push_back(up == kNoVertex ? kNoId : trees.pe1[v]);
      const auto [lo, hi] = trees.around(v);
      for (auto it = lo; it != hi; ++it) {
        if (it->first != up) stack.push_back(it->first);
      }
    }
  }
  const std::size_t k = o.vert.size();
  o.end.resize(k), o.bit.resize(k), o.s1.resize(k), o.s2.resize(k), o.box.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    const Point at = g.at[o.vert[i]];
    o.box[i] = {at.x, at.x, at.y, at.y};
    o.end[i] = static_cast<std::uint32_t>(i + 1);
    const std::size_t id = o.edge[i];
    if (id == kNoId) {
      o.bit[i] = 0, o.s1[i] = o.s2[i] = kCfEmptyPath;
    } else {
      o.bit[i] = bits[id], o.s1[i] = w1[id], o.s2[i] = trees.units[id] - w1[id];
    }
  }
  for (std::size_t i = k; i-- > 0;) {  // children after their parents
    const std::uint32_t up = o.parent[i];
    if (up == Preorder::kNone) continue;
    o.end[up] = std::max(o.end[up], o.end[i]);
    Box& b = o.box[up];
    const Box& c = o.box[i];
    b = {std::min(b.x0, c.x0), std::max(b.x1, c.x1), std::min(b.y0, c.y0), std::max(b.y1, c.y1)};
  }
  return o;
}

}  // namespace uavroute::detail
