#include "incremental/landing.hpp"

#include <algorithm>
#include <map>

#include "core/geometry.hpp"
#include "core/mdmtsp.hpp"
#include "incremental/legs.hpp"

namespace uavroute {

namespace {

bool same_points(const std::vector<Point>& a, const std::vector<Point>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](Point p, Point q) { return p.x == q.x && p.y == q.y; });
}

// previous_of for the repair: each point of `next` mapped to the point of
// `before` with the same kind, key and place (kNoVertex otherwise).
std::vector<VertexId> previous_points(const LandingInstance& before, const LandingInstance& next) {
  const std::size_t m0 = before.depot_keys.size(), m1 = next.depot_keys.size();
  std::vector<VertexId> out(next.points.size(), kNoVertex);
  auto match = [&](Point here, Point there, std::size_t was, std::size_t now) {
    if (here.x == there.x && here.y == there.y) out[now] = static_cast<VertexId>(was);
  };
  std::map<VertexId, std::size_t> depots;
  for (std::size_t i = 0; i < m0; ++i)
    depots.emplace(before.depot_keys[i], i);
  for (std::size_t i = 0; i < m1; ++i) {
    const auto it = depots.find(next.depot_keys[i]);
    if (it != depots.end())
      match(next.points.depots[i], before.points.depots[it->second], it->second, i);
  }
  std::map<std::uint64_t, std::size_t> terminals;
  for (std::size_t i = 0; i < before.terminal_keys.size(); ++i)
    terminals.emplace(before.terminal_keys[i], i);
  for (std::size_t i = 0; i < next.terminal_keys.size(); ++i) {
    const auto it = terminals.find(next.terminal_keys[i]);
    if (it != terminals.end()) {
      match(next.points.terminals[i], before.points.terminals[it->second], m0 + it->second, m1 + i);
    }
  }
  // Destinations are sorted by key in both: one merge.
  std::size_t j = 0;
  for (std::size_t i = 0; i < next.destination_keys.size(); ++i) {
    const VertexId k = next.destination_keys[i];
    while (j < before.destination_keys.size() && before.destination_keys[j] < k)
      ++j;
    if (j < before.destination_keys.size() && before.destination_keys[j] == k) {
      match(next.points.destinations[i], before.points.destinations[j], 2 * m0 + j, 2 * m1 + i);
    }
  }
  return out;
}

// Whether `next` is `before` with one destination more and every other
// point where it was.
bool one_added(const LandingInstance& before, const LandingInstance& next,
               const std::vector<VertexId>& previous) {
  const std::size_t m = next.depot_keys.size();
  if (m != before.depot_keys.size() || next.terminal_keys.size() != before.terminal_keys.size() ||
      next.points.size() != before.points.size() + 1) {
    return false;
  }
  const auto fresh = std::count(previous.begin(), previous.end(), kNoVertex);
  const auto fresh_destinations =
      std::count(previous.begin() + static_cast<std::ptrdiff_t>(2 * m), previous.end(), kNoVertex);
  return fresh == 1 && fresh_destinations == 1;
}

}  // namespace

bool LandingInstance::operator==(const LandingInstance& o) const {
  return depot_keys == o.depot_keys && terminal_keys == o.terminal_keys &&
         destination_keys == o.destination_keys && same_points(points.depots, o.points.depots) &&
         same_points(points.terminals, o.points.terminals) &&
         same_points(points.destinations, o.points.destinations);
}

void LandingForest::update(LandingInstance next, CfStats* stats) {
  if (!empty() && next == instance_) return;  // nothing the forest depends on changed
  ++generation_;
  if (next.points.depots.empty()) {
    instance_ = std::move(next);
    forest_ = {};
    index_ = {};
    return;
  }
  if (empty()) {
    forest_ = constrained_forest(next.points, {}, stats);
    ++counts_.solved;
  } else {
    // One destination added or removed: the local step, proven on the pairs
    // it can affect; anything else (or a step it cannot prove): the repair.
    const std::vector<VertexId> previous = previous_points(instance_, next);
    if (auto f = constrained_forest_local(next.points, forest_, previous, index_, stats)) {
      const ConstrainedForest old = std::move(forest_);
      forest_ = std::move(*f);
      note_touched(old, instance_.points.size(), previous);
      ++counts_.local;
    } else if (one_added(instance_, next, previous)) {  // index_ invalid: the step gave up
      // The repair would keep every edge and hang the destination from its
      // nearest point, which the local step has just failed to prove; it
      // then nearly always solves again (docs/incremental.md): solve now.
      forest_ = constrained_forest(next.points, {}, stats);
      ++counts_.solved;
    } else {
      forest_ = constrained_forest_repair(next.points, forest_, previous, {}, stats);
      ++counts_.repaired;
    }
  }
  instance_ = std::move(next);
  // A forest not reached by a local step is indexed now, O(N) beside the
  // solve or the repair, so that the next local step indexes only the
  // trees it changes rather than every tree, twice (after the instance is
  // held: whatever throws here leaves the forest with its instance, and
  // the index unusable).
  if (!index_.indexes(forest_, instance_.points.size())) {
    index_ = cf_local_index(instance_.points, forest_);
  }
}

bool TreeSignature::operator==(const TreeSignature& o) const {
  return edges == o.edges && site == o.site && pose.x == o.pose.x && pose.y == o.pose.y &&
         pose.heading == o.pose.heading && radius == o.radius;
}

void LandingForest::note_touched(const ConstrainedForest& old, std::size_t old_size,
                                 const std::vector<VertexId>& previous) {
  // Both forests' edges are sorted by edge_less, and a local step keeps the
  // previous edges with their lengths under a monotone renumbering, so one
  // merge in the previous numbering pairs the kept edges. An edge left
  // unpaired on either side has its ends touched: every tree whose edges
  // changed holds one of them (a tree that lost edges keeps, on its UAV's
  // side of the first edge it lost, that edge's end). An edge unpaired only
  // because an order differs costs a walk of its tree, nothing more.
  std::vector<VertexId> now_of(old_size, kNoVertex);
  for (VertexId v = 0; v < previous.size(); ++v) {
    if (previous[v] != kNoVertex) now_of[previous[v]] = v;
  }
  touched_.clear();
  const std::vector<Edge>& before = old.edges;
  const std::vector<Edge>& after = forest_.edges;
  std::size_t i = 0, j = 0;
  while (i < before.size() || j < after.size()) {
    Edge mapped{kNoVertex, kNoVertex, 0.0};
    if (j < after.size()) {
      const VertexId a = previous[after[j].u], b = previous[after[j].v];
      if (a == kNoVertex || b == kNoVertex) {  // at a new point
        touched_.push_back(after[j].u), touched_.push_back(after[j].v), ++j;
        continue;
      }
      mapped = make_edge(a, b, after[j].w);
    }
    if (j == after.size() || (i < before.size() && edge_less(before[i], mapped))) {
      for (VertexId v : {before[i].u, before[i].v}) {
        if (now_of[v] != kNoVertex) touched_.push_back(now_of[v]);
      }
      ++i;
    } else if (i == before.size() || edge_less(mapped, before[i])) {
      touched_.push_back(after[j].u), touched_.push_back(after[j].v), ++j;
    } else {
      ++i, ++j;  // kept
    }
  }
  touched_generation_ = generation_;
}

std::uint64_t LandingForest::tagged_key(VertexId v) const {
  const std::size_t m = instance_.depot_keys.size();
  if (v < m) return instance_.depot_keys[v];
  if (v < 2 * m) return (std::uint64_t{1} << 62) | instance_.terminal_keys[v - m];
  return (std::uint64_t{2} << 62) | instance_.destination_keys[v - 2 * m];
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> LandingForest::tree_edges(
    const std::vector<VertexId>& members) const {
  const ForestAdjacency& adj = adjacency();
  std::vector<std::pair<std::uint64_t, std::uint64_t>> out;
  for (VertexId a : members) {
    for (const VertexId* w = adj.begin(a); w != adj.end(a); ++w) {
      if (a > *w) continue;  // each edge once
      const std::uint64_t ka = tagged_key(a), kb = tagged_key(*w);
      out.emplace_back(std::min(ka, kb), std::max(ka, kb));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<char> LandingForest::stale_routes(const std::vector<const Uav*>& uavs) {
  const std::size_t m = instance_.depot_keys.size();
  std::vector<char> stale(m, 3);
  if (empty() || uavs.size() != m) {
    flown_.clear();
    return stale;
  }
  std::vector<TreeSignature> now(m);
  const bool known = flown_.size() == m;
  if (known && flown_generation_ == generation_) {
    // The same forest as last time: the same trees, only poses may differ.
    for (std::size_t d = 0; d < m; ++d)
      now[d].edges = flown_[d].edges;
  } else if (known && flown_generation_ + 1 == generation_ && touched_generation_ == generation_) {
    // One local step since: only the trees at the ends of the edges it
    // changed are walked; the others' edges are as they were.
    for (std::size_t d = 0; d < m; ++d)
      now[d].edges = flown_[d].edges;
    std::vector<char> seen(instance_.points.size(), 0);
    for (VertexId v : touched_) {
      if (seen[v]) continue;
      const std::vector<VertexId> members = landing_tree(adjacency(), v);
      std::size_t depot = m;
      for (VertexId w : members) {
        seen[w] = 1;
        if (w < m) depot = w;
      }
      if (depot < m) now[depot].edges = tree_edges(members);
    }
  } else {
    for (std::size_t d = 0; d < m; ++d)
      now[d].edges = tree_edges(landing_tree(adjacency(), d));
  }
  for (std::size_t d = 0; d < m; ++d) {
    now[d].site = instance_.terminal_keys[forest_.terminal_of[d]];
    now[d].pose = uavs[d]->pose;
    now[d].radius = uavs[d]->turn_radius;
    if (flown_.size() != m) continue;  // 3: nothing known
    const TreeSignature& was = flown_[d];
    const bool same_start = was.pose.x == now[d].pose.x && was.pose.y == now[d].pose.y &&
                            was.pose.heading == now[d].pose.heading && was.radius == now[d].radius;
    stale[d] = was.radius != now[d].radius ? 3 : !same_start ? 2 : (was == now[d] ? 0 : 1);
  }
  flown_ = std::move(now);
  flown_generation_ = generation_;
  return stale;
}

const ForestAdjacency& LandingForest::adjacency() const {
  if (adjacency_generation_ != generation_) {
    adjacency_ = landing_adjacency(instance_.points, forest_);
    adjacency_generation_ = generation_;
  }
  return adjacency_;
}

void LandingForest::rekey(const std::function<VertexId(VertexId)>& fresh) {
  flown_.clear();  // signatures name the old keys: every route counts as stale once
  ++generation_;
  for (VertexId& k : instance_.depot_keys)
    k = fresh(k);
  for (VertexId& k : instance_.destination_keys)
    k = fresh(k);
}

ConstrainedForest LandingForest::rebuilt() const {
  if (empty()) return {};
  return constrained_forest(instance_.points);
}

std::uint64_t LandingForest::terminal_key(std::size_t depot) const {
  return instance_.terminal_keys[forest_.terminal_of[depot]];
}

std::vector<Route> landing_routes(const Problem& problem, const ConstrainedForest& forest) {
  if (problem.uavs.empty()) return {};
  return cf_routes(problem, forest, true);
}

ForestAdjacency landing_adjacency(const CfPoints& points, const ConstrainedForest& forest) {
  ForestAdjacency adj;
  adj.start.assign(points.size() + 1, 0);
  for (const Edge& e : forest.edges)
    ++adj.start[e.u + 1], ++adj.start[e.v + 1];
  for (std::size_t v = 0; v < points.size(); ++v)
    adj.start[v + 1] += adj.start[v];
  adj.item.resize(2 * forest.edges.size());
  adj.edge.resize(2 * forest.edges.size());
  std::vector<std::size_t> fill(adj.start.begin(), adj.start.end() - 1);
  for (std::size_t i = 0; i < forest.edges.size(); ++i) {
    const Edge& e = forest.edges[i];
    adj.edge[fill[e.u]] = i, adj.item[fill[e.u]++] = e.v;
    adj.edge[fill[e.v]] = i, adj.item[fill[e.v]++] = e.u;
  }
  return adj;
}

std::vector<VertexId> landing_tree(const ForestAdjacency& adjacency, VertexId from) {
  // A forest: each vertex but `from` is reached from exactly one neighbour,
  // its parent in this walk, and is the only one not to go back to.
  std::vector<VertexId> members{from}, parent{kNoVertex};
  for (std::size_t i = 0; i < members.size(); ++i) {
    const VertexId v = members[i];
    for (const VertexId* w = adjacency.begin(v); w != adjacency.end(v); ++w) {
      if (*w != parent[i]) members.push_back(*w), parent.push_back(v);
    }
  }
  return members;
}

namespace {

// CF's route of depot `depot` through its tree alone, flown from `uav`
// (with Dubins legs, or straight ones when only the order is wanted). The
// tree as an instance of one depot: its vertices renumbered in their order
// (depot, terminal, destinations ascending), so its edges keep their order
// and cf_routes walks the tree exactly as it would in the whole forest.
Route tree_route(const Uav& uav, const CfPoints& points, const ConstrainedForest& forest,
                 const ForestAdjacency& adjacency, std::size_t depot, bool dubins) {
  const std::size_t m = points.depots.size();
  std::vector<VertexId> members = landing_tree(adjacency, static_cast<VertexId>(depot));
  std::sort(members.begin(), members.end());
  std::vector<VertexId> local(points.size(), kNoVertex);
  Problem sub;
  sub.uavs.push_back(uav);
  std::vector<std::size_t> dest_of;  // sub destination → instance destination
  for (std::size_t i = 0; i < members.size(); ++i) {
    const VertexId v = members[i];
    if (v < m) {
      local[v] = 0;
    } else if (v < 2 * m) {
      local[v] = 1;
      sub.terminals.push_back({{}, points.terminals[v - m]});
    } else {
      local[v] = static_cast<VertexId>(2 + dest_of.size());
      dest_of.push_back(v - 2 * m);
      sub.destinations.push_back({{}, points.destinations[v - 2 * m], 1});
    }
  }
  ConstrainedForest tree;
  for (const Edge& e : forest.edges) {
    if (local[e.u] != kNoVertex) tree.edges.push_back(Edge{local[e.u], local[e.v], e.w});
  }
  tree.terminal_of = {0};
  Route r = cf_routes(sub, tree, dubins).front();
  for (std::size_t& d : r.sequence)
    d = dest_of[d];
  for (Leg& l : r.legs) {
    if (l.to != Leg::kEnd) l.to = dest_of[l.to];
  }
  r.uav = depot;
  r.terminal = forest.terminal_of[depot];
  return r;
}

}  // namespace

Route landing_route(const Uav& uav, const CfPoints& points, const ConstrainedForest& forest,
                    const ForestAdjacency& adjacency, std::size_t depot) {
  return tree_route(uav, points, forest, adjacency, depot, true);
}

void refly_fallback(MvaRoute& route, std::vector<VertexId> seq, const std::vector<Point>& at,
                    Point end, const Uav& uav, bool same_start, bool same_radius) {
  const std::size_t n_new = seq.size(), n_old = route.sequence.size();
  const bool known = route.legs.size() == n_old + 1;
  std::size_t prefix = 0, suffix = 0;
  while (known && same_start && prefix < n_new && prefix < n_old &&
         seq[prefix] == route.sequence[prefix]) {
    ++prefix;
  }
  while (known && same_radius && suffix + prefix < n_new && suffix + prefix < n_old &&
         seq[n_new - 1 - suffix] == route.sequence[n_old - 1 - suffix]) {
    ++suffix;
  }
  std::vector<Leg> old = std::move(route.legs);
  route.legs.assign(old.begin(), old.begin() + static_cast<std::ptrdiff_t>(prefix));
  auto after = [&](std::size_t i) {  // the pose on arriving at stop i
    return Pose{at[i].x, at[i].y, route.legs.back().arrival_heading};
  };
  Pose pose = prefix == 0 ? uav.pose : after(prefix - 1);
  for (std::size_t i = prefix; i < n_new; ++i) {
    route.legs.push_back(fly_free(pose, at[i], uav.turn_radius, seq[i]));
    // In the common tail new stop i is old stop j; from there on, once the
    // arrival heading is the old one, every later leg is the old one.
    if (i + suffix < n_new) continue;
    const std::size_t j = i + n_old - n_new;
    if (std::fabs(wrap_pi(route.legs.back().arrival_heading - old[j].arrival_heading)) < 1e-12) {
      route.legs.insert(route.legs.end(), old.begin() + static_cast<std::ptrdiff_t>(j + 1),
                        old.begin() + static_cast<std::ptrdiff_t>(n_old));
      pose = after(n_new - 1);
      break;
    }
  }
  route.legs.push_back(fly_free(pose, end, uav.turn_radius, kNoVertex));  // the site may be new
  route.sequence = std::move(seq);
  route.length = 0.0;
  for (const Leg& l : route.legs)
    route.length += l.length;
}

}  // namespace uavroute
