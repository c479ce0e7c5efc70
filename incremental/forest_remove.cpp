// IncrementalForest::remove: the pieces a vertex leaves behind are labelled,
// reconnected by the lightest candidate edges between them (Kruskal over
// pieces) and hung again from the root's side.
#include <algorithm>
#include <deque>
#include <numeric>

#include "core/error.hpp"
#include "incremental/forest.hpp"

namespace uavroute {

void IncrementalForest::remove(VertexId v) {
  if (v == kRoot || !alive(v)) throw Error(Errc::unknown_id, "vertex", "not in the forest");
  if (slots_[v].uav && uavs_ == 1 && destinations_ > 0) {
    throw Error(Errc::infeasible, "uavs", "the last UAV cannot leave while destinations remain");
  }
  touched_.clear();
  const std::vector<VertexId> nbrs = slots_[v].adj;
  for (VertexId w : nbrs)
    unlink(v, w);
  drop_vertex(v);
  const VertexId v_parent = slots_[v].parent;
  // A leaf (only its parent), or a lone UAV: nothing hangs from it.
  if (nbrs.size() <= 1) return;
  const Pieces pieces = label_pieces(v, nbrs);
  std::vector<Edge> cand = piece_candidates(pieces);
  std::sort(cand.begin(), cand.end(), lighter);
  const std::size_t d = nbrs.size();
  std::vector<std::size_t> uf(d);
  std::iota(uf.begin(), uf.end(), std::size_t{0});
  auto find = [&](std::size_t a) {
    while (uf[a] != a)
      a = uf[a] = uf[uf[a]];
    return a;
  };
  std::vector<Edge> chosen;
  for (const Edge& e : cand) {
    const std::size_t a = find(piece_of(pieces, e.u));
    const std::size_t b = find(piece_of(pieces, e.v));
    if (a == b) continue;
    uf[a] = b;
    chosen.push_back(e);
    if (chosen.size() == d - 1) break;
  }
  if (chosen.size() != d - 1) {
    throw Error(Errc::infeasible, "vertex", "the pieces left behind cannot be reconnected");
  }
  for (const Edge& e : chosen)
    link(e.u, e.v);
  rehang_pieces(pieces, v_parent, nbrs, chosen);
}

IncrementalForest::Pieces IncrementalForest::label_pieces(VertexId v,
                                                          const std::vector<VertexId>& nbrs) {
  // Breadth-first searches taking turns, one vertex at a time, until a
  // single piece is still growing: that one is the largest (or as large as
  // any), and it is never walked to its end.
  const std::size_t d = nbrs.size();
  std::vector<std::vector<VertexId>> members(d);
  std::vector<std::deque<std::pair<VertexId, VertexId>>> frontier(d);  // (vertex, came from)
  for (std::size_t i = 0; i < d; ++i)
    frontier[i].emplace_back(nbrs[i], v);
  std::size_t growing = d;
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
  Pieces pieces;
  pieces.large = d;
  for (std::size_t i = 0; i < d; ++i) {
    if (!frontier[i].empty()) pieces.large = i;
  }
  // Labels of the finished pieces, per slot (marks say which slots have
  // one); unmarked vertices belong to the large piece.
  next_stamp();
  if (piece_.size() < slots_.size()) piece_.resize(slots_.size());
  for (std::size_t i = 0; i < d; ++i) {
    if (i == pieces.large) continue;
    for (VertexId x : members[i]) {
      mark_[x] = stamp_;
      piece_[x] = i;
      pieces.labelled.emplace_back(x, i);
    }
  }
  return pieces;
}

std::size_t IncrementalForest::piece_of(const Pieces& pieces, VertexId x) const {
  return mark_[x] != stamp_ ? pieces.large : piece_[x];
}

void IncrementalForest::rehang_pieces(const Pieces& pieces, VertexId v_parent,
                                      const std::vector<VertexId>& nbrs,
                                      const std::vector<Edge>& chosen) {
  // The root's piece is the one holding v's parent; the others were hanging
  // from v, their tops being v's children.
  const std::size_t d = nbrs.size();
  const std::size_t root_piece = piece_of(pieces, v_parent == kNoVertex ? kRoot : v_parent);
  std::vector<VertexId> top(d, kNoVertex);
  for (std::size_t i = 0; i < d; ++i) {
    if (nbrs[i] != v_parent) top[i] = nbrs[i];
  }
  std::vector<char> hung(d, 0);
  hung[root_piece] = 1;
  for (std::size_t round = 0; round + 1 < d; ++round) {
    for (const Edge& e : chosen) {
      const std::size_t a = piece_of(pieces, e.u);
      const std::size_t b = piece_of(pieces, e.v);
      if (hung[a] == hung[b]) continue;
      const VertexId from = hung[a] ? e.u : e.v;  // already hanging from the root
      const VertexId to = hung[a] ? e.v : e.u;
      const std::size_t piece = hung[a] ? b : a;
      rehang(to, from, top[piece]);
      hung[piece] = 1;
    }
  }
}

}  // namespace uavroute
