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
#include <bit>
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

using Mask = std::uint16_t;
constexpr std::size_t kMaxFresh = 16;

// Path maxima of `w` from class `from` over `f`, never entering class
// `block` (kNone: none), leaving out the new edges (fresh[id]: its bit, 0
// for the others): the maximum, the edge that attains it (kNone on an
// empty path) and which new edges the path holds, for the classes reached
// (stamped with `now`).
struct Maxima {
  std::vector<std::int64_t> value;
  std::vector<std::size_t> arg;
  std::vector<Mask> crossed;
  std::vector<std::uint32_t> stamp;
  std::vector<std::size_t> visited;  // the classes reached, in order
  std::uint32_t now = 0;
  explicit Maxima(std::size_t classes)
      : value(classes), arg(classes), crossed(classes), stamp(classes, 0) {}
  bool reached(std::size_t c) const { return stamp[c] == now; }
};

void maxima_beside(const GraphicForest& f, std::size_t from, std::size_t block,
                   const std::vector<std::int64_t>& w, const std::vector<Mask>& fresh, Maxima& out,
                   std::vector<std::size_t>& stack) {
  ++out.now;
  out.visited.assign(1, from);
  out.stamp[from] = out.now;
  out.value[from] = kEmpty;
  out.arg[from] = GraphicForest::kNone;
  out.crossed[from] = 0;
  stack.assign(1, from);
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    const auto [lo, hi] = f.neighbours(k);
    for (auto it = lo; it != hi; ++it) {
      const std::size_t c = it->first, id = it->second;
      if (c == block || out.stamp[c] == out.now) continue;
      const Mask bit = fresh[id];
      const bool higher = !bit && w[id] > out.value[k];
      out.stamp[c] = out.now;
      out.visited.push_back(c);
      out.value[c] = higher ? w[id] : out.value[k];
      out.arg[c] = higher ? id : out.arg[k];
      out.crossed[c] = static_cast<Mask>(out.crossed[k] | bit);
      stack.push_back(c);
    }
  }
}

// The path from class ca to class cb: within `local` (ca's side of class
// 0) when it reached cb, else through class 0, where the two root paths of
// `root` meet and share no edge.
struct PathMax {
  std::int64_t value;
  std::size_t arg;
  Mask crossed;
};
PathMax path_max(const Maxima& local, const Maxima& root, std::size_t ca, std::size_t cb) {
  if (local.reached(cb)) return {local.value[cb], local.arg[cb], local.crossed[cb]};
  const bool b_side = root.value[cb] > root.value[ca];
  return {b_side ? root.value[cb] : root.value[ca], b_side ? root.arg[cb] : root.arg[ca],
          static_cast<Mask>(root.crossed[ca] | root.crossed[cb])};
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
  std::int64_t matters(std::int64_t a1, std::int64_t a2, Mask x1, Mask x2,
                       const std::vector<std::int64_t>& wr) const {
    std::int64_t t = a1 + a2;
    for (Mask s1 = x1; s1; s1 = static_cast<Mask>(s1 & (s1 - 1))) {
      const auto i = static_cast<std::size_t>(std::countr_zero(s1));
      t = std::max(t, hi[i] + a2);
      for (Mask s2 = x2; s2; s2 = static_cast<Mask>(s2 & (s2 - 1))) {
        const auto j = static_cast<std::size_t>(std::countr_zero(s2));
        t = std::max(t, i == j ? wr[i] : diff[i * k + j] + wr[j]);
      }
    }
    for (Mask s2 = x2; s2; s2 = static_cast<Mask>(s2 & (s2 - 1))) {
      const auto j = static_cast<std::size_t>(std::countr_zero(s2));
      t = std::max(t, wr[j] + a1 - lo[j]);
    }
    return t;
  }
  // max(a1, α_i on the M1 path) + max(a2, W_j − α_j on the M2 path) ≤ w,
  // term by term. False when a term is violated whatever the splits.
  bool add(std::int64_t w, std::int64_t a1, std::int64_t a2, Mask x1, Mask x2,
           const std::vector<std::int64_t>& wr) {
    if (w < a1 + a2) return false;
    for (Mask s1 = x1; s1; s1 = static_cast<Mask>(s1 & (s1 - 1))) {
      const auto i = static_cast<std::size_t>(std::countr_zero(s1));
      hi[i] = std::min(hi[i], w - a2);
      for (Mask s2 = x2; s2; s2 = static_cast<Mask>(s2 & (s2 - 1))) {
        const auto j = static_cast<std::size_t>(std::countr_zero(s2));
        if (i == j) {
          if (w < wr[i]) return false;
        } else {
          diff[i * k + j] = std::min(diff[i * k + j], w - wr[j]);
        }
      }
    }
    for (Mask s2 = x2; s2; s2 = static_cast<Mask>(s2 & (s2 - 1))) {
      const auto j = static_cast<std::size_t>(std::countr_zero(s2));
      lo[j] = std::max(lo[j], a1 + wr[j] - w);
    }
    return true;
  }
  // A solution near `target` (Floyd–Warshall on the k splits and a zero
  // node): the largest one at or below each split's target clamped into
  // its range of solutions. False when the system has none (a negative
  // cycle).
  bool solve(const std::vector<std::int64_t>& target, std::vector<std::int64_t>& alpha) const {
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
    // Cap each split at its target clamped into [least, greatest] solution:
    // still solvable (the least solution meets every cap); its greatest
    // solution.
    for (std::size_t i = 0; i < k; ++i) {
      const std::int64_t least = -d[i * n + z], greatest = d[z * n + i];
      const std::int64_t cap = std::clamp<std::int64_t>(target[i], least, greatest);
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

CfLocalGeometry::CfLocalGeometry(const CfPoints& p) : mats(cf_matroids(p)) {
  const std::size_t nv = p.size();
  at.resize(nv);
  for (VertexId v = 0; v < nv; ++v)
    at[v] = p.at(v);
  by_x.resize(nv);
  std::iota(by_x.begin(), by_x.end(), VertexId{0});
  std::sort(by_x.begin(), by_x.end(), [&](VertexId u, VertexId v) { return at[u].x < at[v].x; });
  xs.resize(nv);
  for (std::size_t i = 0; i < nv; ++i)
    xs[i] = at[by_x[i]].x;
  // Classes other than 0 are single vertices in both matroids.
  of1.assign(mats.m1.classes, kNoVertex), of2.assign(mats.m2.classes, kNoVertex);
  for (VertexId v = 0; v < nv; ++v) {
    if (mats.m1.klass[v] != 0) of1[mats.m1.klass[v]] = v;
    if (mats.m2.klass[v] != 0) of2[mats.m2.klass[v]] = v;
  }
}

bool cf_split_new_edges(const CfPoints& p, const CfLocalGeometry& g,
                        const std::vector<Edge>& forest, std::vector<std::int64_t>& w1,
                        const std::vector<std::size_t>& fresh, double scale,
                        std::size_t max_sources, std::size_t& checked,
                        std::vector<std::size_t>* blame) {
  const CfMatroids& mats = g.mats;
  const std::vector<Point>& at = g.at;
  const std::vector<VertexId>&of1 = g.of1, &of2 = g.of2, &by_x = g.by_x;
  const std::vector<double>& xs = g.xs;
  const std::size_t nv = p.size(), m = p.depots.size(), k = fresh.size();
  if (forest.size() + m != nv || k == 0 || k > kMaxFresh) return false;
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
    w2[i] = cf_units(at[forest[i].u], at[forest[i].v], scale) - w1[i];
  std::vector<Mask> bit(forest.size(), 0);
  std::vector<char> source(nv, 0);
  for (std::size_t i = 0; i < k; ++i) {
    if (fresh[i] >= forest.size() || bit[fresh[i]]) return false;
    bit[fresh[i]] = static_cast<Mask>(1u << i);
    wr[i] = cf_units(p.at(forest[fresh[i]].u), p.at(forest[fresh[i]].v), scale);
    mark_below(f1, fresh[i], of1, source);
    mark_below(f2, fresh[i], of2, source);
  }
  if (static_cast<std::size_t>(std::count(source.begin(), source.end(), 1)) > max_sources) {
    return false;  // too wide to be local: the caller repairs in full
  }
  Splits splits(k);
  // Every class's path to class 0 once; each source's own side of class 0
  // by a search of its own (the trees there are the change's).
  Maxima root1(mats.m1.classes), root2(mats.m2.classes);
  Maxima max1(mats.m1.classes), max2(mats.m2.classes);
  std::vector<std::size_t> stack;
  maxima_beside(f1, 0, GraphicForest::kNone, w1, bit, root1, stack);
  maxima_beside(f2, 0, GraphicForest::kNone, w2, bit, root2, stack);
  const double scale2 = scale * scale;
  std::int64_t top1 = kEmpty, top2 = kEmpty;
  for (std::size_t c : root1.visited)
    top1 = std::max(top1, root1.value[c]);
  for (std::size_t c : root2.visited)
    top2 = std::max(top2, root2.value[c]);
  const auto all = static_cast<Mask>((1u << k) - 1);
  std::vector<VertexId> sources;
  for (VertexId v = 0; v < nv; ++v) {
    if (source[v]) sources.push_back(v);
  }
  std::vector<std::uint32_t> done(nv, 0);
  std::uint32_t tick = 0;
  for (VertexId a : sources) {
    const std::size_t k1 = mats.m1.klass[a], k2 = mats.m2.klass[a];
    maxima_beside(f1, k1, 0, w1, bit, max1, stack);
    maxima_beside(f2, k2, 0, w2, bit, max2, stack);
    ++tick;
    // False when the pair (a, b) fails whatever the splits.
    // No pair from a matters at or beyond this weight (every maximum is at
    // most top1, top2; every new edge possibly on either path).
    const double far = static_cast<double>(splits.matters(top1, top2, all, all, wr)) + 1.0;
    const double far2 = far * far;
    auto consider = [&](VertexId b) {
      if (done[b] == tick) return true;
      done[b] = tick;
      if (squared_distance(at[a], at[b]) * scale2 >= far2) return true;
      if (b == a || (source[b] && b < a) || cf_loop(p, a, b)) return true;
      const std::size_t c1 = mats.m1.klass[b], c2 = mats.m2.klass[b];
      const PathMax q1 = path_max(max1, root1, k1, c1), q2 = path_max(max2, root2, k2, c2);
      const Mask x1 = q1.crossed, x2 = q2.crossed;
      if (!x1 && !x2) return true;  // both paths avoid the new edges: certified as they were
      ++checked;
      const std::int64_t a1 = q1.value, a2 = q2.value;
      const std::int64_t t = splits.matters(a1, a2, x1, x2, wr);
      if (t <= 0) return true;
      const double bound = static_cast<double>(t) + 1.0;
      if (squared_distance(at[a], at[b]) * scale2 >= bound * bound) return true;
      const std::int64_t w = cf_units(at[a], at[b], scale);
      if (splits.add(w, a1, a2, x1, x2, wr)) return true;
      // The old splits beside the new edges are too heavy for this pair:
      // the edges that carry them may need new splits too.
      if (blame && w < a1 + a2) {
        for (std::size_t id : {q1.arg, q2.arg}) {
          if (id != GraphicForest::kNone) blame->push_back(id);
        }
      }
      return false;
    };
    // The points on a's side of class 0 in either tree, then the others:
    // their paths pass class 0 in both, with maxima at most top1 and top2
    // beyond a's own, so only those nearer than what that allows matter.
    for (std::size_t c : max1.visited) {
      if (c != 0 && !consider(of1[c])) return false;
    }
    for (std::size_t c : max2.visited) {
      if (c != 0 && !consider(of2[c])) return false;
    }
    // Below the new edges (the sources) paths may hold more of them.
    for (VertexId b : sources) {
      if (!consider(b)) return false;
    }
    // Elsewhere a path through class 0 holds only the new edges of a's own
    // path to it.
    const std::int64_t t =
        splits.matters(std::max(root1.value[k1], top1), std::max(root2.value[k2], top2),
                       root1.crossed[k1], root2.crossed[k2], wr);
    if (t <= 0) continue;
    const double reach = (static_cast<double>(t) + 1.0) / scale;
    const auto lo = std::lower_bound(xs.begin(), xs.end(), at[a].x - reach);
    const auto hi = std::upper_bound(xs.begin(), xs.end(), at[a].x + reach);
    for (auto it = lo; it != hi; ++it) {
      if (!consider(by_x[static_cast<std::size_t>(it - xs.begin())])) return false;
    }
  }
  std::vector<std::int64_t> alpha, target(k);
  for (std::size_t i = 0; i < k; ++i)
    target[i] = w1[fresh[i]];  // an edge that had a split keeps it where it can
  if (!splits.solve(target, alpha)) return false;
  for (std::size_t i = 0; i < k; ++i)
    w1[fresh[i]] = alpha[i];
  return true;
}

}  // namespace uavroute::detail
