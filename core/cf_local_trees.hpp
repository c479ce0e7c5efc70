// Internal to the local step (core/constrained_forest_local.cpp,
// core/cf_local_certificate.cpp, core/cf_local_index.cpp): the trees of
// a step's forest that it changed, indexed into the kept CfLocalIndex,
// and what the certificate reads besides (each such point's parent edges,
// which new edges its root paths cross, the adjacency there). Not a
// public API.
#pragma once

#include <cstdint>
#include <vector>

#include "core/cf_local_index.hpp"
#include "core/cf_local_splits.hpp"

namespace uavroute::detail {

inline constexpr std::size_t kNoId = static_cast<std::size_t>(-1);

/// What indexing some trees of a forest leaves beside the index: for the
/// points of those trees (`members`), their parent edges' ids (pe1, pe2)
/// and the new edges on their root paths (cross1, cross2; 0 elsewhere);
/// the forest's adjacency at those points (neighbour, edge id), flat; the
/// integer weight of each edge there (units).
struct CfTrees {
  std::vector<VertexId> members;
  std::vector<char> member;  // per vertex
  std::vector<std::size_t> pe1, pe2;
  std::vector<Mask> cross1, cross2;
  std::vector<std::size_t> start;
  std::vector<std::pair<VertexId, std::size_t>> item;
  std::vector<std::int64_t> units;  // per edge (0 outside the members' trees)
  using Span =
      std::pair<const std::pair<VertexId, std::size_t>*, const std::pair<VertexId, std::size_t>*>;
  Span around(VertexId v) const { return {item.data() + start[v], item.data() + start[v + 1]}; }
};

/// Indexes into `index` the trees whose depot d has in_tree[d] set (all
/// when `all`): the points whose index.tree names such a tree (or no tree:
/// a point just added), each tree walked from its depot (M1) and from its
/// terminal (M2). The splits of the edges with a bit in `bits` (per edge;
/// the new ones) do not count in the maxima and their bits are collected
/// in cross1, cross2 instead. False when those points are not trees with
/// one depot and one terminal each spanning them; index.valid tells which
/// (valid: the other trees as they were kept). O(N) flat passes plus
/// O(their size).
bool cf_index_trees(const CfPoints& p, const std::vector<Edge>& forest,
                    const std::vector<std::int64_t>& w1, const std::vector<Mask>& bits,
                    double scale, const std::vector<char>& in_tree, bool all, CfLocalIndex& index,
                    CfTrees& trees);

/// `index` (of the forest before the change) in the numbering of the
/// instance after it: now_of[v] is old vertex v's new vertex (kNoVertex:
/// removed), `added` a new vertex (kNoVertex: none), of no tree yet.
void cf_renumber_index(CfLocalIndex& index, const std::vector<VertexId>& now_of, VertexId added,
                       std::size_t new_size);

struct CfLocalGeometry;

/// A removed vertex's tree in pieces (one per neighbour in `around`):
/// Kruskal over the pieces' lightest pairs, each piece also offered its
/// lightest pair to a point of another tree when it holds neither depot nor
/// terminal; a join is taken when the group it makes holds at most one
/// depot and one terminal and, if joined to another tree, neither. Returns
/// the joins (one fewer than the pieces when it succeeds).
std::vector<Edge> cf_rejoin(const CfPoints& p, const CfLocalGeometry& g,
                            const std::vector<Edge>& edges, const std::vector<VertexId>& around);

}  // namespace uavroute::detail
