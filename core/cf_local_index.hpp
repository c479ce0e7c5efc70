// The two indexed trees of a constrained forest (M1: each tree rooted at
// its depot; M2: at its terminal) with every point's root-path maxima of
// the split, kept across local steps so that a step re-indexes only the
// trees it changed (docs/incremental.md, "The kept indexed trees").
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/constrained_forest.hpp"
#include "core/types.hpp"

namespace uavroute {

/// Per vertex v of the instance: its tree (the index of the tree's depot),
/// its parent toward the depot (up1) and toward the terminal (up2), the
/// split on that parent edge (w1 for M1, w2 = units − w1 for M2), and the
/// largest such split on its whole path to the depot (max1, attained on the
/// parent edge of arg1) and to the terminal (max2, arg2) — on ties the
/// edge nearest the root. A depot has no M1 parent and an empty M1 path
/// (kNoVertex, max1 = kCfEmptyPath); a terminal likewise in M2. Per tree,
/// the largest split on any of its edges (top1, top2; kCfEmptyPath for a
/// tree of no edge). `units` and `edges` are the indexed forest's, a cheap
/// check that it is the forest a step starts from.
struct CfLocalIndex {
  static constexpr std::uint32_t kNoTree = ~std::uint32_t{0};
  std::vector<std::uint32_t> tree;
  std::vector<VertexId> up1, up2, arg1, arg2;
  std::vector<std::int64_t> w_up1, w_up2, max1, max2;
  std::vector<std::int64_t> top1, top2;
  std::int64_t units = 0;
  std::size_t edges = 0;
  bool valid = false;
  bool operator==(const CfLocalIndex& o) const = default;
  /// Whether this indexes `forest` (over `points` vertices), as far as the
  /// cheap checks tell; the caller keeps it with the forest it indexes.
  bool indexes(const ConstrainedForest& forest, std::size_t points) const {
    return valid && tree.size() == points && units == forest.units && edges == forest.edges.size();
  }
};

/// The empty path's maximum (below every split).
inline constexpr std::int64_t kCfEmptyPath = std::numeric_limits<std::int64_t>::min() / 8;

/// The index of `forest` built from scratch, O(N) (what the kept one must
/// equal after every step; invalid when `forest` is no constrained forest
/// of `points`).
CfLocalIndex cf_local_index(const CfPoints& points, const ConstrainedForest& forest);

/// constrained_forest_local keeping `index` with the forest: on entry the
/// index of `before` (rebuilt first when it is not), on return that of the
/// result (invalid when the step gave up). The step then indexes only the
/// trees it changed, besides an O(N) renumbering of flat arrays.
std::optional<ConstrainedForest> constrained_forest_local(const CfPoints& points,
                                                          const ConstrainedForest& before,
                                                          const std::vector<VertexId>& previous_of,
                                                          CfLocalIndex& index,
                                                          CfStats* stats = nullptr);

}  // namespace uavroute
