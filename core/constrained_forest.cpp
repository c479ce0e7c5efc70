#include "core/constrained_forest.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/cf_internal.hpp"
#include "core/common_basis.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/graphic_forest.hpp"
#include "core/nearest.hpp"

namespace uavroute {

double cf_scale(const CfPoints& points) {
  if (points.size() == 0) return 1.0;
  Point lo = points.at(0), hi = lo;
  for (VertexId v = 0; v < points.size(); ++v) {
    const Point q = points.at(v);
    lo.x = std::min(lo.x, q.x), lo.y = std::min(lo.y, q.y);
    hi.x = std::max(hi.x, q.x), hi.y = std::max(hi.y, q.y);
  }
  const double diagonal = distance(lo, hi);
  return diagonal > 0.0 ? std::ldexp(1.0, 40) / diagonal : 1.0;
}

ConstrainedForest constrained_forest(const CfPoints& points, const CfOptions& options,
                                     CfStats* stats) {
  detail::check_cf_points(points);
  CfStats local;
  CfStats& st = stats ? *stats : local;
  st = {};
  const detail::CfMatroids mats = detail::cf_matroids(points);
  const double scale = cf_scale(points);
  const std::size_t rank = points.size() - points.depots.size();
  std::vector<Edge> cand = detail::cf_candidates(points, options);
  for (;;) {
    ++st.rounds;
    std::vector<std::int64_t> w(cand.size());
    for (std::size_t i = 0; i < cand.size(); ++i)
      w[i] = cf_units(points.at(cand[i].u), points.at(cand[i].v), scale);
    CommonBasisStats bs;
    auto basis = min_weight_common_basis(cand, w, mats.m1, mats.m2, rank, &bs, false);
    if (!basis) {
      throw Error(Errc::infeasible, "terminals", "no forest pairs every depot with a terminal");
    }
    st.candidates = cand.size(), st.greedy = bs.greedy, st.augmentations = bs.augmentations;
    st.settled = bs.reached, st.arcs = bs.arcs, st.repairs = bs.repairs;
    ConstrainedForest f = detail::cf_forest_of(points, cand, *basis, scale);
    st.pairs_checked = 0;
    std::vector<Edge> bad =
        detail::cf_violations(points, f.edges, f.w1, scale, cand.size() + 1024, st.pairs_checked);
    if (bad.empty()) return f;
    if (std::any_of(bad.begin(), bad.end(),
                    [&](const Edge& e) { return detail::cf_is_candidate(cand, e); })) {
      // A candidate pair fails: the potentials, not the candidates, are at
      // fault (never seen). Solve again with them checked and repaired.
      basis = min_weight_common_basis(cand, w, mats.m1, mats.m2, rank, &bs, true);
      st.repairs = bs.repairs;
      f = detail::cf_forest_of(points, cand, *basis, scale);
      st.pairs_checked = 0;
      bad =
          detail::cf_violations(points, f.edges, f.w1, scale, cand.size() + 1024, st.pairs_checked);
      if (bad.empty()) return f;
    }
    // Some pair is lighter than the dual allows: it joins the candidates.
    st.added += bad.size();
    cand.insert(cand.end(), bad.begin(), bad.end());
    std::sort(cand.begin(), cand.end(),
              [](const Edge& a, const Edge& b) { return a.u != b.u ? a.u < b.u : a.v < b.v; });
    cand.erase(std::unique(cand.begin(), cand.end(),
                           [](const Edge& a, const Edge& b) { return a.u == b.u && a.v == b.v; }),
               cand.end());
    if (st.rounds >= options.max_rounds) {
      // Never seen; the complete graph is the last resort (and always exact).
      cand.clear();
      for (VertexId a = 0; a < points.size(); ++a) {
        for (VertexId b = a + 1; b < points.size(); ++b) {
          if (!detail::cf_loop(points, a, b))
            cand.push_back(Edge{a, b, distance(points.at(a), points.at(b))});
        }
      }
    }
  }
}

CfCheck check_constrained_forest(const CfPoints& points, const ConstrainedForest& forest) {
  detail::check_cf_points(points);
  CfCheck out;
  const std::size_t m = points.depots.size(), nv = points.size();
  if (forest.edges.size() != nv - m || forest.w1.size() != forest.edges.size()) return out;
  std::vector<std::size_t> parent(nv);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  std::int64_t units = 0;
  for (const Edge& e : forest.edges) {
    if (e.u >= nv || e.v >= nv || e.u == e.v) return out;
    const std::size_t a = detail::cf_find(parent, e.u), b = detail::cf_find(parent, e.v);
    if (a == b) return out;  // a cycle
    parent[a] = b;
    units += cf_units(points.at(e.u), points.at(e.v), forest.scale);
  }
  if (units != forest.units) return out;
  // n + m acyclic edges on n + 2m vertices: m trees; each needs one depot
  // and one terminal.
  std::vector<int> depots(nv, 0), terminals(nv, 0);
  for (std::size_t i = 0; i < m; ++i)
    ++depots[detail::cf_find(parent, i)], ++terminals[detail::cf_find(parent, m + i)];
  for (std::size_t v = 0; v < nv; ++v) {
    if (detail::cf_find(parent, v) == v && (depots[v] != 1 || terminals[v] != 1)) return out;
  }
  out.violations =
      detail::cf_violations(points, forest.edges, forest.w1, forest.scale, 64, out.pairs_checked);
  out.ok = out.violations.empty();
  return out;
}

}  // namespace uavroute
