// Internal to core/cf_local_certificate.cpp: the changed trees of a local
// step in preorder and the walk that reads every point's path maxima from
// one source in both matroids (docs/incremental.md, "The local
// certificate"). Not a public API.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/cf_internal.hpp"
#include "core/cf_local_splits.hpp"
#include "core/cf_local_trees.hpp"

namespace uavroute::detail {

// An axis-aligned box of points.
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

// The changed trees in preorder from their depots (M1's rooting; each
// subtree a range of positions), with what a walk reads per position: the
// point, its parent's position, the end of its subtree, its parent edge
// (id, bit, split in M1 and in M2) and its subtree's bounding box.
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

/// The changed trees of `trees` (indexed in `index`) in preorder, with
/// the splits w1 and the new edges' bits. O(their size).
Preorder cf_preorder(const CfTrees& trees, const CfLocalIndex& index, const CfLocalGeometry& g,
                     std::size_t m, const std::vector<std::int64_t>& w1,
                     const std::vector<Mask>& bits);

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
  Walker(const Preorder& o, std::size_t m, std::size_t& pruned) : o_(o), m_(m), pruned_(pruned) {}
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
      if (!in1 && !in2) {
        i = o_.end[i];
        continue;
      }
      if (o_.box[i].squared_distance(near_) * scale2_ >= reach2_) {
        i = o_.end[i], ++pruned_;
        continue;
      }
      if (in1) m1.step(i, q, o_.edge[i], o_.bit[i], o_.s1[i], v);
      if (in2) m2.step(i, q, o_.edge[i], o_.bit[i], o_.s2[i], v);
      ++i;
    }
  }

  const Preorder& o_;
  const std::size_t m_;
  std::size_t& pruned_;
  Point near_{};
  double scale2_ = 1.0, reach2_ = 0.0;
};

}  // namespace uavroute::detail
