// The MVA spanning forest, maintained under vertex insertions and deletions.
//
// Vertices are UAVs and destinations in the plane plus one virtual root
// joined to every UAV at zero cost; the minimum spanning tree of that graph
// (no UAV–UAV edges: the root already joins them) minus the root is one tree
// per UAV — algorithm MVA's allocation — and its weight W bounds every
// route plan from below.
//
// Geometry makes both updates local. The Euclidean MST lies inside the
// Delaunay triangulation (each of its edges is a Gabriel edge), so a
// dynamic Delaunay triangulation (CGAL) of the live points names the only
// candidate edges:
// - insert z: the new tree is the MST of the old tree plus z's edges (Chin
//   & Houck), and of those only z's Delaunay neighbours can be in it. Join z
//   by its lightest candidate, then add the others one by one, each time
//   dropping the heaviest edge of the cycle it closes (found by walking
//   parent pointers to the meeting point). O(k · depth) for k ≈ 6
//   candidates.
// - remove v of degree d: the pieces keep their edges (an MST edge stays the
//   lightest across its cut when vertices go). They are labelled by
//   breadth-first searches taking turns, stopping when one piece is left
//   (the largest, never walked); the reconnecting edges are the lightest
//   Delaunay edges between pieces, all of which touch a labelled vertex:
//   Kruskal over those. A leaf costs O(1); otherwise about
//   6 × (size of the smaller pieces) plus the re-hanging walks.
// Ties are broken by (weight, smaller id, larger id); root edges are always
// the lightest. Parent pointers (towards the root) are kept so that cycles
// are found without search. No n×n matrix exists anywhere.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "core/mst.hpp"
#include "core/types.hpp"

namespace uavroute {

class IncrementalForest {
 public:
  /// The virtual root's id. Vertex ids are never reused.
  static constexpr VertexId kRoot = 0;

  IncrementalForest();
  ~IncrementalForest();
  IncrementalForest(IncrementalForest&&) noexcept;
  IncrementalForest& operator=(IncrementalForest&&) noexcept;

  /// A vertex of a forest built from scratch.
  struct VertexSpec {
    VertexId id;  // > 0, distinct
    Point p;
    bool uav;
  };
  /// The forest over these vertices, built from scratch (Delaunay edges,
  /// Kruskal with the forest's tie-break order): the same tree an
  /// incremental history ending with these vertices holds. Ids keep their
  /// order, so a relabelling that preserves order (compaction) gives the
  /// same edges relabelled and the same trees in the same child order.
  static IncrementalForest build(const std::vector<VertexSpec>& vertices);
  /// The minimum spanning forest of the live vertices recomputed from
  /// scratch (root edges excluded), sorted by edge_less: what verify compares.
  SpanningTree rebuilt_forest() const;

  /// Adds a UAV or a destination at p and updates the tree; returns its id.
  /// A destination needs at least one UAV (Error infeasible otherwise).
  VertexId insert(Point p, bool is_uav);
  /// Removes a vertex (not the root) and reconnects what it held together.
  /// The last UAV cannot go while destinations remain (Error infeasible).
  void remove(VertexId v);

  bool alive(VertexId v) const { return v < slots_.size() && slots_[v].alive; }
  bool is_uav(VertexId v) const { return slots_[v].uav; }
  Point position(VertexId v) const { return slots_[v].p; }
  std::size_t uav_count() const { return uavs_; }
  std::size_t destination_count() const { return destinations_; }
  std::size_t slot_count() const { return slots_.size(); }
  /// Tree neighbours (the root appears among a UAV's).
  const std::vector<VertexId>& neighbours(VertexId v) const { return slots_[v].adj; }
  /// The parent towards the root (kRoot for a UAV, kNoVertex for the root).
  VertexId parent(VertexId v) const { return slots_[v].parent; }
  /// The UAV whose tree holds v (v itself for a UAV).
  VertexId owner(VertexId v) const;

  /// The forest's edges (root edges excluded), sorted by edge_less, and W.
  SpanningTree forest() const;
  /// W, kept up to date by every change (O(1)).
  Length weight() const { return weight_; }
  /// Live vertices near v in the plane: its Delaunay neighbours and the
  /// points at its location, and with rings = 2 their neighbours too.
  /// Sorted by id, without v.
  std::vector<VertexId> nearby(VertexId v, int rings = 2) const;

  /// Vertices whose tree edges changed in the last insert or remove.
  const std::vector<VertexId>& last_touched() const { return touched_; }

 private:
  struct Slot {
    Point p;
    bool uav = false;
    bool alive = false;
    VertexId parent = kNoVertex;
    std::vector<VertexId> adj;
  };
  struct Geometry;  // the Delaunay triangulation and co-located groups (CGAL)

  // +infinity for pairs that are not edges (root–destination, UAV–UAV).
  Length weight(VertexId a, VertexId b) const;
  Edge edge(VertexId a, VertexId b) const { return make_edge(a, b, weight(a, b)); }
  // edge_less with root edges first.
  static bool lighter(const Edge& a, const Edge& b);
  void link(VertexId a, VertexId b);
  void unlink(VertexId a, VertexId b);
  // Makes `start` hang from `new_parent`, reversing parent pointers from
  // start up to `top` (the old top of start's piece).
  void rehang(VertexId start, VertexId new_parent, VertexId top);
  // Adds edge (z, w) if it is lighter than the heaviest on the cycle it
  // closes, dropping that one.
  void offer_edge(VertexId z, VertexId w);

  // What remove() works with (forest_remove.cpp): the pieces left behind.
  struct Pieces {
    std::size_t large = 0;  // the piece never walked to its end: unlabelled
    std::vector<std::pair<VertexId, std::size_t>> labelled;  // (vertex, piece), by piece
  };
  void drop_vertex(VertexId v);
  Pieces label_pieces(VertexId v, const std::vector<VertexId>& nbrs);
  std::size_t piece_of(const Pieces& pieces, VertexId x) const;
  // Edges of the geometry between different pieces (forest.cpp).
  std::vector<Edge> piece_candidates(const Pieces& pieces) const;
  void rehang_pieces(const Pieces& pieces, VertexId v_parent, const std::vector<VertexId>& nbrs,
                     const std::vector<Edge>& chosen);

  std::vector<Slot> slots_;
  std::unique_ptr<Geometry> geo_;
  std::size_t uavs_ = 0;
  std::size_t destinations_ = 0;
  Length weight_ = 0.0;
  std::vector<VertexId> touched_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
  void next_stamp();                // a stamp no mark holds
  std::vector<std::size_t> piece_;  // per slot marked by label_pieces: its piece
};

}  // namespace uavroute
