// The kept indexed trees of a constrained forest: built from scratch,
// renumbered after a change, and re-indexed where a step changed the forest
// (docs/incremental.md, "The kept indexed trees").
#include <algorithm>

#include "core/cf_internal.hpp"
#include "core/cf_local_trees.hpp"

namespace uavroute::detail {

namespace {

// The points of the trees to index, and the forest's adjacency at them
// (every edge at such a point has both ends there: false otherwise).
bool gather(const CfPoints& p, const std::vector<Edge>& forest, double scale,
            const std::vector<char>& in_tree, bool all, const CfLocalIndex& index, CfTrees& trees) {
  const std::size_t nv = p.size(), m = p.depots.size();
  trees.member.assign(nv, 0);
  trees.members.clear();
  for (VertexId v = 0; v < nv; ++v) {
    const std::uint32_t t = index.tree[v];
    if (all || t == CfLocalIndex::kNoTree || (t < m && in_tree[t])) {
      trees.member[v] = 1;
      trees.members.push_back(v);
    }
  }
  trees.start.assign(nv + 1, 0);
  trees.units.assign(forest.size(), 0);
  for (std::size_t i = 0; i < forest.size(); ++i) {
    const Edge& e = forest[i];
    if (!trees.member[e.u] && !trees.member[e.v]) continue;
    if (!trees.member[e.u] || !trees.member[e.v]) return false;  // the trees are not closed
    ++trees.start[e.u + 1], ++trees.start[e.v + 1];
    trees.units[i] = cf_units(p.at(e.u), p.at(e.v), scale);
  }
  for (std::size_t v = 0; v < nv; ++v)
    trees.start[v + 1] += trees.start[v];
  trees.item.resize(trees.start[nv]);
  std::vector<std::size_t> fill(trees.start.begin(), trees.start.end() - 1);
  for (std::size_t i = 0; i < forest.size(); ++i) {
    const Edge& e = forest[i];
    if (!trees.member[e.u]) continue;
    trees.item[fill[e.u]++] = {e.v, i};
    trees.item[fill[e.v]++] = {e.u, i};
  }
  return true;
}

// One tree walked from its root r in matroid M1 (second: M2): parents,
// the splits on their edges, root-path maxima beside the new edges (bits)
// and the new edges crossed. The number of points reached, 0 when it is
// no tree of one depot and one terminal.
std::size_t walk(const CfPoints& p, const std::vector<std::int64_t>& w1,
                 const std::vector<Mask>& bits, VertexId r, bool second, CfLocalIndex& index,
                 CfTrees& trees) {
  const std::size_t m = p.depots.size();
  auto& up = second ? index.up2 : index.up1;
  auto& w_up = second ? index.w_up2 : index.w_up1;
  auto& mx = second ? index.max2 : index.max1;
  auto& arg = second ? index.arg2 : index.arg1;
  auto& pe = second ? trees.pe2 : trees.pe1;
  auto& cross = second ? trees.cross2 : trees.cross1;
  const auto is_root = [&](VertexId v) { return second ? v >= m && v < 2 * m : v < m; };
  const auto is_end = [&](VertexId v) { return second ? v < m : v >= m && v < 2 * m; };
  up[r] = kNoVertex, w_up[r] = 0, mx[r] = kCfEmptyPath, arg[r] = kNoVertex;
  pe[r] = kNoId, cross[r] = 0;
  if (!second) index.tree[r] = static_cast<std::uint32_t>(r);
  std::int64_t top = kCfEmptyPath;
  std::size_t reached = 1, ends = 0;
  std::vector<VertexId> stack{r};
  while (!stack.empty()) {
    const VertexId v = stack.back();
    stack.pop_back();
    const auto [lo, hi] = trees.around(v);
    for (auto it = lo; it != hi; ++it) {
      const auto [w, id] = *it;
      if (id == pe[v]) continue;
      if (is_root(w) || pe[w] != kNoId) return 0;  // two roots, or a cycle
      const Mask bit = bits.empty() ? Mask{0} : bits[id];
      const std::int64_t s = second ? trees.units[id] - w1[id] : w1[id];
      const bool higher = !bit && s > mx[v];
      pe[w] = id, up[w] = v, w_up[w] = bit ? 0 : s;
      mx[w] = higher ? s : mx[v];
      arg[w] = higher ? w : arg[v];
      cross[w] = static_cast<Mask>(cross[v] | bit);
      if (!bit) top = std::max(top, s);
      if (!second) index.tree[w] = static_cast<std::uint32_t>(r);
      ends += is_end(w) ? 1 : 0;
      ++reached;
      stack.push_back(w);
    }
  }
  if (ends != 1) return 0;
  (second ? index.top2 : index.top1)[index.tree[r]] = top;
  return reached;
}

}  // namespace

bool cf_index_trees(const CfPoints& p, const std::vector<Edge>& forest,
                    const std::vector<std::int64_t>& w1, const std::vector<Mask>& bits,
                    double scale, const std::vector<char>& in_tree, bool all, CfLocalIndex& index,
                    CfTrees& trees) {
  const std::size_t nv = p.size(), m = p.depots.size();
  if (all) {
    index = {};
    index.tree.assign(nv, CfLocalIndex::kNoTree);
    index.up1.assign(nv, kNoVertex), index.up2.assign(nv, kNoVertex);
    index.arg1.assign(nv, kNoVertex), index.arg2.assign(nv, kNoVertex);
    index.w_up1.assign(nv, 0), index.w_up2.assign(nv, 0);
    index.max1.assign(nv, kCfEmptyPath), index.max2.assign(nv, kCfEmptyPath);
    index.top1.assign(m, kCfEmptyPath), index.top2.assign(m, kCfEmptyPath);
  }
  // Unusable until these trees are indexed; the other trees keep theirs.
  index.valid = false;
  if (index.tree.size() != nv || index.top1.size() != m || in_tree.size() != m) return false;
  if (!gather(p, forest, scale, in_tree, all, index, trees)) return false;
  trees.pe1.assign(nv, kNoId), trees.pe2.assign(nv, kNoId);
  trees.cross1.assign(nv, 0), trees.cross2.assign(nv, 0);
  std::size_t reached1 = 0, reached2 = 0;
  for (VertexId d = 0; d < m; ++d) {
    if (!trees.member[d]) continue;
    const std::size_t n = walk(p, w1, bits, d, false, index, trees);
    if (n == 0) return false;
    reached1 += n;
  }
  for (VertexId t = static_cast<VertexId>(m); t < 2 * m; ++t) {
    if (!trees.member[t]) continue;
    const std::size_t n = walk(p, w1, bits, t, true, index, trees);
    if (n == 0) return false;
    reached2 += n;
  }
  index.valid = reached1 == trees.members.size() && reached2 == trees.members.size();
  return index.valid;
}

void cf_renumber_index(CfLocalIndex& index, const std::vector<VertexId>& now_of, VertexId added,
                       std::size_t new_size) {
  // now_of is monotone: moving entries down (a removal) in ascending order
  // or up (an addition) in descending order never overwrites one unread.
  const std::size_t old_size = index.tree.size();
  const auto map = [&](VertexId v) { return v == kNoVertex ? kNoVertex : now_of[v]; };
  const auto move = [&](std::size_t v) {
    const VertexId to = now_of[v];
    if (to == kNoVertex) return;
    index.tree[to] = index.tree[v];
    index.up1[to] = map(index.up1[v]), index.up2[to] = map(index.up2[v]);
    index.arg1[to] = map(index.arg1[v]), index.arg2[to] = map(index.arg2[v]);
    index.w_up1[to] = index.w_up1[v], index.w_up2[to] = index.w_up2[v];
    index.max1[to] = index.max1[v], index.max2[to] = index.max2[v];
  };
  const auto resize = [&] {
    index.tree.resize(new_size, CfLocalIndex::kNoTree);
    index.up1.resize(new_size, kNoVertex), index.up2.resize(new_size, kNoVertex);
    index.arg1.resize(new_size, kNoVertex), index.arg2.resize(new_size, kNoVertex);
    index.w_up1.resize(new_size, 0), index.w_up2.resize(new_size, 0);
    index.max1.resize(new_size, kCfEmptyPath), index.max2.resize(new_size, kCfEmptyPath);
  };
  if (new_size >= old_size) {
    resize();
    for (std::size_t v = old_size; v-- > 0;)
      move(v);
  } else {
    for (std::size_t v = 0; v < old_size; ++v)
      move(v);
    resize();
  }
  if (added != kNoVertex) {
    index.tree[added] = CfLocalIndex::kNoTree;
    index.up1[added] = index.up2[added] = index.arg1[added] = index.arg2[added] = kNoVertex;
    index.w_up1[added] = index.w_up2[added] = 0;
    index.max1[added] = index.max2[added] = kCfEmptyPath;
  }
}

}  // namespace uavroute::detail

namespace uavroute {

CfLocalIndex cf_local_index(const CfPoints& points, const ConstrainedForest& forest) {
  CfLocalIndex index;
  detail::CfTrees trees;
  const std::size_t m = points.depots.size();
  if (forest.w1.size() != forest.edges.size() || forest.edges.size() + m != points.size()) {
    return index;
  }
  const std::vector<char> every(m, 1);
  if (!detail::cf_index_trees(points, forest.edges, forest.w1, {}, forest.scale, every, true, index,
                              trees)) {
    return CfLocalIndex{};
  }
  index.units = forest.units;
  index.edges = forest.edges.size();
  index.valid = true;
  return index;
}

}  // namespace uavroute
