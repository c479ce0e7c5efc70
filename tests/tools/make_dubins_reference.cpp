// Writes the Dubins reference table (tests/data/dubins_reference.tsv) from the
// geometric oracle: fixed seed, one case a line,
// "x0 y0 th0 x1 y1 th1 r length word".
#include <cstdio>
#include <random>

#include "tests/oracle/dubins_geometric.hpp"

int main() {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::printf("# x0 y0 th0 x1 y1 th1 r length word (geometric oracle, seed 20261212)\n");
  for (int i = 0; i < 2000; ++i) {
    const double r = 0.1 * std::pow(1000.0, unit(rng));  // 0.1 .. 100, log-uniform
    const double dist = (i % 4 == 0 ? 4.0 : 50.0) * r * unit(rng);
    const double dir = uavroute::kTwoPi * unit(rng);
    const double x0 = 200.0 * (unit(rng) - 0.5);
    const double y0 = 200.0 * (unit(rng) - 0.5);
    const uavroute::Pose a{x0, y0, uavroute::kTwoPi * unit(rng)};
    const uavroute::Pose b{x0 + dist * std::cos(dir), y0 + dist * std::sin(dir),
                           uavroute::kTwoPi * unit(rng)};
    const auto ans = uavroute::oracle::geometric_dubins(a, b, r);
    std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %s\n", a.x, a.y, a.heading, b.x,
                b.y, b.heading, r, ans.length, ans.word.c_str());
  }
  return 0;
}
