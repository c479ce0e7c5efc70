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
#include "core/cf_local_walk.hpp"
#include "core/geometry.hpp"

namespace uavroute::detail {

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
    // Nearest the new edges' ends first: their short pairs bound the new
    // splits soonest, and every later source's distance bound is tighter
    // for it. A pair of two sources is checked at the first one taken.
    std::vector<std::pair<double, VertexId>> by_near;
    by_near.reserve(sources_.size());
    for (VertexId v : sources_) {
      double d2 = std::numeric_limits<double>::infinity();
      for (std::size_t f : fresh) {
        d2 = std::min({d2, squared_distance(g_.at[v], g_.at[forest_[f].u]),
                       squared_distance(g_.at[v], g_.at[forest_[f].v])});
      }
      by_near.emplace_back(d2, v);
    }
    std::sort(by_near.begin(), by_near.end());
    for (std::size_t i = 0; i < by_near.size(); ++i) {
      sources_[i] = by_near[i].second;
      source_[sources_[i]] = static_cast<std::uint32_t>(i + 1);
    }
    // The largest split beside the new edges on any root path: every edge
    // is some point's parent edge, and its tree's top holds it.
    for (std::size_t d = 0; d < m_; ++d) {
      top1_ = std::max(top1_, index_.top1[d]);
      top2_ = std::max(top2_, index_.top2[d]);
    }
    all_ = static_cast<Mask>((1u << fresh.size()) - 1);
    order_ = cf_preorder(trees_, index_, g_, m_, w1_, bit_);
    return order_.vert.size() == trees_.members.size();  // every changed tree laid out
  }

  const std::vector<VertexId>& sources() const { return sources_; }
  const CfLocalCounts& counts() const { return counts_; }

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
    Walker(order_, m_, counts_.pruned).walk(a, g_.at[a], scale2_, far2_, max1_, max2_);
    // Near enough, the points within that distance of a are fewer than its
    // sides: every pair that can matter is among them (pair() sees the
    // path of any point).
    // (A margin far above the rounding of the distances: a point that
    // pair() would not pass over lies in the box.)
    const double within = far / scale_ * (1.0 + 1e-9);
    const std::size_t sides = (max1_.everything ? p_.size() : max1_.visited.size()) +
                              (max2_.everything ? p_.size() : max2_.visited.size()) +
                              sources_.size();
    if (g_.count(g_.box(g_.at[a], within)) < sides) {
      ++counts_.by_grid;
      return g_.each_near(g_.at[a], within, [&](VertexId b) { return pair(b, checked, blame); });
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
    const double reach = (static_cast<double>(t) + 1.0) / scale_ * (1.0 + 1e-9);
    return g_.each_near(g_.at[a], reach, [&](VertexId b) { return pair(b, checked, blame); });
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
      if (!source_[v]) source_[v] = 1, sources_.push_back(v);  // ranked in prepare()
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
    if (b == a_ || (source_[b] && source_[b] < source_[a_]) || cf_loop(p_, a_, b)) return true;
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
  CfLocalCounts counts_;
  std::vector<std::uint32_t> source_;  // per vertex: 1 + its rank among the sources, 0 if none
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
                        bool* infeasible, CfLocalCounts* counts) {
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
  struct Report {  // the counts, however the check ends
    const LocalCheck& check;
    CfLocalCounts* out;
    ~Report() {
      if (out) *out = check.counts();
    }
  } report{check, counts};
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
