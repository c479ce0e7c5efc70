#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/cf_internal.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/graphic_forest.hpp"
#include "core/nearest.hpp"

namespace uavroute::detail {

using detail::GraphicForest;

std::size_t cf_find(std::vector<std::size_t>& parent, std::size_t v) {
  while (parent[v] != v)
    v = parent[v] = parent[parent[v]];
  return v;
}

void check_cf_points(const CfPoints& p) {
  if (p.depots.empty()) throw Error(Errc::invalid_argument, "terminals", "cf needs a depot");
  if (p.terminals.size() != p.depots.size()) {
    throw Error(Errc::invalid_argument, "terminals",
                "cf needs one terminal per depot (" + std::to_string(p.depots.size()) + "), got " +
                    std::to_string(p.terminals.size()));
  }
  if (p.size() > kCfMaxPoints) {
    throw Error(Errc::limit_exceeded, "destinations",
                "cf accepts at most " + std::to_string(kCfMaxPoints) +
                    " depots + terminals + destinations (got " + std::to_string(p.size()) + ")");
  }
  for (VertexId v = 0; v < p.size(); ++v) {
    if (!is_finite(p.at(v))) throw Error(Errc::non_finite, "points", "must be finite");
  }
}

// M1: the depots identified (class 0); M2: the terminals identified.
CfMatroids cf_matroids(const CfPoints& p) {
  const std::size_t m = p.depots.size(), nv = p.size();
  CfMatroids out{{std::vector<std::size_t>(nv), nv - m + 1},
                 {std::vector<std::size_t>(nv), nv - m + 1}};
  for (std::size_t v = 0; v < nv; ++v) {
    out.m1.klass[v] = v < m ? 0 : v - m + 1;
    out.m2.klass[v] = (v >= m && v < 2 * m) ? 0 : (v < m ? v + 1 : v - m + 1);
  }
  return out;
}

bool cf_loop(const CfPoints& p, VertexId a, VertexId b) {
  const std::size_t m = p.depots.size();
  return (a < m && b < m) || (a >= m && a < 2 * m && b >= m && b < 2 * m);
}

std::vector<Edge> cf_candidates(const CfPoints& p, const CfOptions& o) {
  const std::size_t m = p.depots.size(), nv = p.size();
  std::vector<Point> all(nv);
  for (VertexId v = 0; v < nv; ++v)
    all[v] = p.at(v);
  std::vector<std::pair<VertexId, VertexId>> pairs;
  for (const Edge& e : delaunay_edges(all))
    pairs.emplace_back(e.u, e.v);
  const auto near = nearest_neighbours(all, o.neighbours);
  for (VertexId v = 0; v < nv; ++v) {
    for (std::uint32_t w : near[v])
      pairs.emplace_back(v, w);
  }
  const PointGrid depots(p.depots), terminals(p.terminals);
  const std::size_t k = std::min(o.specials, m);
  for (VertexId v = 0; v < nv; ++v) {
    for (std::uint32_t d : depots.nearest(all[v], k))
      pairs.emplace_back(v, d);
    for (std::uint32_t t : terminals.nearest(all[v], k))
      pairs.emplace_back(v, m + t);
  }
  for (VertexId i = 0; i < m; ++i)
    pairs.emplace_back(i, m + i);  // some constrained forest always exists
  for (auto& [a, b] : pairs) {
    if (a > b) std::swap(a, b);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<Edge> out;
  out.reserve(pairs.size());
  for (const auto& [a, b] : pairs) {
    if (a != b && !cf_loop(p, a, b)) out.push_back(Edge{a, b, distance(all[a], all[b])});
  }
  return out;
}

// The certificate against every pair: W(ab) ≥ max w1 on ab's M1 path + max
// w2 on its M2 path. One depth-first pass per point in each forest gives
// the path maxima to every class. Returns the failing pairs (at most
// `limit`); `checked` counts the pairs examined.
std::vector<Edge> cf_violations(const CfPoints& p, const std::vector<Edge>& forest,
                                const std::vector<std::int64_t>& w1, double scale,
                                std::size_t limit, std::size_t& checked) {
  const CfMatroids mats = cf_matroids(p);
  const std::size_t nv = p.size();
  std::vector<std::size_t> ids(forest.size());
  std::iota(ids.begin(), ids.end(), std::size_t{0});
  GraphicForest f1, f2;
  f1.build(mats.m1, forest, ids);
  f2.build(mats.m2, forest, ids);
  std::vector<std::int64_t> w2(forest.size());
  for (std::size_t i = 0; i < forest.size(); ++i)
    w2[i] = cf_units(p.at(forest[i].u), p.at(forest[i].v), scale) - w1[i];
  constexpr std::int64_t kUnreached = std::numeric_limits<std::int64_t>::min();
  std::vector<std::int64_t> max1(mats.m1.classes), max2(mats.m2.classes);
  std::vector<std::size_t> stack;
  auto path_maxima = [&](const GraphicForest& f, std::size_t from,
                         const std::vector<std::int64_t>& w, std::vector<std::int64_t>& out) {
    std::fill(out.begin(), out.end(), kUnreached);
    out[from] = std::numeric_limits<std::int64_t>::min() / 2;  // the empty path
    stack.assign(1, from);
    while (!stack.empty()) {
      const std::size_t k = stack.back();
      stack.pop_back();
      const auto [lo, hi] = f.neighbours(k);
      for (auto it = lo; it != hi; ++it) {
        if (out[it->first] != kUnreached) continue;
        out[it->first] = std::max(out[k], w[it->second]);
        stack.push_back(it->first);
      }
    }
  };
  const std::size_t m = p.depots.size();
  std::vector<Point> at(nv);
  std::vector<std::size_t> k1(nv), k2(nv);
  for (VertexId v = 0; v < nv; ++v)
    at[v] = p.at(v), k1[v] = mats.m1.klass[v], k2[v] = mats.m2.klass[v];
  const double scale2 = scale * scale;
  std::vector<Edge> bad;
  for (VertexId a = 0; a < nv; ++a) {
    path_maxima(f1, k1[a], w1, max1);
    path_maxima(f2, k2[a], w2, max2);
    // Depot–depot and terminal–terminal pairs are loops in one matroid.
    const VertexId first = std::max<VertexId>(a + 1, a < m ? m : (a < 2 * m ? 2 * m : 0));
    checked += nv - first;
    for (VertexId b = first; b < nv; ++b) {
      const std::int64_t need = max1[k1[b]] + max2[k2[b]];
      if (need <= 0) continue;
      // W(ab) = round(|ab| · scale) ≥ need for sure when |ab|² · scale² ≥
      // (need + 1)²; otherwise compute it.
      const double d2 = squared_distance(at[a], at[b]);
      const double bound = static_cast<double>(need) + 1.0;
      if (d2 * scale2 >= bound * bound) continue;
      if (cf_units(at[a], at[b], scale) < need && bad.size() < limit) {
        bad.push_back(Edge{a, b, distance(at[a], at[b])});
      }
    }
  }
  return bad;
}

// Candidates are sorted by (u, v).
void cf_assign_terminals(const CfPoints& p, ConstrainedForest& f) {
  const std::size_t m = p.depots.size();
  std::vector<std::size_t> parent(p.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (const Edge& e : f.edges)
    parent[cf_find(parent, e.u)] = cf_find(parent, e.v);
  std::vector<std::size_t> terminal_at(p.size(), 0);
  for (std::size_t t = 0; t < m; ++t)
    terminal_at[cf_find(parent, m + t)] = t;
  f.terminal_of.clear();
  for (std::size_t d = 0; d < m; ++d)
    f.terminal_of.push_back(terminal_at[cf_find(parent, d)]);
}

bool cf_is_candidate(const std::vector<Edge>& cand, const Edge& e) {
  const auto it = std::lower_bound(cand.begin(), cand.end(), e, [](const Edge& a, const Edge& b) {
    return a.u != b.u ? a.u < b.u : a.v < b.v;
  });
  return it != cand.end() && it->u == e.u && it->v == e.v;
}

ConstrainedForest cf_forest_of(const CfPoints& p, const std::vector<Edge>& cand,
                               const CommonBasis& basis, double scale) {
  ConstrainedForest f;
  f.scale = scale;
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < cand.size(); ++i) {
    if (basis.in_set[i]) chosen.push_back(i);
  }
  std::sort(chosen.begin(), chosen.end(),
            [&](std::size_t x, std::size_t y) { return edge_less(cand[x], cand[y]); });
  for (std::size_t i : chosen) {
    f.edges.push_back(cand[i]);
    f.weight += cand[i].w;
    f.w1.push_back(-basis.potential[i]);  // w1 = −φ inside the set
  }
  f.units = basis.weight;
  cf_assign_terminals(p, f);
  return f;
}

}  // namespace uavroute::detail
