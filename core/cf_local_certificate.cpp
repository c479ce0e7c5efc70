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
#include <cmath>
#include <limits>
#include <numeric>

#include "core/cf_internal.hpp"
#include "core/cf_local_splits.hpp"
#include "core/geometry.hpp"
#include "core/graphic_forest.hpp"

namespace uavroute::detail {

namespace {

constexpr std::int64_t kEmpty = std::numeric_limits<std::int64_t>::min() / 8;  // the empty path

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

}  // namespace

CfLocalGeometry::CfLocalGeometry(const CfPoints& p) : mats(cf_matroids(p)) {
  const std::size_t nv = p.size();
  at.resize(nv);
  for (VertexId v = 0; v < nv; ++v)
    at[v] = p.at(v);
  // By x (ties by vertex): counted into nv buckets of equal width, then
  // each bucket sorted (O(N) for points of bounded density, the case of a
  // mission; O(N log N) when most points share a few buckets, e.g. a
  // survey line with one point far to its side).
  by_x.resize(nv);
  double lo = 0.0, hi = 0.0;
  for (VertexId v = 0; v < nv; ++v) {
    lo = v == 0 ? at[v].x : std::min(lo, at[v].x);
    hi = v == 0 ? at[v].x : std::max(hi, at[v].x);
  }
  double width = (hi - lo) / static_cast<double>(nv);
  if (!(width > 0.0) || !std::isfinite(width)) width = 1.0;  // one x, or a subnormal spread
  auto bucket = [&](VertexId v) {
    return std::min(nv - 1, static_cast<std::size_t>((at[v].x - lo) / width));
  };
  std::vector<std::size_t> start(nv + 1, 0);
  for (VertexId v = 0; v < nv; ++v)
    ++start[bucket(v) + 1];
  for (std::size_t b = 0; b < nv; ++b)
    start[b + 1] += start[b];
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (VertexId v = 0; v < nv; ++v)
    by_x[next[bucket(v)]++] = v;
  const auto by_x_then_vertex = [&](VertexId a, VertexId b) {
    return at[a].x < at[b].x || (at[a].x == at[b].x && a < b);
  };
  for (std::size_t b = 0; b < nv; ++b) {
    if (start[b + 1] - start[b] > 1) {
      std::sort(by_x.begin() + static_cast<std::ptrdiff_t>(start[b]),
                by_x.begin() + static_cast<std::ptrdiff_t>(start[b + 1]), by_x_then_vertex);
    }
  }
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

namespace {

// The check of one forest with its new edges: the trees indexed, the
// points below the new edges (the sources), every class's path to class 0,
// and the constraints the pairs put on the new splits.
class LocalCheck {
 public:
  LocalCheck(const CfPoints& p, const CfLocalGeometry& g, const std::vector<Edge>& forest,
             const std::vector<std::int64_t>& w1, double scale, std::size_t k)
      : p_(p),
        g_(g),
        forest_(forest),
        w1_(w1),
        scale_(scale),
        scale2_(scale * scale),
        splits_(k),
        wr_(k),
        root1_(g.mats.m1.classes),
        root2_(g.mats.m2.classes),
        max1_(g.mats.m1.classes),
        max2_(g.mats.m2.classes),
        done_(p.size(), 0) {}

  // False when the forest is no common basis or too many points lie below
  // the new edges.
  bool prepare(const std::vector<std::size_t>& fresh, std::size_t max_sources) {
    const CfMatroids& mats = g_.mats;
    std::vector<std::size_t> ids(forest_.size());
    std::iota(ids.begin(), ids.end(), std::size_t{0});
    f1_.build(mats.m1, forest_, ids);
    f2_.build(mats.m2, forest_, ids);
    for (std::size_t c = 0; c < mats.m1.classes; ++c) {
      if (!f1_.connected(c, 0) || !f2_.connected(c, 0)) return false;  // not a common basis
    }
    w2_.resize(forest_.size());
    for (std::size_t i = 0; i < forest_.size(); ++i)
      w2_[i] = cf_units(g_.at[forest_[i].u], g_.at[forest_[i].v], scale_) - w1_[i];
    bit_.assign(forest_.size(), 0);
    source_.assign(p_.size(), 0);
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      if (fresh[i] >= forest_.size() || bit_[fresh[i]]) return false;
      bit_[fresh[i]] = static_cast<Mask>(1u << i);
      wr_[i] = cf_units(g_.at[forest_[fresh[i]].u], g_.at[forest_[fresh[i]].v], scale_);
      mark_below(f1_, fresh[i], g_.of1, source_);
      mark_below(f2_, fresh[i], g_.of2, source_);
    }
    for (VertexId v = 0; v < p_.size(); ++v) {
      if (source_[v]) sources_.push_back(v);
    }
    if (sources_.size() > max_sources) return false;  // too wide to be local
    // Every class's path to class 0 once; each source's own side of class
    // 0 by a search of its own (the trees there are the change's).
    maxima_beside(f1_, 0, GraphicForest::kNone, w1_, bit_, root1_, stack_);
    maxima_beside(f2_, 0, GraphicForest::kNone, w2_, bit_, root2_, stack_);
    for (std::size_t c : root1_.visited)
      top1_ = std::max(top1_, root1_.value[c]);
    for (std::size_t c : root2_.visited)
      top2_ = std::max(top2_, root2_.value[c]);
    all_ = static_cast<Mask>((1u << fresh.size()) - 1);
    return true;
  }

  const std::vector<VertexId>& sources() const { return sources_; }

  // Every pair at source a that a new edge separates; false when one fails
  // whatever the splits (its old edges' maxima, if to blame, in `blame`).
  bool source(VertexId a, std::size_t& checked, std::vector<std::size_t>* blame) {
    const CfMatroids& mats = g_.mats;
    a_ = a, k1_ = mats.m1.klass[a], k2_ = mats.m2.klass[a];
    maxima_beside(f1_, k1_, 0, w1_, bit_, max1_, stack_);
    maxima_beside(f2_, k2_, 0, w2_, bit_, max2_, stack_);
    ++tick_;
    // No pair from a matters at or beyond this weight (every maximum is at
    // most top1, top2; every new edge possibly on either path).
    const double far = static_cast<double>(splits_.matters(top1_, top2_, all_, all_, wr_)) + 1.0;
    far2_ = far * far;
    // The points on a's side of class 0 in either tree, then the others:
    // their paths pass class 0 in both, with maxima at most top1 and top2
    // beyond a's own, so only those nearer than what that allows matter.
    for (std::size_t c : max1_.visited) {
      if (c != 0 && !pair(g_.of1[c], checked, blame)) return false;
    }
    for (std::size_t c : max2_.visited) {
      if (c != 0 && !pair(g_.of2[c], checked, blame)) return false;
    }
    // Below the new edges (the sources) paths may hold more of them.
    for (VertexId b : sources_) {
      if (!pair(b, checked, blame)) return false;
    }
    // Elsewhere a path through class 0 holds only the new edges of a's own
    // path to it.
    const std::int64_t t =
        splits_.matters(std::max(root1_.value[k1_], top1_), std::max(root2_.value[k2_], top2_),
                        root1_.crossed[k1_], root2_.crossed[k2_], wr_);
    if (t <= 0) return true;
    const double reach = (static_cast<double>(t) + 1.0) / scale_;
    const auto lo = std::lower_bound(g_.xs.begin(), g_.xs.end(), g_.at[a].x - reach);
    const auto hi = std::upper_bound(g_.xs.begin(), g_.xs.end(), g_.at[a].x + reach);
    for (auto it = lo; it != hi; ++it) {
      if (!pair(g_.by_x[static_cast<std::size_t>(it - g_.xs.begin())], checked, blame)) {
        return false;
      }
    }
    return true;
  }

  // The splits near `target` that every pair checked allows.
  bool solve(const std::vector<std::int64_t>& target, std::vector<std::int64_t>& alpha) const {
    return splits_.solve(target, alpha);
  }

 private:
  // The pair (a, b) of the current source; false when it fails whatever
  // the splits.
  bool pair(VertexId b, std::size_t& checked, std::vector<std::size_t>* blame) {
    if (done_[b] == tick_) return true;
    done_[b] = tick_;
    const Point pa = g_.at[a_], pb = g_.at[b];
    if (squared_distance(pa, pb) * scale2_ >= far2_) return true;
    if (b == a_ || (source_[b] && b < a_) || cf_loop(p_, a_, b)) return true;
    const PathMax q1 = path_max(max1_, root1_, k1_, g_.mats.m1.klass[b]);
    const PathMax q2 = path_max(max2_, root2_, k2_, g_.mats.m2.klass[b]);
    const Mask x1 = q1.crossed, x2 = q2.crossed;
    if (!x1 && !x2) return true;  // both paths avoid the new edges: certified as they were
    ++checked;
    const std::int64_t a1 = q1.value, a2 = q2.value;
    const std::int64_t t = splits_.matters(a1, a2, x1, x2, wr_);
    if (t <= 0) return true;
    const double bound = static_cast<double>(t) + 1.0;
    if (squared_distance(pa, pb) * scale2_ >= bound * bound) return true;
    const std::int64_t w = cf_units(pa, pb, scale_);
    if (splits_.add(w, a1, a2, x1, x2, wr_)) return true;
    // The old splits beside the new edges are too heavy for this pair: the
    // edges that carry them may need new splits too.
    if (blame && w < a1 + a2) {
      for (std::size_t id : {q1.arg, q2.arg}) {
        if (id != GraphicForest::kNone) blame->push_back(id);
      }
    }
    return false;
  }

  const CfPoints& p_;
  const CfLocalGeometry& g_;
  const std::vector<Edge>& forest_;
  const std::vector<std::int64_t>& w1_;
  const double scale_, scale2_;
  Splits splits_;
  std::vector<std::int64_t> w2_, wr_;
  GraphicForest f1_, f2_;
  std::vector<Mask> bit_;
  std::vector<char> source_;
  std::vector<VertexId> sources_;
  Maxima root1_, root2_, max1_, max2_;
  std::vector<std::size_t> stack_;
  std::int64_t top1_ = kEmpty, top2_ = kEmpty;
  Mask all_ = 0;
  std::vector<std::uint32_t> done_;
  std::uint32_t tick_ = 0;
  VertexId a_ = 0;
  std::size_t k1_ = 0, k2_ = 0;
  double far2_ = 0.0;
};

}  // namespace

bool cf_split_new_edges(const CfPoints& p, const CfLocalGeometry& g,
                        const std::vector<Edge>& forest, std::vector<std::int64_t>& w1,
                        const std::vector<std::size_t>& fresh, double scale,
                        std::size_t max_sources, std::size_t& checked,
                        std::vector<std::size_t>* blame) {
  const std::size_t k = fresh.size();
  if (forest.size() + p.depots.size() != p.size() || k == 0 || k > kMaxFresh) return false;
  LocalCheck check(p, g, forest, w1, scale, k);
  if (!check.prepare(fresh, max_sources)) return false;
  for (VertexId a : check.sources()) {
    if (!check.source(a, checked, blame)) return false;
  }
  std::vector<std::int64_t> alpha, target(k);
  for (std::size_t i = 0; i < k; ++i)
    target[i] = w1[fresh[i]];  // an edge that had a split keeps it where it can
  if (!check.solve(target, alpha)) return false;
  for (std::size_t i = 0; i < k; ++i)
    w1[fresh[i]] = alpha[i];
  return true;
}

}  // namespace uavroute::detail
