// Moves judged by real flight lengths: never longer than the flight they
// start from, a permutation of the stops, and the legs returned are a real
// flight of the order through its arrival headings.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "core/dubins_moves.hpp"
#include "core/route_flight.hpp"

using namespace uavroute;

TEST_CASE("dubins moves: never longer, a permutation, a real flight", "[dubins_moves]") {
  std::mt19937_64 rng(103);
  std::uniform_real_distribution<double> u(0.0, 600.0), h(0.0, kTwoPi);
  for (int trial = 0; trial < 30; ++trial) {
    const std::size_t n = 2 + static_cast<std::size_t>(trial) % 40;
    std::vector<Point> dests(n);
    for (auto& d : dests)
      d = {u(rng), u(rng)};
    if (n > 3) dests[3] = dests[2];  // a duplicate
    SearchVehicle v;
    v.start = {u(rng), u(rng), h(rng)};
    v.end = trial % 2 == 0 ? v.start.point() : Point{u(rng), u(rng)};
    v.turn_radius = 60.0 + 10.0 * (trial % 5);  // legs of a few radii
    const SearchInstance inst({v}, dests);
    std::vector<std::uint32_t> order(n);
    for (std::uint32_t i = 0; i < n; ++i)
      order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<Angle> headings(n);
    for (Angle& a : headings)
      a = h(rng);
    const Route start = fly_route(inst, 0, order, headings);
    const Route better = improve_dubins_route(inst, 0, order, headings, 8, SearchBudget());
    INFO("trial " << trial << " n " << n);
    REQUIRE(better.length <= start.length + 1e-9);
    std::vector<std::size_t> seen = better.sequence;
    std::sort(seen.begin(), seen.end());
    for (std::size_t i = 0; i < n; ++i)
      REQUIRE(seen[i] == i);
    const std::vector<std::uint32_t> stops(better.sequence.begin(), better.sequence.end());
    const Route again = fly_route(inst, 0, stops, arrival_headings(better));
    REQUIRE(again.length == Approx(better.length).epsilon(1e-9));
  }
}
