// The splits of a few new forest edges, proven against every pair of
// points the edges can affect (docs/incremental.md, "The local
// certificate").
//
// The forest F' differs from a certified forest F by new edges R added
// (and possibly some removed), every other edge keeping its split. A pair
// whose tree paths in F' (in both matroids) avoid R has those same paths
// in F — a tree has one path between two vertices, and F' − R ⊆ F — with
// the same splits on them, so F's certificate still holds for it. Only
// the pairs some r ∈ R separates in one of the two trees remain: a vertex
// below r in the M1 tree or in the M2 tree against every other vertex.
// For such a pair with path maxima A1, A2 beside R, the constraint
//   max(A1, α_i for i on its M1 path) + max(A2, W_j − α_j for j on its M2 path) ≤ W(ab)
// is, term by term, a bound on one α or on a difference α_i − α_j (or a
// fixed inequality); the system of them is solved exactly on the k + 1
// nodes of its constraint graph.
#include <algorithm>
#include <limits>
#include <numeric>

#include "core/cf_internal.hpp"
#include "core/geometry.hpp"
#include "core/graphic_forest.hpp"

namespace uavroute::detail {

namespace {

constexpr std::int64_t kEmpty = std::numeric_limits<std::int64_t>::min() / 8;  // the empty path
constexpr std::int64_t kUnreached = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kFar = std::int64_t{1} << 61;  // beyond any weight or split

// Path maxima of `w` from class `from` to every class of `f`, leaving out
// the new edges (fresh[id]: its bit, 0 for the others), and which of them
// each path holds.
void maxima_beside(const GraphicForest& f, std::size_t from, const std::vector<std::int64_t>& w,
                   const std::vector<std::uint8_t>& fresh, std::vector<std::int64_t>& out,
                   std::vector<std::uint8_t>& crossed, std::vector<std::size_t>& stack) {
  std::fill(out.begin(), out.end(), kUnreached);
  out[from] = kEmpty;
  crossed[from] = 0;
  stack.assign(1, from);
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    const auto [lo, hi] = f.neighbours(k);
    for (auto it = lo; it != hi; ++it) {
      if (out[it->first] != kUnreached) continue;
      const std::uint8_t bit = fresh[it->second];
      out[it->first] = bit ? out[k] : std::max(out[k], w[it->second]);
      crossed[it->first] = static_cast<std::uint8_t>(crossed[k] | bit);
      stack.push_back(it->first);
    }
  }
}

// The vertices below forest edge `id` in `f` (the side without its root).
void mark_below(const GraphicForest& f, std::size_t id, const std::vector<VertexId>& vertex_of,
                std::vector<char>& mark) {
  const std::size_t c = f.child_of(id);
  for (std::size_t t = f.tin(c); t < f.tout(c); ++t) {
    const VertexId v = vertex_of[f.order()[t]];
    if (v != kNoVertex) mark[v] = 1;
  }
}

// The constraints on the new edges' splits α_i: lo_i ≤ α_i ≤ hi_i and
// α_i − α_j ≤ diff_ij (from a pair whose M1 path holds i and M2 path j).
struct Splits {
  std::size_t k;
  std::vector<std::int64_t> lo, hi, diff;  // diff: k × k
  explicit Splits(std::size_t n) : k(n), lo(n, -kFar), hi(n, kFar), diff(n * n, kFar) {}
  // The weight below which a pair with these maxima and crossings bounds
  // some split further (or fails); at or above it, it does not.
  std::int64_t matters(std::int64_t a1, std::int64_t a2, std::uint8_t x1, std::uint8_t x2,
                       const std::vector<std::int64_t>& wr) const {
    std::int64_t t = a1 + a2;
    for (std::size_t i = 0; i < k; ++i) {
      if (x1 >> i & 1) t = std::max(t, hi[i] + a2);
      if (x2 >> i & 1) t = std::max(t, wr[i] + a1 - lo[i]);
      for (std::size_t j = 0; j < k; ++j) {
        if ((x1 >> i & 1) && (x2 >> j & 1))
          t = std::max(t, i == j ? wr[i] : diff[i * k + j] + wr[j]);
      }
    }
    return t;
  }
  // max(a1, α_i on the M1 path) + max(a2, W_j − α_j on the M2 path) ≤ w,
  // term by term. False when a term is violated whatever the splits.
  bool add(std::int64_t w, std::int64_t a1, std::int64_t a2, std::uint8_t x1, std::uint8_t x2,
           const std::vector<std::int64_t>& wr) {
    if (w < a1 + a2) return false;
    for (std::size_t i = 0; i < k; ++i) {
      if (x1 >> i & 1) hi[i] = std::min(hi[i], w - a2);
      if (x2 >> i & 1) lo[i] = std::max(lo[i], a1 + wr[i] - w);
      for (std::size_t j = 0; j < k; ++j) {
        if (!((x1 >> i & 1) && (x2 >> j & 1))) continue;
        if (i == j) {
          if (w < wr[i]) return false;
        } else {
          diff[i * k + j] = std::min(diff[i * k + j], w - wr[j]);
        }
      }
    }
    return true;
  }
  // A solution near 0 (Floyd–Warshall on the k splits and a zero node):
  // the largest one at or below each split's clamp of 0 into its range of
  // solutions. False when the system has none (a negative cycle).
  bool solve(std::vector<std::int64_t>& alpha) const {
    const std::size_t n = k + 1, z = k;  // d[a][b]: α_b − α_a ≤ d[a][b]
    std::vector<std::int64_t> d(n * n, kFar);
    for (std::size_t i = 0; i < n; ++i)
      d[i * n + i] = 0;
    for (std::size_t i = 0; i < k; ++i) {
      d[z * n + i] = std::min(d[z * n + i], hi[i]);   // α_i − 0 ≤ hi
      d[i * n + z] = std::min(d[i * n + z], -lo[i]);  // 0 − α_i ≤ −lo
      for (std::size_t j = 0; j < k; ++j) {
        if (i != j) d[j * n + i] = std::min(d[j * n + i], diff[i * k + j]);  // α_i − α_j
      }
    }
    auto close = [&] {
      for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t a = 0; a < n; ++a) {
          for (std::size_t b = 0; b < n; ++b) {
            if (d[a * n + c] < kFar && d[c * n + b] < kFar)
              d[a * n + b] = std::min(d[a * n + b], d[a * n + c] + d[c * n + b]);
          }
        }
      }
      for (std::size_t a = 0; a < n; ++a) {
        if (d[a * n + a] < 0) return false;
      }
      return true;
    };
    if (!close()) return false;
    // Cap each split at 0 clamped into [least, greatest] solution: still
    // solvable (the least solution meets every cap); its greatest solution.
    for (std::size_t i = 0; i < k; ++i) {
      const std::int64_t least = -d[i * n + z], greatest = d[z * n + i];
      const std::int64_t cap = std::clamp<std::int64_t>(0, least, greatest);
      d[z * n + i] = std::min(d[z * n + i], cap);
    }
    if (!close()) return false;
    alpha.resize(k);
    for (std::size_t i = 0; i < k; ++i)
      alpha[i] = d[z * n + i];
    return true;
  }
};

}  // namespace

bool cf_split_new_edges(const CfPoints& p, const std::vector<Edge>& forest,
                        std::vector<std::int64_t>& w1, const std::vector<std::size_t>& fresh,
                        double scale, std::size_t max_sources, std::size_t& checked) {
  const CfMatroids mats = cf_matroids(p);
  const std::size_t nv = p.size(), m = p.depots.size(), k = fresh.size();
  if (forest.size() + m != nv || k == 0 || k > 8) return false;
  std::vector<std::size_t> ids(forest.size());
  std::iota(ids.begin(), ids.end(), std::size_t{0});
  GraphicForest f1, f2;
  f1.build(mats.m1, forest, ids);
  f2.build(mats.m2, forest, ids);
  for (std::size_t c = 0; c < mats.m1.classes; ++c) {
    if (!f1.connected(c, 0) || !f2.connected(c, 0)) return false;  // not a common basis
  }
  std::vector<std::int64_t> w2(forest.size()), wr(k);
  for (std::size_t i = 0; i < forest.size(); ++i)
    w2[i] = cf_units(p.at(forest[i].u), p.at(forest[i].v), scale) - w1[i];
  // Classes other than 0 are single vertices in both matroids.
  std::vector<VertexId> of1(mats.m1.classes, kNoVertex), of2(mats.m2.classes, kNoVertex);
  for (VertexId v = 0; v < nv; ++v) {
    if (mats.m1.klass[v] != 0) of1[mats.m1.klass[v]] = v;
    if (mats.m2.klass[v] != 0) of2[mats.m2.klass[v]] = v;
  }
  std::vector<std::uint8_t> bit(forest.size(), 0);
  std::vector<char> source(nv, 0);
  for (std::size_t i = 0; i < k; ++i) {
    if (fresh[i] >= forest.size() || bit[fresh[i]]) return false;
    bit[fresh[i]] = static_cast<std::uint8_t>(1u << i);
    wr[i] = cf_units(p.at(forest[fresh[i]].u), p.at(forest[fresh[i]].v), scale);
    mark_below(f1, fresh[i], of1, source);
    mark_below(f2, fresh[i], of2, source);
  }
  if (static_cast<std::size_t>(std::count(source.begin(), source.end(), 1)) > max_sources) {
    return false;  // too wide to be local: the caller repairs in full
  }
  Splits splits(k);
  std::vector<std::int64_t> max1(mats.m1.classes), max2(mats.m2.classes);
  std::vector<std::uint8_t> cross1(mats.m1.classes), cross2(mats.m2.classes);
  std::vector<std::size_t> stack;
  std::vector<Point> at(nv);
  for (VertexId v = 0; v < nv; ++v)
    at[v] = p.at(v);
  const double scale2 = scale * scale;
  for (VertexId a = 0; a < nv; ++a) {
    if (!source[a]) continue;
    maxima_beside(f1, mats.m1.klass[a], w1, bit, max1, cross1, stack);
    maxima_beside(f2, mats.m2.klass[a], w2, bit, max2, cross2, stack);
    for (VertexId b = 0; b < nv; ++b) {
      if (b == a || (source[b] && b < a) || cf_loop(p, a, b)) continue;
      const std::uint8_t x1 = cross1[mats.m1.klass[b]], x2 = cross2[mats.m2.klass[b]];
      if (!x1 && !x2) continue;  // both paths avoid the new edges: certified as they were
      ++checked;
      const std::int64_t a1 = max1[mats.m1.klass[b]], a2 = max2[mats.m2.klass[b]];
      const std::int64_t t = splits.matters(a1, a2, x1, x2, wr);
      if (t <= 0) continue;
      const double bound = static_cast<double>(t) + 1.0;
      if (squared_distance(at[a], at[b]) * scale2 >= bound * bound) continue;
      if (!splits.add(cf_units(at[a], at[b], scale), a1, a2, x1, x2, wr)) return false;
    }
  }
  std::vector<std::int64_t> alpha;
  if (!splits.solve(alpha)) return false;
  for (std::size_t i = 0; i < k; ++i)
    w1[fresh[i]] = alpha[i];
  return true;
}

}  // namespace uavroute::detail
