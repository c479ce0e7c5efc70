#include "bench/route_quality.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/best_search.hpp"
#include "core/routing.hpp"
#include "incremental/mission.hpp"

namespace uavroute::bench {

namespace {

using Clock = std::chrono::steady_clock;

long peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

// n destinations and m UAVs uniform in a 10 km square, each UAV at a base of
// its own (or all at one), returning home; r = 0.
Problem fleet(std::size_t n, std::size_t m, bool one_base, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 10000.0);
  Problem p;
  const Pose base{u(rng), u(rng), 0.0};
  for (std::size_t k = 0; k < m; ++k) {
    const Pose at = one_base ? base : Pose{u(rng), u(rng), 0.0};
    p.uavs.push_back({"u" + std::to_string(k), at, 0.0, 0.0, std::nullopt});
  }
  for (std::size_t k = 0; k < n; ++k)
    p.destinations.push_back({"d" + std::to_string(k), {u(rng), u(rng)}});
  return p;
}

}  // namespace

void fleet_quality_table(const QualityOptions& options) {
  const double seconds = options.seconds, long_seconds = options.long_seconds;
  const int repeat = options.repeat;
  struct Row {
    std::size_t n, m;
    bool one_base;
    double long_s;
  };
  const Row rows[] = {{100, 5, false, long_seconds},
                      {200, 10, true, long_seconds},
                      {1000, 20, false, long_seconds},
                      {5000, 50, false, std::min(long_seconds, 5.0)}};
  std::printf("## Fleets (r = 0, each UAV returning home): best against the bounds\n\n");
  std::printf(
      "W: the MVA forest weight. bound: the tightest certified lower bound best\n"
      "reported in any run (the larger of W and the Lagrangian forest bound); `1 s\n"
      "bound`: the weakest a %.0f s run reported. best after %.0f s: median of %d\n"
      "seeds (min–max of best / bound); time and peak memory of the longer run.\n\n",
      seconds, seconds, repeat);
  std::printf(
      "| destinations | UAVs | bases | MVA | W | %.0f s bound | bound | best %.0f s | / W | "
      "/ bound (spread) | longer run | best | / W | / bound | peak memory |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      seconds, seconds);
  for (const Row& row : rows) {
    const Problem p = fleet(row.n, row.m, row.one_base, 1000 + row.n);
    const Solution mva = solve_mva(p);
    std::vector<double> costs;
    double bound = mva.lower_bound, weakest = 1e300;
    for (int k = 1; k <= repeat; ++k) {
      BestSearchOptions o;
      o.time_limit = seconds;
      o.seed = static_cast<std::uint64_t>(k);
      const Solution s = best_search(p, o);
      costs.push_back(s.cost);
      bound = std::max(bound, s.lower_bound);
      weakest = std::min(weakest, s.lower_bound);
    }
    std::sort(costs.begin(), costs.end());
    const double med = costs[costs.size() / 2];
    double long_cost = 0.0, long_time = 0.0;
    if (row.long_s > 0.0) {
      BestSearchOptions o;
      o.time_limit = row.long_s;
      const auto t0 = Clock::now();
      const Solution s = best_search(p, o);
      long_time = std::chrono::duration<double>(Clock::now() - t0).count();
      long_cost = s.cost;
      bound = std::max(bound, s.lower_bound);
    }
    std::printf(
        "| %zu | %zu | %s | %.0f | %.0f | %.0f | %.0f | %.0f | %.3f | %.3f (%.3f–%.3f) | "
        "%.1f s | %.0f | %.3f | %.3f | %ld MiB |\n",
        row.n, row.m, row.one_base ? "1" : std::to_string(row.m).c_str(), mva.cost, mva.lower_bound,
        weakest, bound, med, med / mva.lower_bound, med / bound, costs.front() / bound,
        costs.back() / bound, long_time, long_cost, long_cost / mva.lower_bound, long_cost / bound,
        peak_rss_mib());
    std::fflush(stdout);
  }
  std::printf("\n");
}

void dubins_quality_table(const QualityOptions& options) {
  const double seconds = options.seconds;
  std::printf("## Dubins: spacing vs r, best against the chapter's algorithms\n\n");
  std::printf(
      "| spacing / r | UAVs | destinations | chapter (alternating or MVA) | best %.0f s "
      "| shorter by | lower bound |\n|---|---|---|---|---|---|---|\n",
      seconds);
  for (const double spacing : {1.0, 2.0, 4.0}) {
    for (const std::size_t m : {std::size_t{1}, std::size_t{4}}) {
      // 200 points uniform in a square: the mean nearest-neighbour spacing
      // is about 0.5 · side / √n, so r = that / spacing.
      std::mt19937_64 rng(static_cast<std::uint64_t>(spacing * 10) + m);
      const std::size_t n = 200;
      const double side = 10000.0;
      std::uniform_real_distribution<double> u(0.0, side);
      const double r = 0.5 * side / std::sqrt(static_cast<double>(n)) / spacing;
      Problem p;
      for (std::size_t k = 0; k < m; ++k)
        p.uavs.push_back({"u" + std::to_string(k), {u(rng), u(rng), 0.0}, r, 0.0, std::nullopt});
      for (std::size_t k = 0; k < n; ++k)
        p.destinations.push_back({"d" + std::to_string(k), {u(rng), u(rng)}});
      const Solution chapter = m == 1 ? solve_alternating(p) : solve_mva(p);
      BestSearchOptions o;
      o.time_limit = seconds;
      const Solution best = best_search(p, o);
      std::printf("| %.0f | %zu | %zu | %.0f | %.0f | %.1f%% | %.0f |\n", spacing, m, n,
                  chapter.cost, best.cost, 100.0 * (1.0 - best.cost / chapter.cost),
                  best.lower_bound);
      std::fflush(stdout);
    }
  }
  std::printf("\n");
}

void live_quality_table() {
  std::printf("## Live mission: served after a stream against best from scratch\n\n");
  std::printf(
      "| UAVs | destinations | changes | served after the stream | after idle "
      "improvement | best from scratch | served / best |\n|---|---|---|---|---|---|---|\n");
  std::mt19937_64 rng(97);
  std::uniform_real_distribution<double> u(0.0, 10000.0);
  Mission::Options improving;
  improving.improve = true;
  Mission m(improving);
  for (int k = 0; k < 4; ++k)
    m.add_uav({"u" + std::to_string(k), {u(rng), u(rng), 0.0}, 50.0, 0.0, std::nullopt});
  std::vector<Destination> batch;
  std::vector<std::string> live;
  for (int k = 0; k < 1000; ++k) {
    batch.push_back({"d" + std::to_string(k), {u(rng), u(rng)}});
    live.push_back(batch.back().id);
  }
  m.add_destinations(batch);
  for (int k = 0; k < 1000; ++k) {
    const std::string id = "s" + std::to_string(k);
    m.add_destinations({{id, {u(rng), u(rng)}}});
    live.push_back(id);
    const std::size_t j = std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(rng);
    std::swap(live[j], live.back());
    m.remove_destinations({live.back()});
    live.pop_back();
  }
  const double streamed = m.cost();
  m.improve(400.0, 16);  // what an idle server does, in 400 ms
  const double idle = m.cost();
  const double best = best_search(m.problem()).cost;
  std::printf("| 4 | 1000 | 2000 | %.0f | %.0f | %.0f | %.3f |\n\n", streamed, idle, best,
              idle / best);
}

}  // namespace uavroute::bench
