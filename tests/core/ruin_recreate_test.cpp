// Ruin and recreate and the annealing around it, against independent
// checks: an insertion is the cheapest allowed position found by trying
// every position (brute force) and changes the plan by what it predicted;
// the metaheuristic never returns a plan costlier than its start, keeps
// every destination in exactly one route and every route within its range,
// and gives the same plan for the same seed and iteration count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>

#include "core/fleet_anneal.hpp"
#include "core/fleet_plan.hpp"
#include "core/ruin_recreate.hpp"

using namespace uavroute;
using Node = FleetPlan::Node;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Fleet {
  std::vector<SearchVehicle> vehicles;
  std::vector<Point> dests;
  std::vector<std::vector<Node>> routes;
};

Fleet random_fleet(std::mt19937_64& rng, std::size_t n, std::size_t m, bool homes_differ) {
  std::uniform_real_distribution<double> u(0.0, 100.0);
  Fleet f;
  f.vehicles.resize(m);
  for (auto& v : f.vehicles) {
    v.start = {u(rng), u(rng), 0.0};
    v.end = homes_differ ? Point{u(rng), u(rng)} : v.start.point();
  }
  for (std::size_t i = 0; i < n; ++i)
    f.dests.push_back({u(rng), u(rng)});
  if (n > 3) f.dests[3] = f.dests[2];  // a duplicate point
  f.routes.resize(m);
  for (Node d = 0; d < n; ++d)
    f.routes[std::uniform_int_distribution<std::size_t>(0, m - 1)(rng)].push_back(d);
  return f;
}

// A route's length from nothing but its nodes.
double route_length(const SearchInstance& inst, std::size_t v, const std::vector<Node>& stops) {
  double s = 0.0;
  Node at = inst.start_node(v);
  for (Node d : stops)
    s += inst.cost(at, d), at = d;
  return s + inst.cost(at, inst.end_node(v));
}

double plan_length(const SearchInstance& inst, const std::vector<std::vector<Node>>& routes) {
  double s = 0.0;
  for (std::size_t v = 0; v < routes.size(); ++v)
    s += route_length(inst, v, routes[v]);
  return s;
}

std::vector<std::vector<Node>> routes_of(const FleetPlan& plan) {
  std::vector<std::vector<Node>> out;
  for (std::size_t r = 0; r < plan.route_count(); ++r)
    out.push_back(plan.stops(r));
  return out;
}

bool each_once(const std::vector<std::vector<Node>>& routes, std::size_t n) {
  std::vector<int> seen(n, 0);
  for (const auto& r : routes) {
    for (Node d : r)
      ++seen[d];
  }
  return std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; });
}

}  // namespace

TEST_CASE("recreate: an insertion is the cheapest allowed position of all (brute force)",
          "[ruin_recreate]") {
  std::mt19937_64 rng(83);
  int placed = 0, refused = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // Small enough that every destination is near every other and every
    // vehicle near each (the nearby positions are then all positions).
    const std::size_t n = 2 + static_cast<std::size_t>(trial) % 11;
    const std::size_t m = 1 + static_cast<std::size_t>(trial) % 4;
    Fleet f = random_fleet(rng, n, m, trial % 2 == 1);
    const Node d = static_cast<Node>(trial % static_cast<int>(n));
    for (auto& r : f.routes)
      r.erase(std::remove(r.begin(), r.end(), d), r.end());
    // Ranges: none, or each route's present length plus a random allowance
    // (some insertions fit nowhere).
    if (trial % 3 != 0) {
      const SearchInstance probe(f.vehicles, f.dests);
      std::uniform_real_distribution<double> extra(0.0, 60.0);
      for (std::size_t v = 0; v < m; ++v)
        f.vehicles[v].max_length = route_length(probe, v, f.routes[v]) + extra(rng);
    }
    const SearchInstance inst(f.vehicles, f.dests);
    FleetPlan plan(inst, f.routes);
    REQUIRE(plan.unassigned() == std::vector<Node>{d});
    // Brute force: d at every slot of every route, lengths recomputed.
    double best = kInf;
    const double before = plan_length(inst, f.routes);
    for (std::size_t v = 0; v < m; ++v) {
      for (std::size_t q = 0; q <= f.routes[v].size(); ++q) {
        auto r = f.routes;
        r[v].insert(r[v].begin() + static_cast<std::ptrdiff_t>(q), d);
        if (route_length(inst, v, r[v]) > inst.vehicle(v).max_length) continue;
        best = std::min(best, plan_length(inst, r) - before);
      }
    }
    const RuinRecreate rr(inst);
    const RuinRecreate::Position p = rr.best_position(plan, d, nullptr);
    INFO("trial " << trial << " n " << n << " m " << m);
    if (best == kInf) {
      REQUIRE(p.route == FleetPlan::kUnassigned);
      ++refused;
      continue;
    }
    REQUIRE(p.route != FleetPlan::kUnassigned);
    REQUIRE(p.delta == Approx(best).margin(1e-9));
    plan.insert(d, p.route, p.slot);
    const auto after = routes_of(plan);
    REQUIRE(plan_length(inst, after) - before == Approx(p.delta).margin(1e-9));
    REQUIRE(route_length(inst, p.route, after[p.route]) <= inst.vehicle(p.route).max_length);
    REQUIRE(each_once(after, n));
    ++placed;
  }
  CHECK(placed > 50);
  CHECK(refused > 5);  // the ranges really bite
}

TEST_CASE("annealing: never costlier than its start, every destination once, ranges kept",
          "[ruin_recreate]") {
  std::mt19937_64 rng(89);
  for (int trial = 0; trial < 24; ++trial) {
    const std::size_t n = 10 + static_cast<std::size_t>(trial) * 5 % 60;
    const std::size_t m = 2 + static_cast<std::size_t>(trial) % 3;
    Fleet f = random_fleet(rng, n, m, trial % 2 == 0);
    if (trial % 3 == 0) {  // ranges: the start's own lengths plus a little
      const SearchInstance probe(f.vehicles, f.dests);
      for (std::size_t v = 0; v < m; ++v)
        f.vehicles[v].max_length = route_length(probe, v, f.routes[v]) + 5.0;
    }
    const SearchInstance inst(f.vehicles, f.dests);
    const double start = plan_length(inst, f.routes);
    std::vector<std::vector<Node>> first;
    for (int run = 0; run < 2; ++run) {
      FleetPlan plan(inst, f.routes);
      SearchBudget budget(0.0, 400, nullptr);
      SearchRandom random(static_cast<std::uint64_t>(trial));
      anneal_fleet(plan, budget, random);
      const auto routes = routes_of(plan);
      INFO("trial " << trial << " n " << n << " m " << m << " run " << run);
      REQUIRE(each_once(routes, n));
      REQUIRE(plan.unassigned().empty());
      REQUIRE(plan_length(inst, routes) <= start + 1e-9);
      REQUIRE(plan.cost() == Approx(plan_length(inst, routes)).margin(1e-6));
      for (std::size_t v = 0; v < m; ++v)
        REQUIRE(route_length(inst, v, routes[v]) <= inst.vehicle(v).max_length + 1e-9);
      if (run == 0) {
        first = routes;
        CHECK(budget.iterations_done() == 400);
      } else {
        REQUIRE(routes == first);  // the same seed and iteration count: the same plan
      }
    }
  }
}
