#include "core/routing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <numeric>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/held_karp.hpp"
#include "core/tour.hpp"

namespace uavroute {

namespace {

std::vector<Point> destination_points(const Problem& p) {
  std::vector<Point> out;
  out.reserve(p.destinations.size());
  for (const auto& d : p.destinations)
    out.push_back(d.at);
  return out;
}

void require_one_uav(const Problem& p, const char* algorithm) {
  if (p.uavs.size() != 1) {
    throw Error(Errc::invalid_argument, "uavs",
                std::string(algorithm) + " plans exactly one UAV (got " +
                    std::to_string(p.uavs.size()) + ")");
  }
}

void require_some_uav(const Problem& p, const char* algorithm) {
  if (p.uavs.empty()) {
    throw Error(Errc::invalid_argument, "uavs", std::string(algorithm) + " needs at least one UAV");
  }
}

Length sum_lengths(const std::vector<Route>& routes) {
  Length total = 0.0;
  for (const Route& r : routes)
    total += r.length;
  return total;
}

// A lower bound on a path start → (all of `points`) → end, Euclidean: add
// the edge end → start to make a tour over {start, points, end}, whose
// Held–Karp bound then bounds path + |end − start|. Beyond a few thousand
// vertices the O(n²)-per-iteration ascent is too slow, and the spanning
// tree of the points (which every such path contains) is the bound.
Length path_lower_bound(Point start, const std::vector<Point>& points, Point end,
                        Length known_path) {
  std::vector<Point> all{start};
  all.insert(all.end(), points.begin(), points.end());
  all.push_back(end);
  const Length closing = distance(end, start);
  if (all.size() > 3000) return euclidean_mst(all).weight;
  const CostFn cost = [&](VertexId a, VertexId b) { return distance(all[a], all[b]); };
  const std::size_t n = all.size();
  const int iterations = static_cast<int>(
      std::clamp<double>(2.5e7 / (static_cast<double>(n) * static_cast<double>(n)), 30, 1000));
  const auto hk = held_karp_bound(n, cost, known_path + closing, iterations);
  return std::max(0.0, hk.bound - closing);
}

Solution single_tour(const Problem& problem, const char* name, bool christofides) {
  validate(problem);
  require_one_uav(problem, name);
  const Uav& u = problem.uavs[0];
  std::vector<Point> pts{u.pose.point()};
  const auto dests = destination_points(problem);
  pts.insert(pts.end(), dests.begin(), dests.end());
  const Tour tour = christofides ? christofides_tour(pts, 0) : double_tree_tour(pts, 0);
  std::vector<std::size_t> seq;
  for (std::size_t i = 1; i < tour.size(); ++i)
    seq.push_back(tour[i] - 1);
  Solution s;
  s.algorithm = name;
  s.routes.push_back(fly_free_headings(problem, 0, seq, u.home_pose().point(), false));
  s.cost = sum_lengths(s.routes);
  s.lower_bound = path_lower_bound(u.pose.point(), dests, u.home_pose().point(), s.cost);
  return s;
}

}  // namespace

Length held_karp_path_bound(Point start, const std::vector<Point>& points, Point end,
                            Length known) {
  return path_lower_bound(start, points, end, known);
}

Route fly_free_headings(const Problem& problem, std::size_t uav, std::vector<std::size_t> sequence,
                        Point end, bool dubins) {
  const Uav& u = problem.uavs[uav];
  Route route;
  route.uav = uav;
  route.sequence = std::move(sequence);
  Pose pose = u.pose;
  auto fly_to = [&](Point target, std::size_t to) {
    Leg leg;
    leg.to = to;
    if (dubins && u.turn_radius > 0.0) {
      const DubinsPath path = dubins_to_point(pose, target, u.turn_radius);
      leg.word = path.word();
      leg.length = path.length();
      pose = {target.x, target.y, path.end().heading};  // the end, without rounding
    } else {
      leg.word = DubinsWord::S;
      leg.length = distance(pose.point(), target);
      // A zero-length leg keeps the heading it had.
      if (leg.length > 0.0) pose.heading = mod2pi(std::atan2(target.y - pose.y, target.x - pose.x));
      pose.x = target.x;
      pose.y = target.y;
    }
    leg.arrival_heading = pose.heading;
    route.length += leg.length;
    route.legs.push_back(leg);
  };
  for (std::size_t d : route.sequence)
    fly_to(problem.destinations[d].at, d);
  fly_to(end, Leg::kEnd);
  return route;
}

Solution solve_double_tree(const Problem& problem) {
  return single_tour(problem, "double-tree", false);
}

Solution solve_christofides(const Problem& problem) {
  return single_tour(problem, "christofides", true);
}

// ---------------------------------------------------------------------------
// RAP(1): the alternating algorithm (Savla, Frazzoli & Bullo). Take a short
// Euclidean tour; fix the heading at odd positions to the outgoing edge and
// at even positions to the incoming edge, so every other edge is flown
// straight; join consecutive poses by shortest Dubins paths.
Solution solve_alternating(const Problem& problem) {
  validate(problem);
  require_one_uav(problem, "alternating");
  const Uav& u = problem.uavs[0];
  const auto dests = destination_points(problem);
  std::vector<Point> pts{u.pose.point()};
  pts.insert(pts.end(), dests.begin(), dests.end());
  const CostFn cost = [&](VertexId a, VertexId b) { return distance(pts[a], pts[b]); };
  Tour tour = christofides_tour(pts, 0);
  const Tour dt = double_tree_tour(pts, 0);
  if (tour_length(dt, cost) < tour_length(tour, cost)) tour = dt;
  const Point home = u.home_pose().point();
  // q[0] = start, q[1..n] the destinations in tour order, q[n+1] = home.
  std::vector<Point> q;
  for (VertexId v : tour)
    q.push_back(pts[v]);
  q.push_back(home);
  const std::size_t n = dests.size();
  std::vector<Angle> heading(n + 1, u.pose.heading);
  auto direction = [&](std::size_t a, std::size_t b, Angle fallback) {
    const double dx = q[b].x - q[a].x;
    const double dy = q[b].y - q[a].y;
    return (dx == 0.0 && dy == 0.0) ? fallback : mod2pi(std::atan2(dy, dx));
  };
  for (std::size_t k = 1; k <= n; ++k) {
    heading[k] =
        (k % 2 == 1) ? direction(k, k + 1, heading[k - 1]) : direction(k - 1, k, heading[k - 1]);
  }
  Solution s;
  s.algorithm = "alternating";
  Route route;
  route.uav = 0;
  Pose pose = u.pose;
  for (std::size_t k = 1; k <= n; ++k) {
    const std::size_t d = tour[k] - 1;
    route.sequence.push_back(d);
    const Pose goal{q[k].x, q[k].y, heading[k]};
    Leg leg;
    leg.to = d;
    if (u.turn_radius > 0.0) {
      const DubinsPath path = dubins_shortest(pose, goal, u.turn_radius);
      leg.word = path.word();
      leg.length = path.length();
    } else {
      leg.word = DubinsWord::S;
      leg.length = distance(pose.point(), goal.point());
    }
    leg.arrival_heading = goal.heading;
    pose = goal;
    route.length += leg.length;
    route.legs.push_back(leg);
  }
  // Home with a free arrival heading, as in algorithm S.
  Leg last;
  if (u.turn_radius > 0.0) {
    const DubinsPath path = dubins_to_point(pose, home, u.turn_radius);
    last.word = path.word();
    last.length = path.length();
    last.arrival_heading = path.end().heading;
  } else {
    last.length = distance(pose.point(), home);
    last.arrival_heading = direction(n, n + 1, pose.heading);
  }
  route.length += last.length;
  route.legs.push_back(last);
  s.routes.push_back(std::move(route));
  s.cost = sum_lengths(s.routes);
  // Dubins lengths are at least Euclidean ones: the Euclidean bound holds.
  s.lower_bound = path_lower_bound(u.pose.point(), dests, home, s.cost);
  return s;
}

namespace {

// One route per UAV that holds destinations in `forest` (vertices: UAVs
// 0 .. m-1, destinations m .. m+n-1): its tree doubled and shortcut, i.e.
// the preorder from the UAV, flown back home.
std::vector<Route> routes_from_forest(const Problem& problem, const std::vector<Edge>& forest,
                                      bool dubins) {
  const std::size_t m = problem.uavs.size();
  std::vector<Route> routes;
  for (std::size_t u = 0; u < m; ++u) {
    const Tour order = tree_preorder(m + problem.destinations.size(), forest, u);
    if (order.size() <= 1) continue;  // no destinations: it does not fly
    std::vector<std::size_t> seq;
    for (std::size_t i = 1; i < order.size(); ++i)
      seq.push_back(order[i] - m);
    routes.push_back(
        fly_free_headings(problem, u, std::move(seq), problem.uavs[u].home_pose().point(), dubins));
  }
  return routes;
}

}  // namespace

// ---------------------------------------------------------------------------
// RAP(m): algorithm MVA.
SpanningTree mva_forest(const std::vector<Point>& uavs, const std::vector<Point>& destinations) {
  const std::size_t m = uavs.size();
  std::vector<Point> all = uavs;
  all.insert(all.end(), destinations.begin(), destinations.end());
  // The forest is the MST of the graph with zero-cost UAV–UAV edges. Every
  // edge of it is a Gabriel edge of the points (a point inside its diametral
  // disk would close a cycle on which it is the heaviest), hence a Delaunay
  // edge: Kruskal over the Delaunay edges plus the zero edges suffices.
  std::vector<Edge> edges = delaunay_edges(all);
  for (VertexId u = 1; u < m; ++u)
    edges.push_back(Edge{0, u, 0.0});
  const SpanningTree t = kruskal_mst(all.size(), std::move(edges));
  std::vector<Edge> forest;
  for (const Edge& e : t.edges) {
    if (e.v >= m) forest.push_back(e);  // drop the root's (UAV–UAV) edges
  }
  return make_tree(std::move(forest));
}

Solution solve_mva(const Problem& problem) {
  validate(problem);
  require_some_uav(problem, "mva");
  std::vector<Point> starts;
  for (const Uav& u : problem.uavs)
    starts.push_back(u.pose.point());
  const auto dests = destination_points(problem);
  const SpanningTree forest = mva_forest(starts, dests);
  Solution s;
  s.algorithm = "mva";
  s.routes = routes_from_forest(problem, forest.edges, true);
  s.cost = sum_lengths(s.routes);
  s.lower_bound = forest.weight;
  return s;
}

// ---------------------------------------------------------------------------
// GMTSP: algorithm CT.
Solution solve_ct(const Problem& problem) {
  validate(problem);
  require_some_uav(problem, "ct");
  if (!problem.max_uavs || *problem.max_uavs == 0) {
    throw Error(Errc::invalid_argument, "max_uavs", "ct needs max_uavs >= 1");
  }
  const std::size_t m = problem.uavs.size();
  const std::size_t n = problem.destinations.size();
  const std::size_t p = *problem.max_uavs;
  Solution s;
  s.algorithm = "ct";
  if (n == 0) return s;
  const auto dests = destination_points(problem);
  // The UAVs contracted into one root: each destination's root edge is its
  // cheapest edge to any UAV.
  std::vector<Length> root_cost(n, std::numeric_limits<Length>::infinity());
  std::vector<std::size_t> root_uav(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    for (std::size_t u = 0; u < m; ++u) {
      const Length c = distance(problem.uavs[u].pose.point(), dests[v]);
      if (c < root_cost[v]) root_cost[v] = c, root_uav[v] = u;
    }
  }
  // Start: the destinations' MST plus the cheapest root edge.
  std::vector<Edge> tree = euclidean_mst(dests).edges;
  std::vector<char> at_root(n, 0);
  at_root[static_cast<std::size_t>(std::min_element(root_cost.begin(), root_cost.end()) -
                                   root_cost.begin())] = 1;
  // Exchange (Glover & Klingman; Gabow): adding root edge (root, v) closes a
  // cycle through the root; dropping the heaviest non-root edge on it keeps
  // a tree with root degree one higher. Take the best gain while positive.
  for (std::size_t degree = 1; degree < p; ++degree) {
    // heaviest[v]: the heaviest tree edge between v and the root (index in
    // `tree`), by one traversal from the root's children.
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(n);
    for (std::size_t i = 0; i < tree.size(); ++i) {
      adj[tree[i].u].emplace_back(tree[i].v, i);
      adj[tree[i].v].emplace_back(tree[i].u, i);
    }
    std::vector<std::size_t> heaviest(n, static_cast<std::size_t>(-1));
    std::vector<char> seen(n, 0);
    std::vector<std::size_t> stack;
    for (std::size_t v = 0; v < n; ++v) {
      if (at_root[v]) seen[v] = 1, stack.push_back(v);
    }
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (const auto& [w, id] : adj[v]) {
        if (seen[w]) continue;
        seen[w] = 1;
        const std::size_t up = heaviest[v];
        heaviest[w] = (up == static_cast<std::size_t>(-1) || tree[id].w > tree[up].w) ? id : up;
        stack.push_back(w);
      }
    }
    double best_gain = 0.0;
    std::size_t best_v = static_cast<std::size_t>(-1);
    for (std::size_t v = 0; v < n; ++v) {
      if (at_root[v] || heaviest[v] == static_cast<std::size_t>(-1)) continue;
      const double gain = tree[heaviest[v]].w - root_cost[v];
      if (gain > best_gain) best_gain = gain, best_v = v;
    }
    if (best_v == static_cast<std::size_t>(-1)) break;  // no exchange lowers the weight
    tree.erase(tree.begin() + static_cast<std::ptrdiff_t>(heaviest[best_v]));
    at_root[best_v] = 1;
  }
  // Drop the root: each root child's subtree joins the UAV of its root edge.
  // Vertices: UAVs 0 .. m-1, destinations m .. m+n-1.
  std::vector<Edge> forest;
  Length weight = 0.0;
  for (const Edge& e : tree) {
    forest.push_back(make_edge(m + e.u, m + e.v, e.w));
    weight += e.w;
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (at_root[v]) {
      forest.push_back(make_edge(root_uav[v], m + v, root_cost[v]));
      weight += root_cost[v];
    }
  }
  s.routes = routes_from_forest(problem, forest, false);
  s.cost = sum_lengths(s.routes);
  s.lower_bound = weight;
  return s;
}

// ---------------------------------------------------------------------------
// SDTSP: Rao's transformation.
Solution solve_sdtsp(const Problem& problem) {
  validate(problem);
  require_some_uav(problem, "sdtsp");
  const std::size_t m = problem.uavs.size();
  const std::size_t n = problem.destinations.size();
  const Point depot = problem.uavs[0].pose.point();
  for (std::size_t u = 1; u < m; ++u) {
    if (!(problem.uavs[u].pose.point() == depot)) {
      throw Error(Errc::invalid_argument, "uavs[" + std::to_string(u) + "]",
                  "sdtsp has one depot: every UAV must start where uavs[0] does");
    }
  }
  Solution s;
  s.algorithm = "sdtsp";
  if (n == 0) return s;
  // UAVs in increasing fixed cost: copy i of the depot stands for the i-th.
  std::vector<std::size_t> by_cost(m);
  std::iota(by_cost.begin(), by_cost.end(), std::size_t{0});
  std::stable_sort(by_cost.begin(), by_cost.end(), [&](std::size_t a, std::size_t b) {
    return problem.uavs[a].fixed_cost < problem.uavs[b].fixed_cost;
  });
  const auto dests = destination_points(problem);
  // Rao's transformation. Vertices: depot copies 0 .. m-1 (copy i stands
  // for the i-th cheapest UAV), destinations m .. m+n-1. Copies are 0 apart;
  // copy i to a destination costs the depot's distance plus C_i / 2. A tour
  // alternates copies and runs of destinations; each run is one UAV's tour
  // and pays half a fixed cost at each of its two (distinct) end copies.
  // With equal fixed costs the transformed costs are metric and the
  // transformed optimum is the SDTSP optimum; with unequal ones a run
  // between copies i and j pays (C_i + C_j)/2, at most (C_1 − C_0)/2 more
  // than the cheapest UAV alone (docs/algorithms.md).
  const CostFn cost = [&](VertexId a, VertexId b) {
    if (a < m && b < m) return 0.0;
    if (a < m) return distance(depot, dests[b - m]) + problem.uavs[by_cost[a]].fixed_cost / 2.0;
    if (b < m) return distance(depot, dests[a - m]) + problem.uavs[by_cost[b]].fixed_cost / 2.0;
    return distance(dests[a - m], dests[b - m]);
  };
  const std::size_t total = m + n;
  const Tour tour = christofides_tour(total, cost, 0);
  // Split the tour at the copies: every non-empty run is one route; runs go
  // to UAVs in increasing fixed cost (no worse than what the tour paid).
  std::vector<std::vector<std::size_t>> runs(1);
  for (std::size_t i = 1; i < tour.size(); ++i) {
    if (tour[i] < m) {
      runs.emplace_back();
    } else {
      runs.back().push_back(tour[i] - m);
    }
  }
  std::size_t next = 0;
  Length fixed = 0.0;
  for (auto& run : runs) {
    if (run.empty()) continue;
    const std::size_t u = by_cost[next++];
    fixed += problem.uavs[u].fixed_cost;
    s.routes.push_back(fly_free_headings(problem, u, std::move(run), depot, false));
  }
  s.cost = sum_lengths(s.routes) + fixed;
  // Merging two tours at the depot never lengthens them (triangle
  // inequality) and saves a fixed cost, so some optimum flies one UAV, the
  // cheapest: OPT = TSP(depot ∪ destinations) + C_0, bounded by Held–Karp.
  s.lower_bound =
      path_lower_bound(depot, dests, depot, s.cost) + problem.uavs[by_cost[0]].fixed_cost;
  return s;
}

// ---------------------------------------------------------------------------
// MDMTSP: algorithm CF.
namespace {

// A graphic matroid on the edges of the complete graph after identifying
// some vertices (`klass[v]` is v's vertex in the contracted graph).
struct ContractedForest {
  std::vector<std::size_t> klass;
  std::size_t classes;
};

// For the current set I (edges with in_set), per matroid: which classes are
// connected, and the tree path between two classes, for circuits.
struct ForestIndex {
  std::vector<std::size_t> component, parent_edge, parent, depth;
};

ForestIndex index_forest(const ContractedForest& mat, const std::vector<Edge>& edges,
                         const std::vector<char>& in_set) {
  const std::size_t c = mat.classes;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(c);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (!in_set[i]) continue;
    const std::size_t a = mat.klass[edges[i].u];
    const std::size_t b = mat.klass[edges[i].v];
    adj[a].emplace_back(b, i);
    adj[b].emplace_back(a, i);
  }
  const std::size_t none = static_cast<std::size_t>(-1);
  ForestIndex f{std::vector<std::size_t>(c, none), std::vector<std::size_t>(c, none),
                std::vector<std::size_t>(c, none), std::vector<std::size_t>(c, 0)};
  for (std::size_t root = 0; root < c; ++root) {
    if (f.component[root] != none) continue;
    f.component[root] = root;
    std::vector<std::size_t> stack{root};
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (const auto& [w, id] : adj[v]) {
        if (f.component[w] != none) continue;
        f.component[w] = root;
        f.parent[w] = v;
        f.parent_edge[w] = id;
        f.depth[w] = f.depth[v] + 1;
        stack.push_back(w);
      }
    }
  }
  return f;
}

// The edges of I on the tree path between classes a and b (same component).
void circuit(const ForestIndex& f, std::size_t a, std::size_t b, std::vector<std::size_t>& out) {
  out.clear();
  while (a != b) {
    if (f.depth[a] >= f.depth[b]) {
      out.push_back(f.parent_edge[a]);
      a = f.parent[a];
    } else {
      out.push_back(f.parent_edge[b]);
      b = f.parent[b];
    }
  }
}

}  // namespace

Solution solve_cf(const Problem& problem) {
  validate(problem);
  require_some_uav(problem, "cf");
  const std::size_t m = problem.uavs.size();
  if (problem.terminals.size() != m) {
    throw Error(Errc::invalid_argument, "terminals",
                "cf needs one terminal per UAV (" + std::to_string(m) + "), got " +
                    std::to_string(problem.terminals.size()));
  }
  const std::size_t n = problem.destinations.size();
  const std::size_t nv = 2 * m + n;
  if (nv > kCfMaxVertices) {
    throw Error(Errc::limit_exceeded, "destinations",
                "cf accepts at most " + std::to_string(kCfMaxVertices) +
                    " UAVs + terminals + destinations (got " + std::to_string(nv) + ")");
  }
  // Vertices: depots 0 .. m-1, terminals m .. 2m-1, destinations 2m .. .
  std::vector<Point> pt;
  for (const Uav& u : problem.uavs)
    pt.push_back(u.pose.point());
  for (const Terminal& t : problem.terminals)
    pt.push_back(t.at);
  for (const Destination& d : problem.destinations)
    pt.push_back(d.at);
  auto is_depot = [&](std::size_t v) { return v < m; };
  auto is_terminal = [&](std::size_t v) { return v >= m && v < 2 * m; };
  // Ground set: all edges but depot–depot and terminal–terminal (loops in
  // one of the two contractions, so never in a common independent set).
  std::vector<Edge> edges;
  for (std::size_t a = 0; a < nv; ++a) {
    for (std::size_t b = a + 1; b < nv; ++b) {
      if ((is_depot(a) && is_depot(b)) || (is_terminal(a) && is_terminal(b))) continue;
      edges.push_back(Edge{a, b, distance(pt[a], pt[b])});
    }
  }
  // M1: the graphic matroid with the depots identified; M2: terminals.
  ContractedForest m1{std::vector<std::size_t>(nv), nv - m + 1};
  ContractedForest m2{std::vector<std::size_t>(nv), nv - m + 1};
  for (std::size_t v = 0; v < nv; ++v) {
    m1.klass[v] = is_depot(v) ? 0 : v - m + 1;
    m2.klass[v] = is_terminal(v) ? 0 : (v < m ? v + 1 : v - m + 1);
  }
  // Weighted matroid intersection (Edmonds; shortest augmenting paths as in
  // Schrijver, Thm 41.7): after k augmentations I is a maximum-weight common
  // independent set of size k under weights C − w, i.e. a minimum-weight one.
  // Integer weights keep the shortest-path computations exact.
  double max_w = 1.0;
  for (const Edge& e : edges)
    max_w = std::max(max_w, e.w);
  const std::size_t ne = edges.size();
  std::vector<std::int64_t> gain(ne);
  for (std::size_t i = 0; i < ne; ++i) {
    gain[i] = (std::int64_t{1} << 40) - std::llround(edges[i].w / max_w * 1e9);
  }
  std::vector<char> in_set(ne, 0);
  const std::size_t rank = n + m;
  std::vector<std::vector<std::size_t>> arcs(ne);
  std::vector<std::size_t> circ;
  for (std::size_t round = 0; round < rank; ++round) {
    const ForestIndex f1 = index_forest(m1, edges, in_set);
    const ForestIndex f2 = index_forest(m2, edges, in_set);
    for (auto& a : arcs)
      a.clear();
    std::vector<char> source(ne, 0), sink(ne, 0);
    for (std::size_t z = 0; z < ne; ++z) {
      if (in_set[z]) continue;
      const std::size_t a1 = m1.klass[edges[z].u], b1 = m1.klass[edges[z].v];
      if (f1.component[a1] != f1.component[b1]) {
        source[z] = 1;  // I + z is independent in M1
      } else {
        circuit(f1, a1, b1, circ);  // I − y + z ∈ M1 for y on the circuit: arc y → z
        for (std::size_t y : circ)
          arcs[y].push_back(z);
      }
      const std::size_t a2 = m2.klass[edges[z].u], b2 = m2.klass[edges[z].v];
      if (f2.component[a2] != f2.component[b2]) {
        sink[z] = 1;  // I + z is independent in M2
      } else {
        circuit(f2, a2, b2, circ);  // I − y + z ∈ M2: arc z → y
        for (std::size_t y : circ)
          arcs[z].push_back(y);
      }
    }
    // Shortest path from a source to a sink; node lengths −gain outside I,
    // +gain inside; ties by fewer arcs. Queue-based Bellman–Ford (no
    // negative cycles exist at an extreme set).
    const std::int64_t inf = std::numeric_limits<std::int64_t>::max();
    std::vector<std::int64_t> dist(ne, inf);
    std::vector<std::size_t> hops(ne, 0), prev(ne, static_cast<std::size_t>(-1));
    std::vector<char> queued(ne, 0);
    std::deque<std::size_t> queue;
    for (std::size_t z = 0; z < ne; ++z) {
      if (source[z]) dist[z] = -gain[z], queue.push_back(z), queued[z] = 1;
    }
    while (!queue.empty()) {
      const std::size_t x = queue.front();
      queue.pop_front();
      queued[x] = 0;
      for (std::size_t y : arcs[x]) {
        const std::int64_t d = dist[x] + (in_set[y] ? gain[y] : -gain[y]);
        if (d < dist[y] || (d == dist[y] && hops[x] + 1 < hops[y])) {
          dist[y] = d;
          hops[y] = hops[x] + 1;
          prev[y] = x;
          if (!queued[y]) queued[y] = 1, queue.push_back(y);
        }
      }
    }
    std::size_t end = static_cast<std::size_t>(-1);
    for (std::size_t z = 0; z < ne; ++z) {
      if (!sink[z] || dist[z] == inf) continue;
      if (end == static_cast<std::size_t>(-1) || dist[z] < dist[end] ||
          (dist[z] == dist[end] && hops[z] < hops[end])) {
        end = z;
      }
    }
    if (end == static_cast<std::size_t>(-1)) {
      throw Error(Errc::infeasible, "terminals", "no forest pairs every depot with a terminal");
    }
    for (std::size_t x = end; x != static_cast<std::size_t>(-1); x = prev[x])
      in_set[x] ^= 1;
  }
  // Each tree holds one depot and one terminal. Its depot-to-terminal walk:
  // double the tree, drop one copy of each edge on the depot–terminal path
  // (leaving an Euler trail from depot to terminal), walk it, shortcut, and
  // finish at the terminal.
  std::vector<Edge> forest;
  Length weight = 0.0;
  for (std::size_t i = 0; i < ne; ++i) {
    if (in_set[i]) forest.push_back(edges[i]), weight += edges[i].w;
  }
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(nv);
  for (std::size_t i = 0; i < forest.size(); ++i) {
    adj[forest[i].u].emplace_back(forest[i].v, i);
    adj[forest[i].v].emplace_back(forest[i].u, i);
  }
  Solution s;
  s.algorithm = "cf";
  for (std::size_t d = 0; d < m; ++d) {
    // Parents from the depot, to find its terminal and the path to it.
    std::vector<std::size_t> parent(nv, static_cast<std::size_t>(-1)), parent_edge(nv, 0);
    std::vector<char> seen(nv, 0);
    std::vector<std::size_t> stack{d}, members;
    seen[d] = 1;
    std::size_t term = static_cast<std::size_t>(-1);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      members.push_back(v);
      if (is_terminal(v)) term = v;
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
    Route r = fly_free_headings(problem, d, std::move(seq), pt[term], false);
    r.terminal = term - m;
    s.routes.push_back(std::move(r));
  }
  s.cost = sum_lengths(s.routes);
  s.lower_bound = weight;
  return s;
}

}  // namespace uavroute

// ---------------------------------------------------------------------------
// The best routes uavroute knows (beyond the chapter's guarantees).
#include "core/headings.hpp"
#include "core/local_search.hpp"

namespace uavroute {

namespace {

// The alternating algorithm's headings for a visiting order: outgoing edge
// at odd positions (1-based), incoming edge at even ones.
std::vector<std::vector<Angle>> alternating_headings(Point start, const std::vector<Point>& pts,
                                                     Point end) {
  std::vector<Point> q{start};
  q.insert(q.end(), pts.begin(), pts.end());
  q.push_back(end);
  std::vector<std::vector<Angle>> out(pts.size());
  for (std::size_t k = 1; k <= pts.size(); ++k) {
    const Point a = (k % 2 == 1) ? q[k] : q[k - 1];
    const Point b = (k % 2 == 1) ? q[k + 1] : q[k];
    if (!(a == b)) out[k - 1].push_back(mod2pi(std::atan2(b.y - a.y, b.x - a.x)));
  }
  return out;
}

// A route for UAV u through `seq` to `end`: headings by DP with the
// alternating headings among the candidates (so never longer than them).
Route build_route(const Problem& problem, std::size_t u, std::vector<std::size_t> seq, Point end,
                  int k, double dubins_ms = 50.0) {
  const Uav& uav = problem.uavs[u];
  if (uav.turn_radius <= 0.0) return fly_free_headings(problem, u, seq, end, false);
  std::vector<Point> pts;
  for (std::size_t d : seq)
    pts.push_back(problem.destinations[d].at);
  HeadingPlan plan = plan_headings(uav.pose, pts, end, uav.turn_radius, k,
                                   alternating_headings(uav.pose.point(), pts, end));
  // Where the turning radius matters (legs of a few radii on average),
  // moves are judged again by real flight lengths; that order is kept only
  // if its planned flight is the shorter.
  if (!pts.empty() && pts.size() <= 150) {
    double euclid = 0.0;
    Point at = uav.pose.point();
    for (const Point& q : pts)
      euclid += distance(at, q), at = q;
    if (euclid / static_cast<double>(pts.size()) < 4.0 * uav.turn_radius) {
      LocalSearchOptions o;
      o.time_limit_ms = dubins_ms;
      const auto order = improve_order_dubins(uav.pose, pts, end, uav.turn_radius, o);
      std::vector<std::size_t> s2;
      std::vector<Point> p2;
      for (std::size_t i : order)
        s2.push_back(seq[i]), p2.push_back(pts[i]);
      HeadingPlan other = plan_headings(uav.pose, p2, end, uav.turn_radius, k,
                                        alternating_headings(uav.pose.point(), p2, end));
      if (other.length < plan.length) {
        plan = std::move(other);
        seq = std::move(s2);
      }
    }
  }
  Route r;
  r.uav = u;
  r.sequence = seq;
  for (std::size_t i = 0; i < plan.legs.size(); ++i) {
    Leg leg;
    leg.to = i < seq.size() ? seq[i] : Leg::kEnd;
    leg.word = plan.legs[i].word();
    leg.length = plan.legs[i].length();
    leg.arrival_heading = i < seq.size() ? plan.headings[i] : plan.legs[i].end().heading;
    r.length += leg.length;
    r.legs.push_back(leg);
  }
  return r;
}

// The visiting order improved by 2-opt/Or-opt on the path start → seq → end.
std::vector<std::size_t> improve_sequence(const Problem& problem, std::size_t u,
                                          const std::vector<std::size_t>& seq, Point end,
                                          double ms) {
  std::vector<Point> stops;
  for (std::size_t d : seq)
    stops.push_back(problem.destinations[d].at);
  LocalSearchOptions o;
  o.time_limit_ms = ms;
  std::vector<std::size_t> out;
  for (std::size_t i : improve_order(problem.uavs[u].pose.point(), stops, end, o))
    out.push_back(seq[i]);
  return out;
}

}  // namespace

Solution solve_best(const Problem& problem, const BestOptions& options) {
  validate(problem);
  require_some_uav(problem, "best");
  Solution s;
  s.algorithm = "best";
  if (problem.uavs.size() == 1) {
    const Uav& u = problem.uavs[0];
    const auto dests = destination_points(problem);
    const Point home = u.home_pose().point();
    std::vector<Point> pts{u.pose.point()};
    pts.insert(pts.end(), dests.begin(), dests.end());
    const CostFn cost = [&](VertexId a, VertexId b) { return distance(pts[a], pts[b]); };
    Tour tour = christofides_tour(pts, 0);
    LocalSearchOptions o;
    o.time_limit_ms = options.search_ms;
    std::vector<std::size_t> seq;
    if (home == u.pose.point()) {
      tour = improve_tour(pts, tour, o);
      for (std::size_t i = 1; i < tour.size(); ++i)
        seq.push_back(tour[i] - 1);
    } else {
      for (std::size_t i = 1; i < tour.size(); ++i)
        seq.push_back(tour[i] - 1);
      seq = improve_sequence(problem, 0, seq, home, options.search_ms);
    }
    s.routes.push_back(build_route(problem, 0, seq, home, options.headings));
    // Never worse than the chapter's algorithm for one Dubins vehicle.
    const Solution alt = solve_alternating(problem);
    if (alt.cost < s.routes[0].length) s.routes[0] = alt.routes[0];
    s.cost = sum_lengths(s.routes);
    s.lower_bound = path_lower_bound(u.pose.point(), dests, home, s.cost);
    (void)cost;
    return s;
  }
  const Solution mva = solve_mva(problem);
  const std::size_t m = problem.uavs.size();
  const double per_route = options.search_ms / 2.0 / static_cast<double>(m);
  // A: MVA's allocation, each route improved and kept only where shorter.
  std::vector<Route> kept;
  for (const Route& r : mva.routes) {
    const Point home = problem.uavs[r.uav].home_pose().point();
    const auto seq = improve_sequence(problem, r.uav, r.sequence, home, per_route);
    Route better = build_route(problem, r.uav, seq, home, options.headings);
    kept.push_back(better.length < r.length ? better : r);
  }
  // B: destinations moved between UAVs first (the allocation leaves the
  // forest, which stays the certificate), then each route improved.
  std::vector<std::vector<std::size_t>> assignment(m);
  for (const Route& r : mva.routes)
    assignment[r.uav] = r.sequence;
  std::vector<Point> starts, ends;
  for (const Uav& u : problem.uavs) {
    starts.push_back(u.pose.point());
    ends.push_back(u.home_pose().point());
  }
  LocalSearchOptions o;
  o.time_limit_ms = options.search_ms / 2.0;
  assignment = relocate_between_routes(destination_points(problem), starts, ends, assignment, o);
  std::vector<Route> moved;
  for (std::size_t u = 0; u < m; ++u) {
    if (assignment[u].empty()) continue;
    const Point home = ends[u];
    const auto seq = improve_sequence(problem, u, assignment[u], home, per_route);
    moved.push_back(build_route(problem, u, seq, home, options.headings));
  }
  // Both are never worse than MVA in total: A route by route, B only when
  // its total is the lower.
  s.routes = sum_lengths(moved) < sum_lengths(kept) ? moved : kept;
  s.cost = sum_lengths(s.routes);
  s.lower_bound = mva.lower_bound;
  return s;
}

}  // namespace uavroute
