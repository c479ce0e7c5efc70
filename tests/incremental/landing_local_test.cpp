// The local step of the constrained forest (constrained_forest_local)
// against a full CF solve after every change of random streams: the same
// integer weight whenever the step claims a proof, the certificate against
// every pair, and every kind of step taken; and in a mission, streams that
// remove the destinations on many circuits (hubs of the forest) and add
// destinations between others, verified after each change.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

#include "core/constrained_forest.hpp"
#include "incremental/mission.hpp"

using namespace uavroute;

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
  int gave_up = 0;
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
    for (std::size_t i = 0; i < n; ++i)
      p.destinations.push_back({c(rng), c(rng)});
    // The corners hold the bounding box (and so the integer scale) fixed.
    p.destinations.push_back({-1.0, -1.0});
    p.destinations.push_back({side + 1.0, side + 1.0});
    ConstrainedForest f = constrained_forest(p);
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
      CfStats st;
      const auto local = constrained_forest_local(p, f, prev, &st);
      const ConstrainedForest full = constrained_forest(p);
      if (local) {
        INFO("seed " << seed << " step " << step);
        REQUIRE(st.local != CfLocal::none);
        REQUIRE(local->units == full.units);
        REQUIRE(check_constrained_forest(p, *local).ok);
        ++taken[st.local];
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
  CHECK(gave_up > 0);  // some changes are not local (degree 3, or a tree's partition moves)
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
  CreateMission c;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> coord(0.0, 2000.0);
  for (int i = 0; i < 4; ++i) {
    Uav u;
    u.id = "u" + std::to_string(i);
    u.pose = {coord(rng), coord(rng), 0.0};
    u.turn_radius = 20.0;
    c.uavs.push_back(u);
    c.terminals.push_back({"t" + std::to_string(i), {coord(rng), coord(rng)}});
  }
  c.terminals.push_back({"spare", {1000.0, 1000.0}});
  for (int i = 0; i < 120; ++i)
    c.destinations.push_back({"d" + std::to_string(i), {coord(rng), coord(rng)}});
  c.destinations.push_back({"corner0", {-10.0, -10.0}});
  c.destinations.push_back({"corner1", {2010.0, 2010.0}});
  m.apply(c);
  int next = 0;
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
    const VerifyReport r = m.verify();
    INFO(r.detail);
    REQUIRE(r.ok);
    REQUIRE_FALSE(r.replaced);
  }
  CHECK(m.landing_forest().counts().local > 0);
  CHECK(m.landing_forest().counts().repaired > 0);
}

TEST_CASE("landing_route: one tree flown alone is its route in the whole forest", "[landing]") {
  // Three UAVs, their sites and destinations: each UAV's route flown from
  // its tree alone (what a change re-flies) against CF's routes of all.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(0.0, 1500.0);
  Problem problem;
  CfPoints points;
  for (int i = 0; i < 3; ++i) {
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
  for (int i = 0; i < 60; ++i) {
    const Point at{coord(rng), coord(rng)};
    problem.destinations.push_back({"d" + std::to_string(i), at, 1});
    points.destinations.push_back(at);
  }
  const ConstrainedForest forest = constrained_forest(points);
  const std::vector<Route> all = landing_routes(problem, forest);
  const auto adjacency = landing_adjacency(points, forest);
  for (std::size_t d = 0; d < problem.uavs.size(); ++d) {
    const Route one = landing_route(problem.uavs[d], points, forest, adjacency, d);
    CHECK(one.sequence == all[d].sequence);
    CHECK(one.length == all[d].length);
    REQUIRE(one.legs.size() == all[d].legs.size());
    for (std::size_t i = 0; i < one.legs.size(); ++i)
      CHECK(one.legs[i].to == all[d].legs[i].to);
  }
}
