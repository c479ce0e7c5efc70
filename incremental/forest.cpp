#include "incremental/forest.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {

constexpr Length kInf = std::numeric_limits<Length>::infinity();
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;

}  // namespace

// A triangulation keeps one vertex per location, so co-located points share
// a group; the vertex's info is its group.
struct IncrementalForest::Geometry {
  Delaunay dt;
  std::vector<std::vector<VertexId>> groups;
  std::vector<std::size_t> free_groups;
  std::vector<Delaunay::Vertex_handle> handle;  // per slot
  std::vector<std::size_t> group;               // per slot

  void add(VertexId slot, Point p) {
    const std::size_t before = dt.number_of_vertices();
    const Delaunay::Vertex_handle vh = dt.insert(Kernel::Point_2(p.x, p.y));
    if (dt.number_of_vertices() > before) {
      std::size_t g;
      if (!free_groups.empty()) {
        g = free_groups.back();
        free_groups.pop_back();
      } else {
        g = groups.size();
        groups.emplace_back();
      }
      vh->info() = g;
    }
    if (handle.size() <= slot) {
      handle.resize(slot + 1);
      group.resize(slot + 1);
    }
    handle[slot] = vh;
    group[slot] = vh->info();
    groups[vh->info()].push_back(slot);
  }

  void drop(VertexId slot) {
    auto& members = groups[group[slot]];
    members.erase(std::find(members.begin(), members.end(), slot));
    if (members.empty()) {
      free_groups.push_back(group[slot]);
      dt.remove(handle[slot]);
    }
  }

  // Every slot at the same location or at a Delaunay neighbour's.
  template <typename F>
  void for_each_candidate(VertexId slot, F&& f) const {
    for (VertexId s : groups[group[slot]]) {
      if (s != slot) f(s);
    }
    if (dt.dimension() < 1) return;
    auto c = dt.incident_vertices(handle[slot]);
    const auto start = c;
    if (c == nullptr) return;
    do {
      if (!dt.is_infinite(c)) {
        for (VertexId s : groups[c->info()])
          f(s);
      }
    } while (++c != start);
  }
};

IncrementalForest::IncrementalForest() : geo_(std::make_unique<Geometry>()) {
  slots_.push_back(Slot{{0.0, 0.0}, false, true, kNoVertex, {}});  // the virtual root
  mark_.push_back(0);
}

IncrementalForest::~IncrementalForest() = default;
IncrementalForest::IncrementalForest(IncrementalForest&&) noexcept = default;
IncrementalForest& IncrementalForest::operator=(IncrementalForest&&) noexcept = default;

Length IncrementalForest::weight(VertexId a, VertexId b) const {
  if (a == kRoot || b == kRoot) {
    const VertexId other = a == kRoot ? b : a;
    return slots_[other].uav ? 0.0 : kInf;
  }
  if (slots_[a].uav && slots_[b].uav) return kInf;
  return distance(slots_[a].p, slots_[b].p);
}

void IncrementalForest::next_stamp() {
  if (++stamp_ != 0) return;
  std::fill(mark_.begin(), mark_.end(), 0);  // wrapped: no old mark may look current
  stamp_ = 1;
}

bool IncrementalForest::lighter(const Edge& a, const Edge& b) {
  const bool ra = a.u == kRoot;  // edges are made with u < v, and the root is 0
  const bool rb = b.u == kRoot;
  if (ra != rb) return ra;
  return edge_less(a, b);
}

void IncrementalForest::link(VertexId a, VertexId b) {
  if (a != kRoot && b != kRoot) weight_ += distance(slots_[a].p, slots_[b].p);
  slots_[a].adj.push_back(b);
  slots_[b].adj.push_back(a);
  touched_.push_back(a);
  touched_.push_back(b);
}

void IncrementalForest::unlink(VertexId a, VertexId b) {
  auto drop = [](std::vector<VertexId>& v, VertexId x) {
    const auto it = std::find(v.begin(), v.end(), x);
    *it = v.back();
    v.pop_back();
  };
  drop(slots_[a].adj, b);
  drop(slots_[b].adj, a);
  if (a != kRoot && b != kRoot) weight_ -= distance(slots_[a].p, slots_[b].p);
  touched_.push_back(a);
  touched_.push_back(b);
}

VertexId IncrementalForest::owner(VertexId v) const {
  while (v != kRoot && slots_[v].parent != kRoot)
    v = slots_[v].parent;
  return v;
}

void IncrementalForest::rehang(VertexId start, VertexId new_parent, VertexId top) {
  VertexId cur = start;
  VertexId up = new_parent;
  for (;;) {
    const VertexId next = slots_[cur].parent;
    slots_[cur].parent = up;
    if (cur == top) break;
    up = cur;
    cur = next;
  }
}

void IncrementalForest::offer_edge(VertexId z, VertexId w) {
  const Edge e = edge(z, w);
  if (e.w == kInf) return;
  // The cycle: z's and w's paths up to where they meet.
  next_stamp();
  for (VertexId x = z; x != kNoVertex; x = slots_[x].parent)
    mark_[x] = stamp_;
  VertexId meet = w;
  while (mark_[meet] != stamp_)
    meet = slots_[meet].parent;
  // The heaviest edge (x, parent x) on either side; root edges never qualify.
  VertexId worst = kNoVertex;
  bool worst_on_z_side = false;
  Edge worst_edge{kNoVertex, kNoVertex, -kInf};
  auto scan = [&](VertexId from, bool z_side) {
    for (VertexId x = from; x != meet; x = slots_[x].parent) {
      const Edge up = edge(x, slots_[x].parent);
      if (up.u == kRoot) continue;
      if (worst == kNoVertex || lighter(worst_edge, up)) {
        worst = x;
        worst_edge = up;
        worst_on_z_side = z_side;
      }
    }
  };
  scan(z, true);
  scan(w, false);
  if (worst == kNoVertex || !lighter(e, worst_edge)) return;
  unlink(worst, slots_[worst].parent);
  link(z, w);
  // The piece below `worst` now hangs through the new edge.
  if (worst_on_z_side) {
    rehang(z, w, worst);
  } else {
    rehang(w, z, worst);
  }
}

VertexId IncrementalForest::insert(Point p, bool is_uav) {
  require_finite(p, "position");
  if (!is_uav && uavs_ == 0) {
    throw Error(Errc::infeasible, "uavs", "a destination needs at least one UAV to hang from");
  }
  touched_.clear();
  const VertexId z = slots_.size();
  slots_.push_back(Slot{p, is_uav, true, kNoVertex, {}});
  mark_.push_back(0);
  geo_->add(z, p);
  std::vector<VertexId> cand;
  geo_->for_each_candidate(z, [&](VertexId s) {
    if (weight(z, s) < kInf) cand.push_back(s);
  });
  if (is_uav) {
    slots_[z].parent = kRoot;
    link(kRoot, z);
  } else {
    // Join by the lightest candidate; there is one, since a UAV exists and
    // the triangulation connects every point.
    auto best = std::min_element(cand.begin(), cand.end(), [&](VertexId a, VertexId b) {
      return lighter(edge(z, a), edge(z, b));
    });
    if (best == cand.end()) {
      throw Error(Errc::infeasible, "position", "the new vertex could not be connected");
    }
    slots_[z].parent = *best;
    link(z, *best);
    std::iter_swap(cand.begin(), best);
    cand.erase(cand.begin());
  }
  for (VertexId w : cand)
    offer_edge(z, w);
  (is_uav ? uavs_ : destinations_)++;
  return z;
}

std::vector<Edge> IncrementalForest::piece_candidates(const Pieces& pieces) const {
  // Delaunay neighbours of labelled vertices in another piece.
  std::vector<Edge> cand;
  for (const auto& item : pieces.labelled) {
    // Named copies: lambdas cannot capture structured bindings before C++20
    // compilers caught up (clang 14).
    const VertexId x = item.first;
    const std::size_t lx = item.second;
    if (x == kRoot) continue;
    geo_->for_each_candidate(x, [&](VertexId y) {
      if (!slots_[y].alive || piece_of(pieces, y) == lx) return;
      const Edge e = edge(x, y);
      if (e.w < kInf) cand.push_back(e);
    });
  }
  return cand;
}

void IncrementalForest::drop_vertex(VertexId v) {
  slots_[v].alive = false;
  geo_->drop(v);
  (slots_[v].uav ? uavs_ : destinations_)--;
}

namespace {

// The minimum spanning tree of root + these vertices, from scratch: the
// Delaunay edges of the points (the Euclidean MST lies inside them), no
// UAV–UAV edges, zero-weight root edges to UAVs, Kruskal in edge_less order
// (root edges first among zero weights, as `lighter` orders them).
SpanningTree scratch_tree(const std::vector<IncrementalForest::VertexSpec>& vs,
                          std::size_t slot_count) {
  std::vector<Point> pts;
  pts.reserve(vs.size());
  for (const auto& v : vs)
    pts.push_back(v.p);
  std::vector<Edge> edges;
  for (const Edge& e : delaunay_edges(pts)) {
    if (vs[e.u].uav && vs[e.v].uav) continue;
    edges.push_back(make_edge(vs[e.u].id, vs[e.v].id, e.w));
  }
  for (const auto& v : vs) {
    if (v.uav) edges.push_back(Edge{IncrementalForest::kRoot, v.id, 0.0});
  }
  return kruskal_mst(slot_count, std::move(edges));
}

}  // namespace

IncrementalForest IncrementalForest::build(const std::vector<VertexSpec>& vertices) {
  IncrementalForest f;
  std::size_t slots = 1;
  for (const VertexSpec& v : vertices)
    slots = std::max<std::size_t>(slots, v.id + 1);
  f.slots_.resize(slots);
  f.mark_.assign(slots, 0);
  for (const VertexSpec& v : vertices) {
    Slot& s = f.slots_[v.id];
    if (v.id == kRoot || s.alive)
      throw Error(Errc::invalid_argument, "vertex", "bad or repeated id");
    s = Slot{v.p, v.uav, true, kNoVertex, {}};
    f.geo_->add(v.id, v.p);
    (v.uav ? f.uavs_ : f.destinations_)++;
  }
  if (f.destinations_ > 0 && f.uavs_ == 0) {
    throw Error(Errc::infeasible, "uavs", "destinations need at least one UAV to hang from");
  }
  for (const Edge& e : scratch_tree(vertices, slots).edges)
    f.link(e.u, e.v);
  // Parent pointers towards the root, by a breadth-first search from it.
  std::deque<VertexId> queue{kRoot};
  while (!queue.empty()) {
    const VertexId x = queue.front();
    queue.pop_front();
    for (VertexId y : f.slots_[x].adj) {
      if (y == f.slots_[x].parent) continue;
      f.slots_[y].parent = x;
      queue.push_back(y);
    }
  }
  f.touched_.clear();
  return f;
}

std::vector<VertexId> IncrementalForest::nearby(VertexId v, int rings) const {
  std::vector<VertexId> out{v};
  std::size_t from = 0;
  for (int ring = 0; ring < rings; ++ring) {
    const std::size_t to = out.size();
    for (std::size_t i = from; i < to; ++i) {
      geo_->for_each_candidate(out[i], [&](VertexId w) { out.push_back(w); });
    }
    from = to;
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(from), out.end());
    out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(from), out.end()), out.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  out.erase(std::remove(out.begin(), out.end(), v), out.end());
  return out;
}

SpanningTree IncrementalForest::rebuilt_forest() const {
  std::vector<VertexSpec> vs;
  for (VertexId v = 1; v < slots_.size(); ++v) {
    if (slots_[v].alive) vs.push_back({v, slots_[v].p, slots_[v].uav});
  }
  std::vector<Edge> out;
  for (const Edge& e : scratch_tree(vs, slots_.size()).edges) {
    if (e.u != kRoot) out.push_back(e);
  }
  return make_tree(std::move(out));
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
