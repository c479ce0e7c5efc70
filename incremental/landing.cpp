#include "incremental/landing.hpp"

#include <algorithm>
#include <map>

#include "core/mdmtsp.hpp"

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
    return;
  }
  if (empty()) {
    forest_ = constrained_forest(next.points, {}, stats);
    ++counts_.solved;
  } else {
    // One destination added or removed: the local step, proven on the pairs
    // it can affect; anything else (or a step it cannot prove): the repair.
    const std::vector<VertexId> previous = previous_points(instance_, next);
    if (auto f = constrained_forest_local(next.points, forest_, previous, stats)) {
      forest_ = std::move(*f);
      ++counts_.local;
    } else if (one_added(instance_, next, previous)) {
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
}

bool TreeSignature::operator==(const TreeSignature& o) const {
  return edges == o.edges && site == o.site && pose.x == o.pose.x && pose.y == o.pose.y &&
         pose.heading == o.pose.heading && radius == o.radius;
}

std::vector<char> LandingForest::stale_routes(const std::vector<const Uav*>& uavs) {
  const std::size_t m = instance_.depot_keys.size();
  std::vector<char> stale(m, 1);
  if (empty() || uavs.size() != m) {
    flown_.clear();
    return stale;
  }
  // Keys tagged by kind (depot, site, destination) so that they cannot clash.
  auto key = [&](VertexId v) -> std::uint64_t {
    if (v < m) return instance_.depot_keys[v];
    if (v < 2 * m) return (std::uint64_t{1} << 62) | instance_.terminal_keys[v - m];
    return (std::uint64_t{2} << 62) | instance_.destination_keys[v - 2 * m];
  };
  std::vector<TreeSignature> now(m);
  if (flown_generation_ == generation_ && flown_.size() == m) {
    // The same forest as last time: the same trees, only poses may differ.
    for (std::size_t d = 0; d < m; ++d)
      now[d].edges = flown_[d].edges;
  } else {
    // Each vertex's tree, by its depot.
    const auto& adj = adjacency();
    std::vector<std::size_t> tree(adj.size(), m);
    for (std::size_t d = 0; d < m; ++d) {
      std::vector<VertexId> stack{d};
      tree[d] = d;
      while (!stack.empty()) {
        const VertexId v = stack.back();
        stack.pop_back();
        for (VertexId w : adj[v]) {
          if (tree[w] == m) tree[w] = d, stack.push_back(w);
        }
      }
    }
    for (const Edge& e : forest_.edges) {
      const std::uint64_t a = key(e.u), b = key(e.v);
      now[tree[e.u]].edges.emplace_back(std::min(a, b), std::max(a, b));
    }
    for (std::size_t d = 0; d < m; ++d)
      std::sort(now[d].edges.begin(), now[d].edges.end());
  }
  for (std::size_t d = 0; d < m; ++d) {
    now[d].site = instance_.terminal_keys[forest_.terminal_of[d]];
    now[d].pose = uavs[d]->pose;
    now[d].radius = uavs[d]->turn_radius;
    stale[d] = static_cast<char>(flown_.size() != m || !(flown_[d] == now[d]));
  }
  flown_ = std::move(now);
  flown_generation_ = generation_;
  return stale;
}

const std::vector<std::vector<VertexId>>& LandingForest::adjacency() const {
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

std::vector<std::vector<VertexId>> landing_adjacency(const CfPoints& points,
                                                     const ConstrainedForest& forest) {
  std::vector<std::vector<VertexId>> adj(points.size());
  for (const Edge& e : forest.edges)
    adj[e.u].push_back(e.v), adj[e.v].push_back(e.u);
  return adj;
}

Route landing_route(const Uav& uav, const CfPoints& points, const ConstrainedForest& forest,
                    const std::vector<std::vector<VertexId>>& adjacency, std::size_t depot) {
  // The tree alone as an instance of one depot: its vertices renumbered in
  // their order (depot, terminal, destinations ascending), so its edges keep
  // their order and cf_routes walks the tree exactly as it would in the
  // whole forest.
  const std::size_t m = points.depots.size();
  std::vector<VertexId> members{static_cast<VertexId>(depot)};
  std::vector<char> seen(points.size(), 0);
  seen[depot] = 1;
  for (std::size_t i = 0; i < members.size(); ++i) {
    for (VertexId w : adjacency[members[i]]) {
      if (!seen[w]) seen[w] = 1, members.push_back(w);
    }
  }
  std::sort(members.begin(), members.end());
  std::map<VertexId, VertexId> local;
  Problem sub;
  sub.uavs.push_back(uav);
  std::vector<std::size_t> dest_of;  // sub destination → instance destination
  for (VertexId v : members) {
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
    if (seen[e.u]) tree.edges.push_back(Edge{local[e.u], local[e.v], e.w});
  }
  tree.terminal_of = {0};
  Route r = cf_routes(sub, tree, true).front();
  for (std::size_t& d : r.sequence)
    d = dest_of[d];
  for (Leg& l : r.legs) {
    if (l.to != Leg::kEnd) l.to = dest_of[l.to];
  }
  r.uav = depot;
  r.terminal = forest.terminal_of[depot];
  return r;
}

}  // namespace uavroute
