// What CfLocalIndex must hold for a constrained forest, by its definition
// and nothing else: each tree walked breadth-first from its depot (M1) and
// from its terminal (M2) over the forest's edges, and for every point its
// parent, the split on the parent edge, and the largest split on its whole
// path, found by climbing that path (the edge nearest the root on ties).
// The oracle of the kept index (tests/core/cf_local_index_test.cpp and the
// landing local step's streams).
#pragma once

#include <catch2/catch.hpp>

#include <cstdint>
#include <deque>
#include <vector>

#include "core/cf_local_index.hpp"
#include "core/constrained_forest.hpp"

namespace uavroute::cf_test {

struct Rooted {
  std::vector<VertexId> parent;  // kNoVertex at the root and outside every tree
  std::vector<std::int64_t> split;
  std::vector<std::uint32_t> root;
};

// Breadth-first from every root (depots when !second, else terminals).
inline Rooted rooted(const CfPoints& p, const ConstrainedForest& f, bool second) {
  const std::size_t nv = p.size(), m = p.depots.size();
  std::vector<std::vector<std::size_t>> at(nv);
  for (std::size_t i = 0; i < f.edges.size(); ++i) {
    at[f.edges[i].u].push_back(i);
    at[f.edges[i].v].push_back(i);
  }
  Rooted r{std::vector<VertexId>(nv, kNoVertex), std::vector<std::int64_t>(nv, 0),
           std::vector<std::uint32_t>(nv, CfLocalIndex::kNoTree)};
  for (VertexId root = second ? m : 0; root < (second ? 2 * m : m); ++root) {
    r.root[root] = static_cast<std::uint32_t>(root);
    std::deque<VertexId> queue{root};
    while (!queue.empty()) {
      const VertexId v = queue.front();
      queue.pop_front();
      for (const std::size_t i : at[v]) {
        const Edge& e = f.edges[i];
        const VertexId w = e.u == v ? e.v : e.u;
        if (w == r.parent[v] || r.root[w] != CfLocalIndex::kNoTree) continue;
        const std::int64_t units = cf_units(p.at(e.u), p.at(e.v), f.scale);
        r.parent[w] = v;
        r.split[w] = second ? units - f.w1[i] : f.w1[i];
        r.root[w] = static_cast<std::uint32_t>(root);
        queue.push_back(w);
      }
    }
  }
  return r;
}

// REQUIREs that `index` is the index of `f` by definition.
inline void require_index_of(const CfPoints& p, const ConstrainedForest& f,
                             const CfLocalIndex& index) {
  const std::size_t nv = p.size(), m = p.depots.size();
  REQUIRE(index.valid);
  REQUIRE(index.tree.size() == nv);
  REQUIRE(index.units == f.units);
  REQUIRE(index.edges == f.edges.size());
  for (const bool second : {false, true}) {
    const Rooted r = rooted(p, f, second);
    const auto& up = second ? index.up2 : index.up1;
    const auto& w_up = second ? index.w_up2 : index.w_up1;
    const auto& mx = second ? index.max2 : index.max1;
    const auto& arg = second ? index.arg2 : index.arg1;
    const auto& top = second ? index.top2 : index.top1;
    std::vector<std::int64_t> top_of(m, kCfEmptyPath);
    for (VertexId v = 0; v < nv; ++v) {
      INFO("vertex " << v << (second ? " in M2" : " in M1"));
      REQUIRE(r.root[v] != CfLocalIndex::kNoTree);  // every point is in a tree
      REQUIRE(up[v] == r.parent[v]);
      if (r.parent[v] != kNoVertex) REQUIRE(w_up[v] == r.split[v]);
      // Climb to the root: the largest split, the one nearest the root on ties.
      std::int64_t best = kCfEmptyPath;
      VertexId best_at = kNoVertex;
      for (VertexId u = v; r.parent[u] != kNoVertex; u = r.parent[u]) {
        if (r.split[u] >= best) best = r.split[u], best_at = u;
      }
      REQUIRE(mx[v] == best);
      REQUIRE(arg[v] == best_at);
      // M1's trees are named by their depot; M2's root is the terminal.
      const std::uint32_t tree = second ? index.tree[v] : r.root[v];
      if (!second) REQUIRE(index.tree[v] == tree);
      if (r.parent[v] != kNoVertex) top_of[tree] = std::max(top_of[tree], r.split[v]);
    }
    REQUIRE(top == top_of);
  }
}

}  // namespace uavroute::cf_test
