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

namespace {

struct Run {
  double cost, bound, seconds;
};

Run run_best(const Problem& p, double seconds, std::uint64_t seed) {
  BestSearchOptions o;
  o.time_limit = seconds;
  o.seed = seed;
  const auto t0 = Clock::now();
  const Solution s = best_search(p, o);
  return {s.cost, s.lower_bound, std::chrono::duration<double>(Clock::now() - t0).count()};
}

// The instance as plain text for other solvers: "W w", "bases m", m lines
// "x y", "destinations n", n lines "x y" (bench/vroom_reference.py).
void export_fleet(const std::string& dir, const Problem& p, double w) {
  const std::string path = dir + "/fleet_" + std::to_string(p.destinations.size()) + "_" +
                           std::to_string(p.uavs.size()) + ".txt";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return;
  std::fprintf(f, "W %.6f\nbases %zu\n", w, p.uavs.size());
  for (const Uav& u : p.uavs)
    std::fprintf(f, "%.6f %.6f\n", u.pose.x, u.pose.y);
  std::fprintf(f, "destinations %zu\n", p.destinations.size());
  for (const Destination& d : p.destinations)
    std::fprintf(f, "%.6f %.6f\n", d.at.x, d.at.y);
  std::fclose(f);
}

}  // namespace

void fleet_quality_table(const QualityOptions& options) {
  const int repeat = options.repeat;
  struct Row {
    std::size_t n, m;
    bool one_base;
    double long_s;
  };
  const double long_s = options.long_seconds;
  const Row rows[] = {{100, 5, false, long_s},
                      {200, 10, true, long_s},
                      {1000, 20, false, long_s},
                      {5000, 50, false, long_s > 0.0 ? 5.0 : 0.0}};
  std::printf("## Fleets (r = 0, each UAV returning home): best against the bounds\n\n");
  std::printf(
      "W: the MVA forest weight (the chapter's certified bound). bound: the certified\n"
      "bound the same run reported (the larger of W and the Lagrangian forest bound,\n"
      "computed within the run's budget). Each budget: median of %d seeds\n"
      "(min–max); the 5,000-destination row's longer budget is 5 s.\n\n",
      repeat);
  std::printf(
      "| destinations | UAVs | bases | MVA | W | budget | bound | best | best / W (spread) | "
      "best / bound (spread) | wall time | peak memory |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    const Problem p = fleet(row.n, row.m, row.one_base, 1000 + row.n);
    const Solution mva = solve_mva(p);
    if (!options.export_dir.empty()) export_fleet(options.export_dir, p, mva.lower_bound);
    for (const double budget : {options.seconds, row.long_s}) {
      if (budget <= 0.0) continue;
      std::vector<Run> runs;
      for (int k = 1; k <= repeat; ++k)
        runs.push_back(run_best(p, budget, static_cast<std::uint64_t>(k)));
      std::vector<double> cost, per_w, per_bound, bound, secs;
      for (const Run& r : runs) {
        cost.push_back(r.cost), per_w.push_back(r.cost / mva.lower_bound);
        per_bound.push_back(r.cost / r.bound), bound.push_back(r.bound);
        secs.push_back(r.seconds);
      }
      const auto med = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
      };
      const auto lo = [](const std::vector<double>& v) {
        return *std::min_element(v.begin(), v.end());
      };
      const auto hi = [](const std::vector<double>& v) {
        return *std::max_element(v.begin(), v.end());
      };
      std::printf(
          "| %zu | %zu | %s | %.0f | %.0f | %.0f s | %.0f | %.0f | %.3f (%.3f–%.3f) | %.3f "
          "(%.3f–%.3f) | %.2f s | %ld MiB |\n",
          row.n, row.m, row.one_base ? "1" : std::to_string(row.m).c_str(), mva.cost,
          mva.lower_bound, budget, med(bound), med(cost), med(per_w), lo(per_w), hi(per_w),
          med(per_bound), lo(per_bound), hi(per_bound), med(secs), peak_rss_mib());
      std::fflush(stdout);
    }
  }
  std::printf("\n(peak memory: of the whole benchmark process so far)\n\n");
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
      "| UAVs | destinations | changes | served after the stream | after 400 ms of "
      "optimiser | best from scratch | served / best |\n|---|---|---|---|---|---|---|\n");
  std::mt19937_64 rng(97);
  std::uniform_real_distribution<double> u(0.0, 10000.0);
  Mission m;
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
  m.improve(400.0, 16);  // what the server's optimiser does in 400 ms
  const double idle = m.cost();
  const double best = best_search(m.problem()).cost;
  std::printf("| 4 | 1000 | 2000 | %.0f | %.0f | %.0f | %.3f |\n\n", streamed, idle, best,
              idle / best);
}

}  // namespace uavroute::bench
