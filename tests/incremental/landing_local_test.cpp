// The local step of the constrained forest (constrained_forest_local)
// against a full CF solve after every change of random streams: the same
// integer weight whenever the step claims a proof, the certificate against
// every pair, and every kind of step taken, some proven only after freeing
// old splits (for pairs that failed, and for a contradiction of the new
// splits' system); and in a mission, streams that
// remove the destinations on many circuits (hubs of the forest) and add
// destinations between others, verified after each change.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "core/cf_local_index.hpp"
#include "core/constrained_forest.hpp"
#include "incremental/legs.hpp"
#include "incremental/mission.hpp"
#include "tests/core/cf_index_oracle.hpp"
#include "tests/incremental/landing_fixture.hpp"

using namespace uavroute;
using namespace uavroute::landing_test;

namespace {

struct Stream {
  CfPoints points;
  ConstrainedForest forest;
};

// One destination added (at `at`) or removed (index j), with previous_of.
std::vector<VertexId> add_one(CfPoints& p, Point at) {
  p.destinations.push_back(at);
  std::vector<VertexId> prev(p.size());
  for (VertexId v = 0; v < p.size(); ++v)
    prev[v] = v;
  prev.back() = kNoVertex;
  return prev;
}

std::vector<VertexId> remove_one(CfPoints& p, std::size_t j) {
  const VertexId gone = static_cast<VertexId>(2 * p.depots.size() + j);
  p.destinations.erase(p.destinations.begin() + static_cast<std::ptrdiff_t>(j));
  std::vector<VertexId> prev(p.size());
  for (VertexId v = 0; v < p.size(); ++v)
    prev[v] = v < gone ? v : v + 1;
  return prev;
}

std::size_t degree(const ConstrainedForest& f, VertexId v) {
  std::size_t d = 0;
  for (const Edge& e : f.edges)
    d += (e.u == v || e.v == v) ? 1 : 0;
  return d;
}

}  // namespace

TEST_CASE("constrained_forest_local: every proven step is CF's optimum", "[landing][cf]") {
  std::map<CfLocal, int> taken;
  // freed: proven after freeing old splits (any round); by_cycle: some of
  // them for a contradiction of the new splits' system.
  int gave_up = 0, freed = 0, by_cycle = 0;
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    const std::size_t m = 2 + seed, n = 60 + 20 * seed;
    const double side = 100.0 * std::sqrt(static_cast<double>(n));
    std::uniform_real_distribution<double> c(0.0, side);
    CfPoints p;
    for (std::size_t i = 0; i < m; ++i) {
      p.depots.push_back({c(rng), c(rng)});
      p.terminals.push_back({c(rng), c(rng)});
    }
    // The corners (destinations 0 and 1, never removed) fix the box and so the scale.
    p.destinations.push_back({-1.0, -1.0});
    p.destinations.push_back({side + 1.0, side + 1.0});
    for (std::size_t i = 0; i < n; ++i)
      p.destinations.push_back({c(rng), c(rng)});
    ConstrainedForest f = constrained_forest(p);
    CfLocalIndex index;  // kept across the steps, as a mission keeps it
    for (int step = 0; step < 120; ++step) {
      std::vector<VertexId> prev;
      if (step % 2 == 0) {
        // Half of the additions fall between two points of one tree.
        const Edge& e = f.edges[rng() % f.edges.size()];
        const Point a = p.at(e.u), b = p.at(e.v);
        prev = step % 4 == 0 ? add_one(p, {(a.x + b.x) / 2 + 1.0, (a.y + b.y) / 2})
                             : add_one(p, {c(rng), c(rng)});
      } else {
        // Every other removal prefers a destination of degree two or more
        // (never the corners).
        std::size_t j = rng() % (p.destinations.size() - 2) + 2;
        for (int tries = 0; step % 4 == 1 && tries < 4 && degree(f, 2 * m + j) < 2; ++tries)
          j = rng() % (p.destinations.size() - 2) + 2;
        prev = remove_one(p, j);
      }
      CfStats st, kept_st;
      const auto local = constrained_forest_local(p, f, prev, &st);
      // With the index kept from the previous step (rebuilt when the last
      // step gave up): the same step, the same forest and splits, and the
      // kept index the one built afresh for the new forest.
      const auto kept = constrained_forest_local(p, f, prev, index, &kept_st);
      const ConstrainedForest full = constrained_forest(p);
      INFO("seed " << seed << " step " << step);
      REQUIRE(kept.has_value() == local.has_value());
      REQUIRE(index.valid == local.has_value());
      if (local) {
        REQUIRE(kept_st.local == st.local);
        REQUIRE(kept->units == local->units);
        REQUIRE(kept->w1 == local->w1);
        REQUIRE(kept->edges == local->edges);
        REQUIRE(index == cf_local_index(p, *kept));
        cf_test::require_index_of(p, *kept, index);
        REQUIRE(st.local != CfLocal::none);
        REQUIRE(local->units == full.units);
        REQUIRE(check_constrained_forest(p, *local).ok);
        ++taken[st.local];
        if (st.freed > 0) ++freed;
        if (st.freed_by_cycle > 0) ++by_cycle;
        REQUIRE(st.freed_by_cycle <= st.freed);
        f = *local;
      } else {
        ++gave_up;
        f = full;
      }
    }
  }
  CHECK(taken[CfLocal::leaf_added] > 0);
  CHECK(taken[CfLocal::hub_added] > 0);
  CHECK(taken[CfLocal::leaf_removed] > 0);
  CHECK(taken[CfLocal::reconnected] > 0);
  CHECK(gave_up > 0);       // some changes are not local (degree 3, or a tree's partition moves)
  CHECK(freed > by_cycle);  // some freed only for pairs that failed whatever the splits
  CHECK(by_cycle > 0);
}

TEST_CASE("constrained_forest_local: other changes are left to the repair", "[landing][cf]") {
  CfPoints p{{{0, 0}, {100, 0}}, {{0, 100}, {100, 100}}, {{50, 50}, {20, 70}, {80, 30}}};
  const ConstrainedForest f = constrained_forest(p);
  // Two destinations added at once.
  CfPoints two = p;
  two.destinations.push_back({10, 10});
  two.destinations.push_back({90, 90});
  std::vector<VertexId> prev{0, 1, 2, 3, 4, 5, 6, kNoVertex, kNoVertex};
  CHECK_FALSE(constrained_forest_local(two, f, prev));
  // A depot moved.
  CfPoints moved = p;
  moved.depots[0] = {1, 0};
  CHECK_FALSE(constrained_forest_local(moved, f, {kNoVertex, 1, 2, 3, 4, 5, 6}));
  // A destination beyond the bounding box: every integer weight changes.
  CfPoints far = p;
  std::vector<VertexId> grow = add_one(far, {500, 500});
  CHECK_FALSE(constrained_forest_local(far, f, grow));
  // Nothing changed is not one destination either.
  CHECK_FALSE(constrained_forest_local(p, f, {0, 1, 2, 3, 4, 5, 6}));
}

TEST_CASE("landing mission: hubs removed and points added between others, verified after each",
          "[landing]") {
  Mission m;
  std::mt19937 rng(21);
  CreateMission c = landing_create(rng, 4, 2000.0, 20.0, 120);
  c.destinations.push_back({"corner0", {-10.0, -10.0}});
  c.destinations.push_back({"corner1", {2010.0, 2010.0}});
  m.apply(c);
  int next = 0, indexed = 0;
  for (int step = 0; step < 60; ++step) {
    const LandingInstance& inst = m.landing_forest().instance();
    const ConstrainedForest& f = m.landing_forest().forest();
    const std::size_t k = inst.points.depots.size();
    if (step % 2 == 0) {
      // Between the two ends of a forest edge.
      const Edge& e = f.edges[rng() % f.edges.size()];
      const Point a = inst.points.at(e.u), b = inst.points.at(e.v);
      m.add_destinations({{"n" + std::to_string(next++), {(a.x + b.x) / 2, (a.y + b.y) / 2 + 1}}});
    } else {
      // The destination on the most circuits: the forest's highest degree.
      std::vector<std::size_t> deg(inst.points.size(), 0);
      for (const Edge& e : f.edges)
        ++deg[e.u], ++deg[e.v];
      std::size_t best = 2 * k;
      for (std::size_t v = 2 * k; v < deg.size(); ++v) {
        if (deg[v] > deg[best]) best = v;
      }
      const Point at = inst.points.at(best);
      std::string id;
      for (const Destination& d : m.problem().destinations) {
        if (d.at.x == at.x && d.at.y == at.y && d.id.rfind("corner", 0) != 0) id = d.id;
      }
      if (!id.empty()) m.remove_destinations({id});
    }
    // The indexed trees the local step keeps are the ones built afresh.
    const LandingForest& lf = m.landing_forest();
    if (lf.local_index().valid) {
      ++indexed;
      REQUIRE(lf.local_index() == cf_local_index(lf.instance().points, lf.forest()));
    }
    const VerifyReport r = m.verify();
    INFO(r.detail);
    REQUIRE(r.ok);
    REQUIRE_FALSE(r.replaced);
  }
  CHECK(indexed > 0);
  CHECK(m.landing_forest().counts().local > 0);
  CHECK(m.landing_forest().counts().repaired > 0);
}

TEST_CASE("landing_route: one tree flown alone is its route in the whole forest", "[landing]") {
  // UAVs, their sites and destinations: each UAV's route flown from its
  // tree alone (what a change re-flies), and its order walked on the tree
  // alone (landing_order), against CF's routes of all.
  for (unsigned seed : {5u, 6u, 7u, 8u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(0.0, 1500.0);
    const int uavs = static_cast<int>(seed) - 2, n = 60 + 40 * (static_cast<int>(seed) - 5);
    Problem problem;
    CfPoints points;
    for (int i = 0; i < uavs; ++i) {
      Uav u;
      u.id = "u" + std::to_string(i);
      u.pose = {coord(rng), coord(rng), 0.3 * i};
      u.turn_radius = 20.0 + 5.0 * i;
      problem.uavs.push_back(u);
      points.depots.push_back(u.pose.point());
      const Point site{coord(rng), coord(rng)};
      problem.terminals.push_back({"t" + std::to_string(i), site});
      points.terminals.push_back(site);
    }
    for (int i = 0; i < n; ++i) {
      const Point at{coord(rng), coord(rng)};
      problem.destinations.push_back({"d" + std::to_string(i), at, 1});
      points.destinations.push_back(at);
    }
    const ConstrainedForest forest = constrained_forest(points);
    const std::vector<Route> all = landing_routes(problem, forest);
    const auto adjacency = landing_adjacency(points, forest);
    for (std::size_t d = 0; d < problem.uavs.size(); ++d) {
      INFO("seed " << seed << " depot " << d);
      const Route one = landing_route(problem.uavs[d], points, forest, adjacency, d);
      CHECK(one.sequence == all[d].sequence);
      CHECK(one.length == all[d].length);
      REQUIRE(one.legs.size() == all[d].legs.size());
      for (std::size_t i = 0; i < one.legs.size(); ++i)
        CHECK(one.legs[i].to == all[d].legs[i].to);
      const Route order = landing_order(points, forest, adjacency, d);
      CHECK(order.sequence == all[d].sequence);
      CHECK(order.terminal == all[d].terminal);
    }
  }
}

TEST_CASE("landing_order: degenerate trees walk as CF's routes walk them", "[landing]") {
  // Hand-drawn instances where ties decide the walk: points on one line,
  // destinations on top of each other and of a UAV or a site, a UAV on its
  // own site, a UAV whose tree holds no destination. Each tree's order
  // (landing_order, on the tree alone) against CF's routes of the whole.
  struct Case {
    const char* name;
    std::vector<Point> uavs, sites, destinations;
    bool a_tree_without_destinations = false;
  };
  const std::vector<Case> cases = {
      {"collinear", {{0, 0}, {100, 0}}, {{50, 0}, {150, 0}}, {{10, 0}, {20, 0}, {30, 0}, {120, 0}}},
      {"duplicates",
       {{0, 0}, {0, 0}},
       {{5, 5}, {5, 5}},
       {{1, 1}, {1, 1}, {1, 1}, {0, 0}, {5, 5}, {2, 2}}},
      {"uav on its site",
       {{0, 0}, {300, 300}},
       {{0, 0}, {300, 310}},
       {{10, 0}, {0, 10}, {290, 300}}},
      {"one tree empty",
       {{0, 0}, {1000, 1000}},
       {{1, 0}, {1000, 1001}},
       {{400, 400}, {410, 400}},
       true},
      {"grid ties",
       {{0, 0}},
       {{30, 30}},
       {{10, 0}, {0, 10}, {10, 10}, {20, 10}, {10, 20}, {20, 20}, {30, 20}, {20, 30}}},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    Problem problem;
    CfPoints points;
    for (std::size_t i = 0; i < c.uavs.size(); ++i) {
      Uav u;
      u.id = "u" + std::to_string(i);
      u.pose = {c.uavs[i].x, c.uavs[i].y, 0.0};
      u.turn_radius = 10.0;
      problem.uavs.push_back(u);
      points.depots.push_back(c.uavs[i]);
      problem.terminals.push_back({"t" + std::to_string(i), c.sites[i]});
      points.terminals.push_back(c.sites[i]);
    }
    for (std::size_t i = 0; i < c.destinations.size(); ++i) {
      problem.destinations.push_back({"d" + std::to_string(i), c.destinations[i], 1});
      points.destinations.push_back(c.destinations[i]);
    }
    const ConstrainedForest forest = constrained_forest(points);
    const std::vector<Route> all = landing_routes(problem, forest);
    const auto adjacency = landing_adjacency(points, forest);
    std::vector<std::size_t> visited;
    bool empty_tree = false;
    for (std::size_t d = 0; d < problem.uavs.size(); ++d) {
      const Route order = landing_order(points, forest, adjacency, d);
      CHECK(order.sequence == all[d].sequence);
      CHECK(order.terminal == all[d].terminal);
      visited.insert(visited.end(), order.sequence.begin(), order.sequence.end());
      empty_tree = empty_tree || order.sequence.empty();
    }
    // Every destination on exactly one order, and the case as drawn.
    std::sort(visited.begin(), visited.end());
    std::vector<std::size_t> each(c.destinations.size());
    std::iota(each.begin(), each.end(), std::size_t{0});
    CHECK(visited == each);
    if (c.a_tree_without_destinations) CHECK(empty_tree);
  }
}

TEST_CASE("refly_fallback: a changed order flown again is the order flown afresh", "[landing]") {
  // Routes of 40 stops changed the ways a tree changes (a stop added,
  // removed, two swapped), re-flown from the old legs with the same start
  // and from another pose: the same stops and legs as flying the new order
  // from scratch (the legs kept before the change exactly, those taken back
  // in the tail to the 1e-12 rad at which they are).
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> coord(0.0, 2000.0);
  std::vector<Point> where;
  for (int i = 0; i < 80; ++i)
    where.push_back({coord(rng), coord(rng)});
  Uav u;
  u.pose = {100.0, 100.0, 0.4};
  u.turn_radius = 30.0;
  const Point end{1500.0, 300.0};
  auto points = [&](const std::vector<VertexId>& seq) {
    std::vector<Point> at;
    for (VertexId v : seq)
      at.push_back(where[v]);
    return at;
  };
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<VertexId> seq(80);
    std::iota(seq.begin(), seq.end(), VertexId{0});
    std::shuffle(seq.begin(), seq.end(), rng);
    seq.resize(40);
    MvaRoute before;
    refly_fallback(before, seq, points(seq), end, u, false, false);
    std::vector<VertexId> next = seq;
    const std::size_t i = rng() % next.size();
    if (trial % 3 == 0) {
      next.insert(next.begin() + static_cast<std::ptrdiff_t>(i), VertexId{40 + rng() % 40});
    } else if (trial % 3 == 1) {
      next.erase(next.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      std::swap(next[i], next[(i + 7) % next.size()]);
    }
    MvaRoute fresh;
    refly_fallback(fresh, next, points(next), end, u, false, false);
    // 0: the same start; 1: another pose, the same radius; 2: another
    // radius (no old leg may be kept: each was flown with the old one).
    for (int start : {0, 1, 2}) {
      const bool same_start = start == 0, same_radius = start < 2;
      Uav from = u;
      if (start == 1) from.pose.heading += 0.5;
      if (start == 2) from.turn_radius = 300.0;
      MvaRoute again = before, scratch;
      refly_fallback(again, next, points(next), end, from, same_start, same_radius);
      refly_fallback(scratch, next, points(next), end, from, false, false);
      INFO("trial " << trial << " start " << start);
      REQUIRE(again.sequence == next);
      REQUIRE(again.legs.size() == scratch.legs.size());
      for (std::size_t k = 0; k < again.legs.size(); ++k) {
        CHECK(again.legs[k].to == scratch.legs[k].to);
        CHECK(again.legs[k].length == Approx(scratch.legs[k].length).margin(1e-9));
      }
      CHECK(again.length == Approx(scratch.length).epsilon(1e-12));
    }
    // Flown from scratch with no old legs, it is every leg flown in turn.
    Pose pose = u.pose;
    Length total = 0.0;
    for (VertexId v : next)
      total += fly_free(pose, where[v], u.turn_radius, v).length;
    total += fly_free(pose, end, u.turn_radius, kNoVertex).length;
    CHECK(fresh.length == total);
  }
}

TEST_CASE("refly_fallback: legs flown with another turn radius are never taken back", "[landing]") {
  // The first leg is straight ahead whatever the radius, so its arrival
  // heading is the old one; the tail's old legs were flown with radius 10.
  const std::vector<VertexId> seq{0, 1, 2};
  const std::vector<Point> at{{1000.0, 0.0}, {1000.0, 1000.0}, {0.0, 1000.0}};
  const Point end{0.0, 2000.0};
  Uav u;
  u.pose = {0.0, 0.0, 0.0};
  u.turn_radius = 10.0;
  MvaRoute route;
  refly_fallback(route, seq, at, end, u, false, false);
  u.turn_radius = 300.0;
  MvaRoute scratch;
  refly_fallback(scratch, seq, at, end, u, false, false);
  refly_fallback(route, seq, at, end, u, false, false);
  REQUIRE(route.legs.size() == scratch.legs.size());
  for (std::size_t k = 0; k < route.legs.size(); ++k)
    CHECK(route.legs[k].length == Approx(scratch.legs[k].length).margin(1e-9));
  CHECK(route.length == Approx(scratch.length).epsilon(1e-12));
}
