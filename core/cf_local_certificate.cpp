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
#include "core/cf_local_trees.hpp"
#include "core/geometry.hpp"

namespace uavroute::detail {

CfLocalGeometry::CfLocalGeometry(const CfPoints& p) {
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
  // The grid, by a counting sort of the cells in row order (a row's cells
  // are consecutive, so a box's row is one range).
  if (nv == 0) return;
  double ylo = at[0].y, yhi = at[0].y;
  for (VertexId v = 0; v < nv; ++v)
    ylo = std::min(ylo, at[v].y), yhi = std::max(yhi, at[v].y);
  side =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(nv) / 2.0)));
  x0 = lo, y0 = ylo;
  cell = std::max(hi - lo, yhi - ylo) / static_cast<double>(side);
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;
  std::vector<std::size_t> of(nv);
  cell_start.assign(side * side + 1, 0);
  for (VertexId v = 0; v < nv; ++v) {
    const Box b = box(at[v], 0.0);
    of[v] = b.j0 * side + b.i0;
    ++cell_start[of[v] + 1];
  }
  for (std::size_t c = 0; c < side * side; ++c)
    cell_start[c + 1] += cell_start[c];
  std::vector<std::size_t> put(cell_start.begin(), cell_start.end() - 1);
  by_cell.resize(nv);
  for (VertexId v = 0; v < nv; ++v)
    by_cell[put[of[v]]++] = v;
}

namespace {

constexpr std::size_t kMaxFresh = 24;
static_assert(kMaxFresh < 8 * sizeof(Mask), "a set of new edges is one bit each of a Mask");

// The maximum of a path's splits beside the new edges, the edge attaining
// it (an id of the forest, or the child vertex of a parent edge in the
// index: resolved only when blamed) and the new edges it holds.
struct PathMax {
  std::int64_t value;
  std::size_t arg;  // kNoId: see child
  VertexId child;   // kNoVertex: an empty path
  Mask crossed;
};

// The changed trees in preorder from their depots (M1's rooting; each
// subtree a range of positions), with what a walk reads per position: the
// point, its parent's position, the end of its subtree, its parent edge
// (id, bit, split in M1 and in M2) and its subtree's bounding box.
struct Box {
  double x0, x1, y0, y1;
  // The squared distance from c to the box: at most that to any point in
  // it, in floating point too (each step is monotone).
  double squared_distance(Point c) const {
    const double dx = std::max(std::max(x0 - c.x, c.x - x1), 0.0);
    const double dy = std::max(std::max(y0 - c.y, c.y - y1), 0.0);
    return dx * dx + dy * dy;
  }
};

struct Preorder {
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  std::vector<VertexId> vert;
  std::vector<std::uint32_t> parent, end;
  std::vector<std::size_t> edge;
  std::vector<Mask> bit;
  std::vector<std::int64_t> s1, s2;
  std::vector<Box> box;
  std::vector<std::uint32_t> pos;  // per vertex (kNone outside the changed trees)
};

Preorder preorder(const CfTrees& trees, const CfLocalIndex& index, const CfLocalGeometry& g,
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

// Path maxima from point `from` over the changed trees in one matroid,
// never entering one of its roots (a depot for M1, a terminal for M2): the
// points of from's side of class 0, by position, stamped with `now`.
struct Local {
  std::vector<std::int64_t> value;
  std::vector<std::size_t> arg;
  std::vector<Mask> crossed;
  std::vector<std::uint32_t> stamp;
  std::vector<VertexId> visited;
  std::uint32_t now = 0;
  bool everything = false;  // `from` is a root: its side is the whole forest
  explicit Local(std::size_t nv) : value(nv), arg(nv), crossed(nv), stamp(nv, 0) {}
  bool at(std::uint32_t i) const { return i != Preorder::kNone && stamp[i] == now; }
  // Position i reached from position q over an edge (id, bit, split s).
  void step(std::uint32_t i, std::uint32_t q, std::size_t id, Mask bit, std::int64_t s,
            VertexId v) {
    const bool higher = !bit && s > value[q];
    stamp[i] = now;
    visited.push_back(v);
    value[i] = higher ? s : value[q];
    arg[i] = higher ? id : arg[q];
    crossed[i] = static_cast<Mask>(crossed[q] | bit);
  }
};

// Both sides of `from` in one walk of its tree (m1: M1's, never entering a
// depot; m2: M2's, never entering a terminal): up from `from` to its
// depot, and from each point on the way down into its other subtrees, in
// preorder. A subtree whose box lies at or beyond `reach2` (squared, in
// squared units, scaled by scale2) of `near` is passed over: it holds no
// point that matters. Past a terminal a subtree is on M1's side alone.
class Walker {
 public:
  Walker(const Preorder& o, std::size_t m) : o_(o), m_(m) {}
  void walk(VertexId from, Point near, double scale2, double reach2, Local& m1, Local& m2) {
    near_ = near, scale2_ = scale2, reach2_ = reach2;
    ++m1.now, ++m2.now;
    m1.everything = from < m_, m2.everything = terminal(from);
    m1.visited.assign(1, from), m2.visited.assign(1, from);
    const std::uint32_t a = o_.pos[from];
    for (Local* l : {&m1, &m2}) {
      if (l->everything) continue;
      l->stamp[a] = l->now;
      l->value[a] = kCfEmptyPath, l->arg[a] = kNoId, l->crossed[a] = 0;
    }
    down(a + 1, o_.end[a], m1, m2);
    for (std::uint32_t c = a; o_.parent[c] != Preorder::kNone;) {
      const std::uint32_t p = o_.parent[c];
      const VertexId v = o_.vert[p];
      const bool in1 = m1.at(c) && v >= m_, in2 = m2.at(c) && !terminal(v);
      if (!in1 && !in2) break;
      if (in1) m1.step(p, c, o_.edge[c], o_.bit[c], o_.s1[c], v);
      if (in2) m2.step(p, c, o_.edge[c], o_.bit[c], o_.s2[c], v);
      down(p + 1, c, m1, m2);
      down(o_.end[c], o_.end[p], m1, m2);
      c = p;
    }
  }

 private:
  bool terminal(VertexId v) const { return v >= m_ && v < 2 * m_; }
  // Positions [lo, hi): whole subtrees below points already reached.
  void down(std::uint32_t lo, std::uint32_t hi, Local& m1, Local& m2) const {
    for (std::uint32_t i = lo; i < hi;) {
      const std::uint32_t q = o_.parent[i];
      const VertexId v = o_.vert[i];
      const bool in1 = m1.at(q), in2 = m2.at(q) && !terminal(v);
      if ((!in1 && !in2) || o_.box[i].squared_distance(near_) * scale2_ >= reach2_) {
        i = o_.end[i];
        continue;
      }
      if (in1) m1.step(i, q, o_.edge[i], o_.bit[i], o_.s1[i], v);
      if (in2) m2.step(i, q, o_.edge[i], o_.bit[i], o_.s2[i], v);
      ++i;
    }
  }

  const Preorder& o_;
  const std::size_t m_;
  Point near_{};
  double scale2_ = 1.0, reach2_ = 0.0;
};

// The check of one forest with its new edges: the changed trees indexed
// (the others as kept), the points below the new edges (the sources), and
// the constraints the pairs put on the new splits.
class LocalCheck {
 public:
  LocalCheck(const CfPoints& p, const CfLocalGeometry& g, const std::vector<Edge>& forest,
             const std::vector<std::int64_t>& w1, const std::vector<Mask>& bits, double scale,
             std::size_t k, const CfLocalIndex& index, const CfTrees& trees)
      : p_(p),
        g_(g),
        forest_(forest),
        w1_(w1),
        bit_(bits),
        index_(index),
        trees_(trees),
        m_(p.depots.size()),
        scale_(scale),
        scale2_(scale * scale),
        splits_(k),
        wr_(k),
        max1_(p.size()),
        max2_(p.size()),
        source_(p.size(), 0),
        done_(p.size(), 0) {}

  // False when a new edge is not where the index says or too many points
  // lie below the new edges.
  bool prepare(const std::vector<std::size_t>& fresh, std::size_t max_sources) {
    for (std::size_t i = 0; i < fresh.size(); ++i) {
      const Edge& e = forest_[fresh[i]];
      wr_[i] = trees_.units[fresh[i]];
      if (!below(e, fresh[i], false) || !below(e, fresh[i], true)) return false;
      if (sources_.size() > max_sources) return false;  // too wide to be local
    }
    std::sort(sources_.begin(), sources_.end());
    // The largest split beside the new edges on any root path: every edge
    // is some point's parent edge, and its tree's top holds it.
    for (std::size_t d = 0; d < m_; ++d) {
      top1_ = std::max(top1_, index_.top1[d]);
      top2_ = std::max(top2_, index_.top2[d]);
    }
    all_ = static_cast<Mask>((1u << fresh.size()) - 1);
    order_ = preorder(trees_, index_, g_, m_, w1_, bit_);
    return true;
  }

  const std::vector<VertexId>& sources() const { return sources_; }

  // Every pair at source a that a new edge separates; false when one fails
  // whatever the splits (its old edges' maxima, if to blame, in `blame`).
  bool source(VertexId a, std::size_t& checked, std::vector<std::size_t>* blame) {
    a_ = a;
    ++tick_;
    // No pair from a matters at or beyond this weight (every maximum is at
    // most top1, top2; every new edge possibly on either path).
    const double far = static_cast<double>(splits_.matters(top1_, top2_, all_, all_, wr_)) + 1.0;
    far2_ = far * far;
    // The walks skip the subtrees beyond that: pair() passes over their
    // points before asking whether they were reached.
    Walker(order_, m_).walk(a, g_.at[a], scale2_, far2_, max1_, max2_);
    // Near enough, the points within that distance of a are fewer than its
    // sides: every pair that can matter is among them (pair() sees the
    // path of any point).
    // (A margin far above the rounding of the distances: a point that
    // pair() would not pass over lies in the box.)
    const CfLocalGeometry::Box near = g_.box(g_.at[a], far / scale_ * (1.0 + 1e-9));
    const std::size_t sides = (max1_.everything ? p_.size() : max1_.visited.size()) +
                              (max2_.everything ? p_.size() : max2_.visited.size()) +
                              sources_.size();
    if (near.cells() * p_.size() < sides * g_.side * g_.side) {
      return g_.each_in(near, [&](VertexId b) { return pair(b, checked, blame); });
    }
    // The points on a's side of class 0 in either tree (every point when a
    // is that class), then the others: their paths pass class 0 in both,
    // with maxima at most top1 and top2 beyond a's own, so only those
    // nearer than what that allows matter.
    for (int second = 0; second < 2; ++second) {
      const Local& l = second ? max2_ : max1_;
      if (l.everything) {
        for (VertexId b = 0; b < p_.size(); ++b) {
          if (!is_root(b, second) && !pair(b, checked, blame)) return false;
        }
      } else {
        for (VertexId b : l.visited) {
          if (!pair(b, checked, blame)) return false;
        }
      }
    }
    // Below the new edges (the sources) paths may hold more of them.
    for (VertexId b : sources_) {
      if (!pair(b, checked, blame)) return false;
    }
    // Elsewhere a path through class 0 holds only the new edges of a's own
    // path to it.
    const std::int64_t t =
        splits_.matters(std::max(index_.max1[a], top1_), std::max(index_.max2[a], top2_),
                        trees_.cross1[a], trees_.cross2[a], wr_);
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

  // The splits near `target` that every pair checked allows. When there
  // are none, the old edges carrying the maxima that set the bounds on the
  // contradiction go to `blame` (freed, their splits may give way).
  bool solve(const std::vector<std::int64_t>& target, std::vector<std::int64_t>& alpha,
             std::vector<std::size_t>* blame) const {
    std::vector<std::uint32_t> tags;
    if (splits_.solve(target, alpha, blame ? &tags : nullptr)) return true;
    for (std::uint32_t t : tags) {
      const std::size_t id = edge_of(carriers_[t].first, carriers_[t].second);
      if (id != kNoId) blame->push_back(id);
    }
    return false;
  }

 private:
  bool is_root(VertexId v, int second) const { return second ? v >= m_ && v < 2 * m_ : v < m_; }

  // The points below new edge e (id) in M1 (second: M2) become sources:
  // its child end's subtree in the index. False when e is no parent edge.
  bool below(const Edge& e, std::size_t id, bool second) {
    const auto& pe = second ? trees_.pe2 : trees_.pe1;
    const auto& up = second ? index_.up2 : index_.up1;
    const VertexId c = pe[e.u] == id ? e.u : e.v;
    if (pe[c] != id) return false;
    std::vector<VertexId> stack{c};
    while (!stack.empty()) {
      const VertexId v = stack.back();
      stack.pop_back();
      if (!source_[v]) source_[v] = 1, sources_.push_back(v);
      const auto [lo, hi] = trees_.around(v);
      for (auto it = lo; it != hi; ++it) {
        if (up[it->first] == v) stack.push_back(it->first);
      }
    }
    return true;
  }

  // Point v's path to class 0 in M1 (second: M2), from the index.
  PathMax root(VertexId v, bool second) const {
    const VertexId child = second ? index_.arg2[v] : index_.arg1[v];
    return {second ? index_.max2[v] : index_.max1[v], kNoId, child,
            second ? trees_.cross2[v] : trees_.cross1[v]};
  }

  // The path from a to b: within a's side of class 0 when it reached b,
  // else through class 0, where the two root paths meet and share no edge.
  PathMax path(VertexId b, bool second) const {
    const Local& l = second ? max2_ : max1_;
    if (l.everything) return root(b, second);
    if (const std::uint32_t i = order_.pos[b]; l.at(i)) {
      return {l.value[i], l.arg[i], kNoVertex, l.crossed[i]};
    }
    const PathMax ra = root(a_, second), rb = root(b, second);
    PathMax out = rb.value > ra.value ? rb : ra;
    out.crossed = static_cast<Mask>(ra.crossed | rb.crossed);
    return out;
  }

  // The forest edge a PathMax names (kNoId: an empty path).
  std::size_t edge_of(const PathMax& q, bool second) const {
    if (q.arg != kNoId || q.child == kNoVertex) return q.arg;
    const auto& pe = second ? trees_.pe2 : trees_.pe1;
    if (trees_.member[q.child]) return pe[q.child];
    // An unchanged tree's edge: found by its ends (only when blamed).
    const VertexId up = second ? index_.up2[q.child] : index_.up1[q.child];
    for (std::size_t i = 0; i < forest_.size(); ++i) {
      const Edge& e = forest_[i];
      if ((e.u == q.child && e.v == up) || (e.v == q.child && e.u == up)) return i;
    }
    return kNoId;
  }

  // The pair (a, b) of the current source; false when it fails whatever
  // the splits.
  bool pair(VertexId b, std::size_t& checked, std::vector<std::size_t>* blame) {
    if (done_[b] == tick_) return true;
    done_[b] = tick_;
    const Point pa = g_.at[a_], pb = g_.at[b];
    if (squared_distance(pa, pb) * scale2_ >= far2_) return true;
    if (b == a_ || (source_[b] && b < a_) || cf_loop(p_, a_, b)) return true;
    const PathMax q1 = path(b, false), q2 = path(b, true);
    const Mask x1 = q1.crossed, x2 = q2.crossed;
    if (!x1 && !x2) return true;  // both paths avoid the new edges: certified as they were
    ++checked;
    const std::int64_t a1 = q1.value, a2 = q2.value;
    const std::int64_t t = splits_.matters(a1, a2, x1, x2, wr_);
    if (t <= 0) return true;
    const double bound = static_cast<double>(t) + 1.0;
    if (squared_distance(pa, pb) * scale2_ >= bound * bound) return true;
    const std::int64_t w = cf_units(pa, pb, scale_);
    // The carriers of a1 and a2, by tag, in case a bound they set is blamed.
    // (kept only where a bound took them: one pair in many).
    const auto tag = static_cast<std::uint32_t>(carriers_.size());
    carriers_.emplace_back(q1, false), carriers_.emplace_back(q2, true);
    bool tagged = false;
    if (splits_.add(w, a1, a2, x1, x2, wr_, tag, tag + 1, &tagged)) {
      if (!tagged) carriers_.resize(tag);
      return true;
    }
    // The old splits beside the new edges are too heavy for this pair: the
    // edges that carry them may need new splits too.
    if (blame && w < a1 + a2) {
      for (std::size_t id : {edge_of(q1, false), edge_of(q2, true)}) {
        if (id != kNoId) blame->push_back(id);
      }
    }
    return false;
  }

  const CfPoints& p_;
  const CfLocalGeometry& g_;
  const std::vector<Edge>& forest_;
  const std::vector<std::int64_t>& w1_;
  const std::vector<Mask>& bit_;
  const CfLocalIndex& index_;
  const CfTrees& trees_;
  const std::size_t m_;
  const double scale_, scale2_;
  Splits splits_;
  std::vector<std::pair<PathMax, bool>> carriers_;  // by tag: a path's maximum, in M2
  std::vector<std::int64_t> wr_;
  Local max1_, max2_;
  Preorder order_;  // the changed trees
  std::vector<char> source_;
  std::vector<VertexId> sources_;
  std::int64_t top1_ = kCfEmptyPath, top2_ = kCfEmptyPath;
  Mask all_ = 0;
  std::vector<std::uint32_t> done_;
  std::uint32_t tick_ = 0;
  VertexId a_ = 0;
  double far2_ = 0.0;
};

}  // namespace

bool cf_split_new_edges(const CfPoints& p, const CfLocalGeometry& g,
                        const std::vector<Edge>& forest, std::vector<std::int64_t>& w1,
                        const std::vector<std::size_t>& fresh, double scale,
                        std::size_t max_sources, std::size_t& checked, CfLocalIndex& index,
                        std::uint32_t changed_tree, std::vector<std::size_t>* blame,
                        bool* infeasible) {
  const std::size_t k = fresh.size(), m = p.depots.size();
  if (forest.size() + m != p.size() || k == 0 || k > kMaxFresh) return false;
  // The trees to index again: those of the new edges' ends (and the one
  // the change took a point from); the others are as the index keeps them.
  const bool all = !index.valid || index.tree.size() != p.size();
  std::vector<char> in_tree(m, 0);
  std::vector<Mask> bits(forest.size(), 0);
  if (changed_tree < m) in_tree[changed_tree] = 1;
  for (std::size_t i = 0; i < k; ++i) {
    if (fresh[i] >= forest.size() || bits[fresh[i]]) return false;
    bits[fresh[i]] = static_cast<Mask>(1u << i);
    for (VertexId v : {forest[fresh[i]].u, forest[fresh[i]].v}) {
      if (!all && index.tree[v] < m) in_tree[index.tree[v]] = 1;
    }
  }
  CfTrees trees;
  if (!cf_index_trees(p, forest, w1, bits, scale, in_tree, all, index, trees)) return false;
  LocalCheck check(p, g, forest, w1, bits, scale, k, index, trees);
  if (!check.prepare(fresh, max_sources)) return false;
  for (VertexId a : check.sources()) {
    if (!check.source(a, checked, blame)) return false;
  }
  std::vector<std::int64_t> alpha, target(k);
  for (std::size_t i = 0; i < k; ++i)
    target[i] = w1[fresh[i]];  // an edge that had a split keeps it where it can
  if (!check.solve(target, alpha, blame)) {
    if (infeasible) *infeasible = true;
    return false;
  }
  for (std::size_t i = 0; i < k; ++i)
    w1[fresh[i]] = alpha[i];
  // The changed trees indexed again with their new splits: the index of
  // this forest (the caller records the forest's sums).
  return cf_index_trees(p, forest, w1, {}, scale, in_tree, all, index, trees);
}

}  // namespace uavroute::detail
