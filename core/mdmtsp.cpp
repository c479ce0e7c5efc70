#include "core/mdmtsp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/constrained_forest.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/route_build.hpp"
#include "core/tour.hpp"

namespace uavroute {

namespace {

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

void check_cf_input(const Problem& problem) {
  validate(problem);
  require_some_uav(problem, "cf");
  const std::size_t m = problem.uavs.size();
  if (problem.terminals.size() != m) {
    throw Error(Errc::invalid_argument, "terminals",
                "cf needs one terminal per UAV (" + std::to_string(m) + "), got " +
                    std::to_string(problem.terminals.size()));
  }
  const std::size_t nv = 2 * m + problem.destinations.size();
  if (nv > kCfMaxPoints) {
    throw Error(Errc::limit_exceeded, "destinations",
                "cf accepts at most " + std::to_string(kCfMaxPoints) +
                    " UAVs + terminals + destinations (got " + std::to_string(nv) + ")");
  }
}

// The route of depot d through its tree of `forest` (vertices: depots
// 0 .. m-1, terminals m .. 2m-1, destinations 2m ..): double the tree, drop
// one copy of each edge on the depot–terminal path (leaving an Euler trail
// from the depot to the terminal), walk it, shortcut, end at the terminal.
Route route_through_tree(const Problem& problem, const std::vector<Edge>& forest,
                         const std::vector<std::vector<std::pair<std::size_t, std::size_t>>>& adj,
                         std::size_t d, bool dubins) {
  const std::size_t m = problem.uavs.size();
  const std::size_t nv = adj.size();
  // Parents from the depot, to find its terminal and the path to it.
  std::vector<std::size_t> parent(nv, kNone), parent_edge(nv, 0);
  std::vector<char> seen(nv, 0);
  std::vector<std::size_t> stack{d}, members;
  seen[d] = 1;
  std::size_t term = kNone;
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    members.push_back(v);
    if (v >= m && v < 2 * m) term = v;
    for (const auto& [w, id] : adj[v]) {
      if (seen[w]) continue;
      seen[w] = 1, parent[w] = v, parent_edge[w] = id;
      stack.push_back(w);
    }
  }
  std::vector<char> on_path(forest.size(), 0);
  for (std::size_t v = term; v != d; v = parent[v])
    on_path[parent_edge[v]] = 1;
  std::vector<Edge> trail;
  for (std::size_t v : members) {
    for (const auto& [w, id] : adj[v]) {
      if (v < w) {
        trail.push_back(forest[id]);
        if (!on_path[id]) trail.push_back(forest[id]);
      }
    }
  }
  const Tour walk = euler_shortcut(nv, trail, d);
  std::vector<std::size_t> seq;
  for (VertexId v : walk) {
    if (v >= 2 * m) seq.push_back(v - 2 * m);
  }
  Route r = fly_free_headings(problem, d, std::move(seq), problem.terminals[term - m].at, dubins);
  r.terminal = term - m;
  return r;
}

}  // namespace

std::vector<Route> cf_routes(const Problem& problem, const ConstrainedForest& cf, bool dubins) {
  const std::size_t m = problem.uavs.size();
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(2 * m +
                                                                    problem.destinations.size());
  for (std::size_t i = 0; i < cf.edges.size(); ++i) {
    adj[cf.edges[i].u].emplace_back(cf.edges[i].v, i);
    adj[cf.edges[i].v].emplace_back(cf.edges[i].u, i);
  }
  std::vector<Route> routes;
  routes.reserve(m);
  for (std::size_t d = 0; d < m; ++d)
    routes.push_back(route_through_tree(problem, cf.edges, adj, d, dubins));
  return routes;
}

Solution solve_cf(const Problem& problem) {
  check_cf_input(problem);
  // Vertices: depots 0 .. m-1, terminals m .. 2m-1, destinations 2m .. .
  CfPoints points;
  for (const Uav& u : problem.uavs)
    points.depots.push_back(u.pose.point());
  for (const Terminal& t : problem.terminals)
    points.terminals.push_back(t.at);
  points.destinations = destination_points(problem);
  const ConstrainedForest cf = constrained_forest(points);
  Solution s;
  s.algorithm = "cf";
  s.routes = cf_routes(problem, cf, false);
  s.cost = total_length(s.routes);
  s.lower_bound = cf.weight;
  return s;
}

}  // namespace uavroute
