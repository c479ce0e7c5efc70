// Fleets that share the work (docs/benchmarks.md, "Makespan, ranges and
// priorities"): `best` with the makespan objective, ranges and priorities
// against the exact optimum of small instances, and one base with 10 UAVs
// and 200 destinations against the certified makespan bound, with the same
// instance under the total objective beside it.
//
// Usage: fleet_objective_bench [--time-limit S] [--repeat R] [--iterations N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/best_search.hpp"
#include "core/routing.hpp"
#include "tests/oracle/fleet_objective.hpp"

using namespace uavroute;

namespace {

struct Args {
  double seconds = 1.0;
  int repeat = 3;
  std::uint64_t iterations = 500;
};

Problem small_problem(std::mt19937_64& rng, std::size_t m, std::size_t n, std::size_t bases,
                      bool ranges) {
  std::uniform_real_distribution<double> u(0.0, 1000.0), s(1.0, 3.0), r(900.0, 2600.0);
  std::vector<Pose> base;
  for (std::size_t b = 0; b < bases; ++b)
    base.push_back({u(rng), u(rng), 0.0});
  Problem p;
  p.objective = ObjectiveKind::makespan;
  for (std::size_t k = 0; k < m; ++k) {
    Uav uav{"u" + std::to_string(k), base[k % bases], 0.0, 0.0, std::nullopt};
    uav.speed = s(rng);
    if (ranges) uav.max_length = r(rng);
    p.uavs.push_back(uav);
  }
  for (std::size_t k = 0; k < n; ++k) {
    Destination d{"d" + std::to_string(k), {u(rng), u(rng)}};
    if (ranges) d.priority = static_cast<std::uint32_t>(1 + rng() % 3);
    p.destinations.push_back(d);
  }
  return p;
}

void oracle_table(const Args& a) {
  std::printf("## Makespan against the exact optimum (5-9 destinations, 1-3 UAVs)\n\n");
  std::printf(
      "best --time-limit 0 --iterations %llu; speeds 1-3 m/s; with ranges: 900-2,600 m and "
      "priorities 1-3.\n\n",
      static_cast<unsigned long long>(a.iterations));
  std::printf(
      "| UAVs | bases | ranges | instances | optimum's priority served | mean makespan / "
      "optimum | worst | routes over range |\n|---|---|---|---|---|---|---|---|\n");
  std::mt19937_64 rng(2026);
  for (std::size_t m = 1; m <= 3; ++m) {
    for (std::size_t bases = 1; bases <= m; bases += (m > 1 ? m - 1 : 1)) {
      for (const bool ranges : {false, true}) {
        int count = 0, same = 0, over = 0;
        double sum = 0.0, worst = 1.0;
        for (int k = 0; k < 60; ++k) {
          const Problem p =
              small_problem(rng, m, 5 + static_cast<std::size_t>(k % 5), bases, ranges);
          BestSearchOptions o;
          o.time_limit = 0.0;
          o.iterations = a.iterations;
          const Solution s = best_search(p, o);
          const oracle::FleetOptimum opt =
              oracle::exact_fleet_objective(oracle::fleet_case(p), p.objective);
          double served = 0.0;
          for (const Route& r : s.routes) {
            const Uav& u = p.uavs[r.uav];
            if (u.max_length && !r.range_short && r.length > *u.max_length + 1e-9) ++over;
            for (std::size_t d : r.sequence)
              served += p.destinations[d].priority;
          }
          ++count;
          if (served < opt.priority - 1e-9) continue;
          ++same;
          const double ratio = opt.value > 0.0 ? s.cost / opt.value : 1.0;
          sum += ratio;
          worst = std::max(worst, ratio);
        }
        std::printf("| %zu | %zu | %s | %d | %.1f%% | %.4f | %.4f | %d |\n", m, bases,
                    ranges ? "yes" : "no", count, 100.0 * same / count, sum / same, worst, over);
        std::fflush(stdout);
      }
      if (m == 1) break;
    }
  }
  std::printf("\n");
}

Problem one_base(std::size_t n, std::size_t m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 10000.0);
  Problem p;
  const Pose base{u(rng), u(rng), 0.0};
  for (std::size_t k = 0; k < m; ++k)
    p.uavs.push_back({"u" + std::to_string(k), base, 0.0, 0.0, std::nullopt});
  for (std::size_t k = 0; k < n; ++k)
    p.destinations.push_back({"d" + std::to_string(k), {u(rng), u(rng)}});
  return p;
}

void fleet_table(const Args& a) {
  std::printf("## One base, 10 UAVs, 200 destinations (10 km square, r = 0)\n\n");
  std::printf(
      "best --time-limit %.0f, seeds 1-%d: median (min-max). makespan in seconds at 1 m/s; "
      "bound: the certified makespan lower bound of the same run.\n\n",
      a.seconds, a.repeat);
  std::printf(
      "| objective | UAVs flying | longest route (m) | makespan bound | longest / bound | total "
      "(m) | total bound | total / bound |\n|---|---|---|---|---|---|---|---|\n");
  const Problem base = one_base(200, 10, 1200);
  for (const ObjectiveKind k : {ObjectiveKind::makespan, ObjectiveKind::total}) {
    Problem p = base;
    p.objective = k;
    std::vector<double> ratios, longest, totals, tratios;
    std::size_t flying_min = 10, flying_max = 0;
    double bound = 0.0, tbound = 0.0;
    for (int seed = 1; seed <= a.repeat; ++seed) {
      BestSearchOptions o;
      o.time_limit = a.seconds;
      o.seed = static_cast<std::uint64_t>(seed);
      const Solution s = best_search(p, o);
      std::size_t flying = 0;
      double most = 0.0;
      for (const Route& r : s.routes) {
        flying += r.sequence.empty() ? 0 : 1;
        most = std::max(most, r.length);
      }
      flying_min = std::min(flying_min, flying), flying_max = std::max(flying_max, flying);
      // Both bounds of this problem: the makespan one from a makespan run.
      Problem q = base;
      q.objective = k == ObjectiveKind::makespan ? ObjectiveKind::total : ObjectiveKind::makespan;
      BestSearchOptions b = o;
      b.iterations = 1;
      const Solution other = best_search(q, b);
      const double mb = k == ObjectiveKind::makespan ? s.lower_bound : other.lower_bound;
      const double tb = k == ObjectiveKind::total ? s.lower_bound : other.lower_bound;
      bound = mb, tbound = tb;
      longest.push_back(most);
      ratios.push_back(most / mb);
      totals.push_back(total_length(s.routes));
      tratios.push_back(total_length(s.routes) / tb);
    }
    for (auto* v : {&ratios, &longest, &totals, &tratios})
      std::sort(v->begin(), v->end());
    const std::size_t h = ratios.size() / 2;
    std::printf(
        "| %s | %zu-%zu | %.0f | %.0f | %.3f (%.3f-%.3f) | %.0f | %.0f | %.3f (%.3f-%.3f) |\n",
        objective_name(k), flying_min, flying_max, longest[h], bound, ratios[h], ratios.front(),
        ratios.back(), totals[h], tbound, tratios[h], tratios.front(), tratios.back());
    std::fflush(stdout);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  bool only_oracle = false, only_fleet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const bool more = i + 1 < argc;
    if (s == "--time-limit" && more) {
      a.seconds = std::atof(argv[++i]);
    } else if (s == "--repeat" && more) {
      a.repeat = std::max(1, std::atoi(argv[++i]));
    } else if (s == "--iterations" && more) {
      a.iterations = std::strtoull(argv[++i], nullptr, 10);
    } else if (s == "--only-oracle") {
      only_oracle = true;
    } else if (s == "--only-fleet") {
      only_fleet = true;
    } else {
      std::fprintf(stderr,
                   "usage: fleet_objective_bench [--time-limit S] [--repeat R] [--iterations N] "
                   "[--only-oracle | --only-fleet]\n");
      return 2;
    }
  }
  if (!(a.seconds > 0.0)) {
    std::fprintf(stderr, "--time-limit: must be > 0\n");
    return 2;
  }
  if (!only_fleet) oracle_table(a);
  if (!only_oracle) fleet_table(a);
  return 0;
}
