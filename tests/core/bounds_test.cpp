// Lower bounds: never above an exact optimum (small instances, every
// objective the bound claims), never above a known optimum, and tight.
#include <catch2/catch.hpp>

#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "core/forest_bound.hpp"
#include "core/geometry.hpp"
#include "core/held_karp.hpp"
#include "tests/oracle/exact.hpp"
#include "tests/oracle/fleet_exact.hpp"

using namespace uavroute;

namespace {

std::vector<Point> read_tsplib(const std::string& name) {
  std::ifstream f(std::string(UAVROUTE_TEST_DATA) + "/" + name);
  std::string line;
  std::vector<Point> p;
  bool coords = false;
  while (std::getline(f, line)) {
    if (line.find("NODE_COORD_SECTION") != std::string::npos) {
      coords = true;
      continue;
    }
    if (line.find("EOF") != std::string::npos) break;
    std::istringstream ss(line);
    int id;
    double x, y;
    if (coords && ss >> id >> x >> y) p.push_back({x, y});
  }
  return p;
}

SearchInstance one_vehicle_tour(const std::vector<Point>& p) {
  SearchVehicle v;
  v.start = {p[0].x, p[0].y, 0.0};
  v.end = p[0];
  return SearchInstance({v}, std::vector<Point>(p.begin() + 1, p.end()));
}

}  // namespace

TEST_CASE("forest bound: at most the exact optimum of small fleets", "[bounds][oracle]") {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  double worst_gap = 0.0, sum_gap = 0.0;
  int counted = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const std::size_t n = static_cast<std::size_t>(trial) % 9;
    const std::size_t m = 1 + static_cast<std::size_t>(trial) % 3;
    std::vector<Point> dests(n);
    for (auto& d : dests)
      d = {u(rng), u(rng)};
    if (n > 2 && trial % 4 == 0) dests[2] = dests[1];  // duplicates
    std::vector<SearchVehicle> vehicles(m);
    std::vector<Point> starts, ends;
    for (auto& v : vehicles) {
      v.start = {u(rng), u(rng), 0.0};
      v.end = trial % 3 == 0 ? Point{u(rng), u(rng)} : v.start.point();  // in flight, or home
      starts.push_back(v.start.point());
      ends.push_back(v.end);
    }
    const SearchInstance inst(vehicles, dests);
    const double opt = oracle::exact_fleet(dests, starts, ends);
    const ForestBound b = forest_bound(inst, SearchBudget());
    INFO("trial " << trial << " n " << n << " m " << m);
    REQUIRE(b.bound <= opt + 1e-9 * std::max(1.0, opt));
    // With a deadline (the ascent's schedule shortened to fit it, or cut
    // short) the bound stays certified.
    const ForestBound quick =
        forest_bound(inst, SearchBudget(1e-4, std::numeric_limits<std::uint64_t>::max(), nullptr));
    REQUIRE(quick.bound <= opt + 1e-9 * std::max(1.0, opt));
    // Any π gives a valid bound, not only the ascent's.
    std::vector<double> pi(inst.nodes());
    for (double& x : pi)
      x = u(rng) - 50.0;
    REQUIRE(forest_bound_at(inst, pi) <= opt + 1e-9 * std::max(1.0, opt));
    if (b.optimal) CHECK(b.bound >= opt - 1e-6 * std::max(1.0, opt));
    if (opt > 0.0) {
      worst_gap = std::max(worst_gap, 1.0 - b.bound / opt);
      sum_gap += 1.0 - b.bound / opt;
      ++counted;
    }
  }
  // Tight as well as valid (measured on these instances: 2.2% below the
  // optimum on average, 16% at worst, on a few stops spread thin).
  CHECK(sum_gap / counted < 0.03);
  CHECK(worst_gap < 0.2);
}

TEST_CASE("held-karp: at most the optimal tour, and warm starts keep their value",
          "[bounds][oracle]") {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial) % 10;
    std::vector<Point> p(n);
    for (auto& q : p)
      q = {u(rng), u(rng)};
    const CostFn c = [&](VertexId a, VertexId b) { return distance(p[a], p[b]); };
    const double opt = oracle::exact_tsp(n, c);
    const HeldKarpBound hk = held_karp_bound(n, c, 1.2 * opt);
    REQUIRE(hk.bound <= opt + 1e-9 * opt);
    CHECK(hk.bound >= 0.9 * opt);
    const HeldKarpBound again = held_karp_bound(n, c, 1.2 * opt, 1, hk.pi);
    CHECK(again.bound == Approx(hk.bound).epsilon(1e-12));  // one evaluation at the warm π
    // The forest bound of the same tour (one vehicle home at vertex 0).
    const ForestBound fb = forest_bound(one_vehicle_tour(p), SearchBudget());
    REQUIRE(fb.bound <= opt + 1e-9 * opt);
  }
}

TEST_CASE("forest bound: TSPLIB tours, below and close to the known optimum", "[bounds]") {
  // Unrounded Euclidean lengths of the optimal tours (TSPLIB's optimal
  // tour files measured without rounding): no tour is shorter.
  for (const auto& [name, known] : {std::pair<const char*, double>{"berlin52.tsp", 7544.3659},
                                    std::pair<const char*, double>{"eil51.tsp", 428.8718}}) {
    const auto p = read_tsplib(name);
    REQUIRE(p.size() > 50);
    const SearchInstance inst = one_vehicle_tour(p);
    const ForestBound b = forest_bound(inst, SearchBudget());
    INFO(name << " bound " << b.bound);
    CHECK(b.bound <= known);
    CHECK(b.bound >= 0.985 * known);               // the target: within 1.5%
    CHECK(b.bound <= b.sparse + 1e-9 * b.sparse);  // the certified value is the lower
    // A warm start from the result starts at least there.
    ForestBoundOptions warm;
    warm.warm = b.pi;
    warm.max_iterations = 1;
    CHECK(forest_bound(inst, SearchBudget(), warm).bound >= b.bound * (1 - 1e-9));
  }
}
