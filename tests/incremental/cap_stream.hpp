// Helpers of the capped-mission tests: UAVs, a capped mission, one random
// change of a stream, and CT's tree from scratch with its orders.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/degree_constrained_mst.hpp"
#include "core/geometry.hpp"
#include "core/mst.hpp"
#include "incremental/mission.hpp"

namespace uavroute::cap_test {

inline Uav uav(const std::string& id, double x, double y, double h = 0.0, double r = 20.0) {
  Uav u;
  u.id = id;
  u.pose = {x, y, h};
  u.turn_radius = r;
  return u;
}

// CT's tree from scratch with its orders, independently of CtForest: the
// destinations in vertex order, each one's root edge to the first nearest
// anchor, the exchange method over core's Euclidean MST, then each root
// child's subtree in preorder (children by vertex) for the UAV of its root
// edge. Orders are keyed by destination vertex, as CtForest's.
struct CtFromScratch {
  Length weight = 0.0;
  std::vector<std::vector<VertexId>> orders;
};

inline void preorder(std::size_t v, std::size_t from,
                     const std::vector<std::vector<std::size_t>>& adj,
                     const std::vector<VertexId>& keys, std::vector<VertexId>& out) {
  out.push_back(keys[v]);
  for (std::size_t w : adj[v]) {
    if (w != from) preorder(w, v, adj, keys, out);
  }
}

inline CtFromScratch ct_from_scratch(const MissionSnapshot& s, std::size_t p) {
  CtFromScratch out;
  out.orders.resize(s.uavs.size());
  std::vector<Point> dests;
  std::vector<VertexId> keys;
  for (const auto& d : s.destinations)  // by vertex
    dests.push_back(d.destination.at), keys.push_back(d.vertex);
  if (dests.empty() || s.uavs.empty()) return out;
  std::vector<Length> root(dests.size(), std::numeric_limits<Length>::infinity());
  std::vector<std::size_t> root_uav(dests.size(), 0);
  for (std::size_t v = 0; v < dests.size(); ++v) {
    for (std::size_t u = 0; u < s.uavs.size(); ++u) {
      const Length c = distance(s.uavs[u].anchor, dests[v]);
      if (c < root[v]) root[v] = c, root_uav[v] = u;
    }
  }
  const RootDegreeTree t =
      min_spanning_tree_root_degree(dests.size(), euclidean_mst(dests).edges, root, p);
  out.weight = t.weight;
  std::vector<std::vector<std::size_t>> adj(dests.size());
  for (const Edge& e : t.edges)
    adj[e.u].push_back(e.v), adj[e.v].push_back(e.u);
  for (auto& a : adj)
    std::sort(a.begin(), a.end());
  for (VertexId c : t.root_children)
    preorder(c, dests.size(), adj, keys, out.orders[root_uav[c]]);
  return out;
}

// No two destinations at one point, nor two anchors: then no two trees tie
// and CT's orders are unique.
inline bool distinct_points(const MissionSnapshot& s) {
  std::vector<std::pair<double, double>> at;
  for (const auto& d : s.destinations)
    at.emplace_back(d.destination.at.x, d.destination.at.y);
  std::sort(at.begin(), at.end());
  std::vector<std::pair<double, double>> anchors;
  for (const auto& u : s.uavs)
    anchors.emplace_back(u.anchor.x, u.anchor.y);
  std::sort(anchors.begin(), anchors.end());
  return std::adjacent_find(at.begin(), at.end()) == at.end() &&
         std::adjacent_find(anchors.begin(), anchors.end()) == anchors.end();
}

// CtForest's weight against the tree from scratch, and its orders too where
// no ties can make two trees equally light.
inline void check_ct_differential(const Mission& m, std::size_t p) {
  const MissionSnapshot s = m.snapshot();
  const CtFromScratch want = ct_from_scratch(s, p);
  const CtForest& ct = m.ct_forest();
  REQUIRE(ct.weight() == Approx(want.weight).epsilon(1e-9).margin(1e-9));
  if (!distinct_points(s)) return;
  for (std::size_t i = 0; i < s.uavs.size(); ++i) {
    INFO("uav " << s.uavs[i].uav.id);
    REQUIRE(ct.order(i) == want.orders[i]);
  }
}

// What CT's tree depends on: the destinations (by id, with their points)
// and the anchors in the UAVs' order.
struct CtInputs {
  std::vector<std::pair<std::string, Point>> destinations;
  std::vector<Point> anchors;
};

inline CtInputs ct_inputs(const Mission& m) {
  const MissionSnapshot s = m.snapshot();
  CtInputs in;
  for (const auto& d : s.destinations)
    in.destinations.emplace_back(d.destination.id, d.destination.at);
  std::sort(in.destinations.begin(), in.destinations.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& u : s.uavs)
    in.anchors.push_back(u.anchor);
  return in;
}

// The change between `before` and the mission's state now took the update
// path it should: skipped when neither the destinations nor the anchors
// changed; the MST not read again when only anchors did (the moved ones'
// root costs when the UAVs are the same, all of them when one came or
// went); read when a destination came or went. Each update takes one path.
inline void check_ct_path(const Mission& m, const CtInputs& before, const CtForest::Stats& was) {
  const CtInputs now = ct_inputs(m);
  const CtForest::Stats& is = m.ct_forest().stats();
  const bool same_dests = now.destinations == before.destinations;
  const bool same_anchors = now.anchors == before.anchors;
  INFO("same destinations " << same_dests << ", same anchors " << same_anchors);
  if (same_dests) REQUIRE(is.tree_reads == was.tree_reads);
  if (!same_dests) REQUIRE(is.tree_reads > was.tree_reads);
  REQUIRE(is.skipped + is.tree_reads + is.moved_costs + is.fleet_costs == is.updates);
  if (same_dests && same_anchors) {
    REQUIRE(is.moved_costs == was.moved_costs);
    REQUIRE(is.fleet_costs == was.fleet_costs);
    REQUIRE(is.skipped - was.skipped == is.updates - was.updates);
  }
  const bool same_fleet = now.anchors.size() == before.anchors.size();
  if (same_dests && !same_anchors && same_fleet) {
    REQUIRE(is.moved_costs > was.moved_costs);
    REQUIRE(is.fleet_costs == was.fleet_costs);
  }
  if (same_dests && !same_fleet) REQUIRE(is.fleet_costs > was.fleet_costs);
}

// One random change of a stream: adds (some at a point already used),
// removes, visits, small and far pose reports, UAVs in and out, homes.
inline void random_change(Mission& m, std::mt19937_64& rng, int& next_id,
                          std::vector<std::string>& ds, std::vector<std::string>& us,
                          bool twins = true) {
  std::uniform_real_distribution<double> xy(0.0, 2000.0), h(-3.0, 3.0);
  const int op = static_cast<int>(rng() % 10);
  const auto pick = [&](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
  if (op < 4 || ds.empty()) {
    std::vector<Destination> add;
    for (int k = 0; k < 1 + static_cast<int>(rng() % 3); ++k) {
      const std::string id = "d" + std::to_string(next_id++);
      const bool twin = twins && !ds.empty() && rng() % 5 == 0;  // a point already used
      Point at{xy(rng), xy(rng)};
      if (twin) at = m.snapshot().destinations.front().destination.at;
      add.push_back({id, at});
      ds.push_back(id);
    }
    m.add_destinations(add);
  } else if (op == 4) {
    const std::string id = pick(ds);
    m.remove_destinations({id});
    ds.erase(std::find(ds.begin(), ds.end(), id));
  } else if (op == 5) {
    // The UAV with a route reports its first stop visited, from near it.
    for (const auto& r : m.routes()) {
      if (r.sequence.empty()) continue;
      const std::string d = r.sequence.front();
      m.update_uav(r.uav, {xy(rng), xy(rng), h(rng)}, {d});
      ds.erase(std::find(ds.begin(), ds.end(), d));
      break;
    }
  } else if (op == 6) {
    const std::string id = pick(us);
    const auto snap = m.snapshot();
    const auto it = std::find_if(snap.uavs.begin(), snap.uavs.end(),
                                 [&](const auto& e) { return e.uav.id == id; });
    const bool far = rng() % 2 == 0;
    const Pose at = far ? Pose{xy(rng), xy(rng), h(rng)}
                        : Pose{it->uav.pose.x + 0.3, it->uav.pose.y, it->uav.pose.heading};
    m.update_uav(id, at);
  } else if (op == 7) {
    const std::string id = "u" + std::to_string(next_id++);
    m.add_uav(uav(id, xy(rng), xy(rng), h(rng)));
    us.push_back(id);
  } else if (op == 8 && us.size() > 1) {
    const std::string id = pick(us);
    m.remove_uav(id);
    us.erase(std::find(us.begin(), us.end(), id));
  } else {
    m.set_home(pick(us), {xy(rng), xy(rng), h(rng)});
  }
}

inline Mission capped_mission(std::size_t p, std::size_t uavs, std::size_t dests,
                              std::uint64_t seed, std::vector<std::string>& ds,
                              std::vector<std::string>& us) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> xy(0.0, 2000.0);
  CreateMission c;
  c.max_uavs = p;
  for (std::size_t i = 0; i < uavs; ++i) {
    c.uavs.push_back(uav("u" + std::to_string(i), xy(rng), xy(rng)));
    us.push_back(c.uavs.back().id);
  }
  for (std::size_t i = 0; i < dests; ++i) {
    c.destinations.push_back({"s" + std::to_string(i), {xy(rng), xy(rng)}});
    ds.push_back(c.destinations.back().id);
  }
  Mission m;
  m.apply(c);
  return m;
}

}  // namespace uavroute::cap_test
