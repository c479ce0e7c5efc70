// The certificate of a mission with landing sites: algorithm CF's
// constrained forest over the UAVs (where the forest holds them, their
// anchors), the landing sites in use and the destinations, kept up to date
// change by change: one destination added or removed by core's
// constrained_forest_local (the forest changed where the destination is,
// proven against the pairs the change can affect), anything else (or a
// step it cannot prove) by constrained_forest_repair (the previous forest
// and its dual as a warm start, certified against every pair of points,
// solved again when the certificate fails); and CF's routes on it
// (each tree doubled minus its depot–terminal path, shortcut, flown with
// free headings from the UAV's latest pose to its tree's landing site):
// the fallback the served plan never exceeds.
//
// Each point carries a key that outlives renumberings of the instance —
// the forest vertex of a UAV or a destination, the serial of a site — so a
// new instance maps its points to the previous one's (same key, same kind,
// same place) for the warm start. A UAV that re-anchors is a new vertex,
// hence a new point: the repair treats it as moved.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/cf_local_index.hpp"
#include "core/constrained_forest.hpp"
#include "core/problem.hpp"
#include "core/types.hpp"
#include "incremental/mva_route.hpp"

namespace uavroute {

/// One instance of the constrained forest: depots are UAVs (in the
/// mission's UAV order), terminals the sites in use, destinations by
/// ascending vertex. Keys parallel the points.
struct LandingInstance {
  std::vector<VertexId> depot_keys;          // the UAVs' forest vertices
  std::vector<std::uint64_t> terminal_keys;  // the sites' serials
  std::vector<VertexId> destination_keys;    // the destinations' forest vertices
  CfPoints points;
  bool operator==(const LandingInstance& o) const;
};

/// How the forest reached each instance (landing_bench and the tests read it).
struct LandingCounts {
  std::size_t local = 0;     // constrained_forest_local proved its step
  std::size_t repaired = 0;  // constrained_forest_repair (kept, or solved again)
  std::size_t solved = 0;    // a first solve
};

/// What one UAV's fallback route was flown from: its tree's edges (the
/// points' keys, tagged by kind), its site, its pose and radius. A route
/// whose signature is unchanged is the one flying it again would give.
struct TreeSignature {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> edges;  // sorted
  std::uint64_t site = 0;
  Pose pose{};
  double radius = 0.0;
  bool operator==(const TreeSignature& o) const;
};

/// A forest's adjacency, flat (CSR): vertex v's neighbours are
/// item[start[v] .. start[v + 1]), in the forest's edge order, and
/// edge[t] is the forest edge to item[t].
struct ForestAdjacency {
  std::vector<std::size_t> start;
  std::vector<VertexId> item;
  std::vector<std::size_t> edge;
  const VertexId* begin(VertexId v) const { return item.data() + start[v]; }
  const VertexId* end(VertexId v) const { return item.data() + start[v + 1]; }
};

class LandingForest {
 public:
  /// Brings the forest to `next`: nothing when it is the instance already
  /// held, a warm-started repair when there is one, a solve otherwise.
  /// An instance with no depot has no forest (weight 0).
  void update(LandingInstance next, CfStats* stats = nullptr);
  /// Solves `instance()` from scratch (what verify compares against).
  ConstrainedForest rebuilt() const;
  /// The mission renumbered its vertices (monotonically): the keys follow.
  void rekey(const std::function<VertexId(VertexId)>& fresh);
  /// Per UAV of the instance (`uavs` in its depot order, at their latest
  /// poses): whether its fallback route must be flown again — its tree,
  /// site, pose or radius differ from when this was last asked (1: its
  /// tree or site only, from the same pose and radius; 2: its pose, with
  /// the same radius; 3: its radius, or nothing known). Records the
  /// current signatures. After a local step (the edges that
  /// changed known, below) only the trees of those edges' ends are walked; after any other change
  /// every tree is, O(N log N); O(M) when nothing changed.
  std::vector<char> stale_routes(const std::vector<const Uav*>& uavs);
  /// landing_adjacency of the held forest, kept until the forest changes.
  const ForestAdjacency& adjacency() const;
  const LandingCounts& counts() const { return counts_; }
  /// The indexed trees kept with the forest for the local step (valid after
  /// every update that leaves a forest; the tests compare it with
  /// cf_local_index).
  const CfLocalIndex& local_index() const { return index_; }

  const LandingInstance& instance() const { return instance_; }
  const ConstrainedForest& forest() const { return forest_; }
  bool empty() const { return instance_.points.depots.empty(); }
  /// Per depot (UAV i of the instance): the key of its tree's site.
  std::uint64_t terminal_key(std::size_t depot) const;
  /// The certified lower bound: the forest's Euclidean weight.
  Length weight() const { return empty() ? 0.0 : forest_.weight; }

 private:
  LandingInstance instance_;
  ConstrainedForest forest_;
  CfLocalIndex index_;                // of forest_ when valid (kept by the local step)
  std::vector<TreeSignature> flown_;  // per depot, as of the last stale_routes
  LandingCounts counts_;
  // Bumped whenever the instance or the forest changes; what is derived
  // from the forest alone is kept for the generation it was derived at.
  std::uint64_t generation_ = 0;
  mutable std::uint64_t adjacency_generation_ = ~std::uint64_t{0};
  std::uint64_t flown_generation_ = ~std::uint64_t{0};
  mutable ForestAdjacency adjacency_;
  // After a local step: the vertices (this instance's numbering) at the
  // ends of the edges it added or removed, for the generation it made.
  std::vector<VertexId> touched_;
  std::uint64_t touched_generation_ = ~std::uint64_t{0};
  void note_touched(const ConstrainedForest& old_forest, std::size_t old_size,
                    const std::vector<VertexId>& previous);
  // A point's key tagged by its kind (UAV, site, destination), so that
  // keys of different kinds cannot clash.
  std::uint64_t tagged_key(VertexId v) const;
  // The signature edges of the tree of these vertices: their keys, sorted.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> tree_edges(
      const std::vector<VertexId>& members) const;
};

/// CF's routes on the forest of `instance`, flown from the UAVs of
/// `problem` (the instance's depots in order, at their latest poses; its
/// destinations and terminals parallel the instance's). Sequences and legs
/// carry destination indices of the instance.
std::vector<Route> landing_routes(const Problem& problem, const ConstrainedForest& forest);

/// CF's route of depot `depot` alone, flown from `uav`: the route
/// landing_routes flies for it (the same tree walked in the same order),
/// at the cost of its tree rather than of the whole forest. `adjacency` is
/// the forest's (landing_adjacency). Destination indices of the instance.
Route landing_route(const Uav& uav, const CfPoints& points, const ConstrainedForest& forest,
                    const ForestAdjacency& adjacency, std::size_t depot);
/// CF's route of depot `depot` as landing_route walks it — its order
/// (destination indices of the instance) and its terminal — not flown:
/// the walk of core's cf_routes done on the tree's own vertices, O(T log T)
/// for a tree of T points (incremental/landing_order.cpp).
Route landing_order(const CfPoints& points, const ConstrainedForest& forest,
                    const ForestAdjacency& adjacency, std::size_t depot);
/// Brings `route`, the UAV's fallback as last flown, to the order `seq`
/// (stops at `at`, then `end`), flown with free headings from the UAV's
/// pose as landing_route flies it. When `same_start` (the same pose and
/// radius as last time) the legs before the first changed stop are kept as
/// they were (exactly what flying them gives); when `same_radius`, in the
/// common tail the old legs are taken back once the route falls into step
/// (the arrival heading within 1e-12 rad, as MVA's routes are refreshed,
/// incremental/mva_route.hpp); legs of another radius are never kept.
/// The last leg, to `end`, is always flown.
void refly_fallback(MvaRoute& route, std::vector<VertexId> seq, const std::vector<Point>& at,
                    Point end, const Uav& uav, bool same_start, bool same_radius);
/// Per vertex of the instance, its neighbours in the forest.
ForestAdjacency landing_adjacency(const CfPoints& points, const ConstrainedForest& forest);
/// The vertices of the tree holding `from`, `from` first (over `adjacency`).
std::vector<VertexId> landing_tree(const ForestAdjacency& adjacency, VertexId from);

}  // namespace uavroute
