#include "incremental/forest.hpp"

#include <algorithm>
#include <deque>
#include <limits>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {
constexpr Length kInf = std::numeric_limits<Length>::infinity();
}

IncrementalForest::IncrementalForest() {
  slots_.push_back(Slot{{0.0, 0.0}, false, true, {}});  // the virtual root
}

Length IncrementalForest::weight(VertexId a, VertexId b) const {
  if (a == kRoot || b == kRoot) {
    const VertexId other = a == kRoot ? b : a;
    return slots_[other].uav ? 0.0 : kInf;
  }
  if (slots_[a].uav && slots_[b].uav) return kInf;
  ++evaluations_;
  return distance(slots_[a].p, slots_[b].p);
}

bool IncrementalForest::lighter(const Edge& a, const Edge& b) {
  const bool ra = a.u == kRoot;  // edges are made with u < v, and the root is 0
  const bool rb = b.u == kRoot;
  if (ra != rb) return ra;
  return edge_less(a, b);
}

void IncrementalForest::link(VertexId a, VertexId b) {
  slots_[a].adj.push_back(b);
  slots_[b].adj.push_back(a);
}

void IncrementalForest::unlink(VertexId a, VertexId b) {
  auto drop = [](std::vector<VertexId>& v, VertexId x) {
    const auto it = std::find(v.begin(), v.end(), x);
    *it = v.back();
    v.pop_back();
  };
  drop(slots_[a].adj, b);
  drop(slots_[b].adj, a);
}

VertexId IncrementalForest::insert(Point p, bool is_uav) {
  require_finite(p, "position");
  if (!is_uav && uavs_ == 0) {
    throw Error(Errc::infeasible, "uavs", "a destination needs at least one UAV to hang from");
  }
  evaluations_ = 0;
  const VertexId z = slots_.size();
  slots_.push_back(Slot{p, is_uav, true, {}});
  // Edge pool: index 0 is "none" (infinitely heavy: not connected yet).
  struct PoolEdge {
    Edge e;
    bool tree;  // an old tree edge (else an edge of z)
    bool removed;
  };
  std::vector<PoolEdge> pool{{Edge{kNoVertex, kNoVertex, kInf}, false, false}};
  auto heavier = [&](std::size_t a, std::size_t b) {  // the heavier pool edge of two
    if (a == 0) return a;
    if (b == 0) return b;
    return lighter(pool[a].e, pool[b].e) ? b : a;
  };
  // cur[v]: the heaviest edge on v's present path to z (0: no path yet).
  std::vector<std::size_t> cur(z, 0);
  // Iterative post-order from the root over the old tree.
  std::vector<std::pair<VertexId, VertexId>> stack{{kRoot, kNoVertex}};  // (vertex, parent)
  std::vector<std::size_t> next_child(z, 0);
  while (!stack.empty()) {
    const auto [v, parent] = stack.back();
    auto& k = next_child[v];
    if (k == 0) {
      // First visit: v starts joined to z by its own edge, if it has one.
      const Length w = weight(z, v);
      if (w < kInf) {
        pool.push_back({make_edge(z, v, w), false, false});
        cur[v] = pool.size() - 1;
      }
    }
    if (k < slots_[v].adj.size()) {
      const VertexId c = slots_[v].adj[k++];
      if (c != parent) stack.emplace_back(c, v);
      continue;
    }
    stack.pop_back();
    if (parent == kNoVertex) break;
    // Merge v's subtree into its parent's through the tree edge (parent, v):
    // the cycle is parent's path to z, the edge, and v's path to z.
    pool.push_back(
        {make_edge(parent, v, parent == kRoot ? 0.0 : distance(slots_[parent].p, slots_[v].p)),
         true, false});
    const std::size_t pv = pool.size() - 1;
    const std::size_t side = heavier(pv, cur[v]);
    const std::size_t worst = heavier(cur[parent], side);
    if (worst == cur[parent]) {
      // Parent's old path loses its heaviest edge: its path now runs via v.
      if (worst != 0) pool[worst].removed = true;
      cur[parent] = side;
    } else {
      pool[worst].removed = true;  // (parent, v) or v's heaviest: parent's path is unchanged
    }
  }
  if (cur[kRoot] == 0 && !is_uav) {
    // Unreachable given the UAV check above; kept as a guard.
    throw Error(Errc::infeasible, "position", "the new vertex could not be connected");
  }
  for (std::size_t i = 1; i < pool.size(); ++i) {
    const PoolEdge& pe = pool[i];
    if (pe.tree && pe.removed) unlink(pe.e.u, pe.e.v);
    if (!pe.tree && !pe.removed) link(pe.e.u, pe.e.v);
  }
  (is_uav ? uavs_ : destinations_)++;
  return z;
}

void IncrementalForest::remove(VertexId v) {
  if (v == kRoot || !alive(v)) throw Error(Errc::unknown_id, "vertex", "not in the forest");
  if (slots_[v].uav && uavs_ == 1 && destinations_ > 0) {
    throw Error(Errc::infeasible, "uavs", "the last UAV cannot leave while destinations remain");
  }
  evaluations_ = 0;
  const std::vector<VertexId> nbrs = slots_[v].adj;
  for (VertexId w : nbrs)
    unlink(v, w);
  slots_[v].alive = false;
  (slots_[v].uav ? uavs_ : destinations_)--;
  if (nbrs.size() <= 1) return;  // a leaf: nothing to reconnect
  // Label the pieces by breadth-first searches taking turns, one vertex at
  // a time, until a single piece is still growing: that one is the largest
  // (or as large as any), and it is never walked to its end.
  const std::size_t d = nbrs.size();
  std::vector<std::vector<VertexId>> members(d);
  std::vector<std::deque<std::pair<VertexId, VertexId>>> frontier(d);  // (vertex, came from)
  for (std::size_t i = 0; i < d; ++i)
    frontier[i].emplace_back(nbrs[i], v);
  std::size_t growing = d;
  std::size_t large = d;
  while (growing > 1) {
    for (std::size_t i = 0; i < d && growing > 1; ++i) {
      if (frontier[i].empty()) continue;
      const auto [x, from] = frontier[i].front();
      frontier[i].pop_front();
      members[i].push_back(x);
      for (VertexId y : slots_[x].adj) {
        if (y != from) frontier[i].emplace_back(y, x);
      }
      if (frontier[i].empty()) --growing;
    }
  }
  for (std::size_t i = 0; i < d; ++i) {
    if (!frontier[i].empty()) large = i;
  }
  // piece_of: the label of every vertex of a finished piece.
  std::vector<std::size_t> piece_of(slots_.size(), d);  // d: the large piece (unlabelled)
  std::vector<std::size_t> small;
  for (std::size_t i = 0; i < d; ++i) {
    if (i == large) continue;
    small.push_back(i);
    for (VertexId x : members[i])
      piece_of[x] = i;
  }
  // Prim over pieces from the large one. key[x] is the lightest edge from x
  // (in a small piece) to the tree grown so far. The root has no position;
  // every UAV hangs from it, so it only ever joins through its own piece.
  std::vector<Edge> key(slots_.size(), Edge{kNoVertex, kNoVertex, kInf});
  auto offer = [&](VertexId x, VertexId y) {
    if (x == kRoot || y == kRoot) return;
    const Length w = weight(x, y);
    if (w == kInf) return;
    const Edge e = make_edge(x, y, w);
    if (key[x].u == kNoVertex || lighter(e, key[x])) key[x] = e;
  };
  for (std::size_t i : small) {
    for (VertexId x : members[i]) {
      for (VertexId y = 1; y < slots_.size(); ++y) {
        if (slots_[y].alive && piece_of[y] == d) offer(x, y);
      }
    }
  }
  std::vector<char> joined(d + 1, 0);
  joined[d] = 1;
  for (std::size_t round = 0; round < small.size(); ++round) {
    std::size_t best_piece = d;
    Edge best{kNoVertex, kNoVertex, kInf};
    for (std::size_t i : small) {
      if (joined[i]) continue;
      for (VertexId x : members[i]) {
        if (key[x].u != kNoVertex && (best.u == kNoVertex || lighter(key[x], best))) {
          best = key[x];
          best_piece = i;
        }
      }
    }
    if (best_piece == d) {
      throw Error(Errc::infeasible, "vertex", "the pieces left behind cannot be reconnected");
    }
    joined[best_piece] = 1;
    link(best.u, best.v);
    for (std::size_t i : small) {
      if (joined[i]) continue;
      for (VertexId x : members[i]) {
        for (VertexId y : members[best_piece])
          offer(x, y);
      }
    }
  }
}

SpanningTree IncrementalForest::forest() const {
  std::vector<Edge> edges;
  for (VertexId a = 1; a < slots_.size(); ++a) {
    if (!slots_[a].alive) continue;
    for (VertexId b : slots_[a].adj) {
      if (b != kRoot && a < b) edges.push_back(make_edge(a, b, distance(slots_[a].p, slots_[b].p)));
    }
  }
  return make_tree(std::move(edges));
}

}  // namespace uavroute
