// `uavroute-bench incremental`: the incremental mission engine against a
// from-scratch recomputation of the same state, in the same run.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"
#include "core/best.hpp"
#include "core/routing.hpp"
#include "incremental/mission.hpp"

namespace uavroute::bench {

namespace {

constexpr const char* kDescription =
    "the incremental engine against a from-scratch forest of the same state\n"
    "\n"
    "Builds a random mission (N destinations, M UAVs with r = 50 m, uniform in a\n"
    "square whose side grows with sqrt(N)), then applies K random destination adds\n"
    "and K random removes. Each change is timed (the mission's whole update:\n"
    "forest, allocation, affected routes) against a from-scratch geometric MST\n"
    "forest (Delaunay + Kruskal) of the same state, about 100 times through the\n"
    "stream. Prints medians and p99, peak memory, the verification at the end and\n"
    "'speedup: X' (full median / incremental median). The changes maintain the\n"
    "served plan (the engine's repairs; the server's optimiser is not running).\n"
    "Last, `best` from scratch with solve's defaults on the final state, once:\n"
    "'best from scratch: T ms, Y x the incremental median'.";

struct Options {
  std::size_t destinations = 10000;
  std::size_t uavs = 20;
  std::size_t ops = 1000;
  std::size_t seed = 1;
};

struct Timings {
  std::vector<double> add_us, remove_us, full_us;
};

// The from-scratch method: the geometric MST forest of the mission's state.
double full_recompute_us(const Mission& mission) {
  const Problem p = mission.problem();
  std::vector<Point> uavs, dests;
  for (const Uav& x : p.uavs)
    uavs.push_back(x.pose.point());
  for (const Destination& d : p.destinations)
    dests.push_back(d.at);
  const auto t0 = Clock::now();
  const SpanningTree f = mva_forest(uavs, dests);
  const double us = us_since(t0);
  if (f.edges.size() != dests.size()) std::abort();  // a forest spans every destination
  return us;
}

// K adds and K removes in turn, each timed; a full recompute ~100 times.
Timings stream_changes(Mission& mission, std::vector<std::string>& live, const Options& o,
                       std::mt19937_64& rng, std::uniform_real_distribution<double>& u) {
  Timings t;
  const std::size_t full_every = std::max<std::size_t>(1, (2 * o.ops) / 100);
  std::size_t next = o.destinations;
  for (std::size_t op = 0; op < 2 * o.ops; ++op) {
    auto t0 = Clock::now();
    if (op % 2 == 0) {
      const std::string id = "d" + std::to_string(next++);
      mission.add_destinations({{id, {u(rng), u(rng)}}});
      t.add_us.push_back(us_since(t0));
      live.push_back(id);
    } else {
      const std::size_t j = std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(rng);
      std::swap(live[j], live.back());
      t0 = Clock::now();
      mission.remove_destinations({live.back()});
      t.remove_us.push_back(us_since(t0));
      live.pop_back();
    }
    if (op % full_every == 0) t.full_us.push_back(full_recompute_us(mission));
  }
  return t;
}

void print_row(const char* name, const std::vector<double>& v) {
  std::printf("%-28s %12.1f %12.1f\n", name, quantile(v, 0.5), quantile(v, 0.99));
}

int run(const Options& o) {
  std::mt19937_64 rng(o.seed);
  const double side =
      100.0 * std::sqrt(static_cast<double>(std::max<std::size_t>(o.destinations, 1)));
  std::uniform_real_distribution<double> u(0.0, side);
  std::uniform_real_distribution<double> h(-kPi, kPi);
  const long rss_before = peak_rss_kib();
  const auto t_build = Clock::now();
  Mission mission;
  for (std::size_t i = 0; i < o.uavs; ++i) {
    mission.add_uav({"u" + std::to_string(i), {u(rng), u(rng), h(rng)}, 50.0, 0.0, std::nullopt});
  }
  std::vector<Destination> batch;
  std::vector<std::string> live;
  for (std::size_t i = 0; i < o.destinations; ++i) {
    batch.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
    live.push_back(batch.back().id);
  }
  mission.add_destinations(batch);
  const double build_ms = us_since(t_build) / 1000.0;
  const long rss_after = peak_rss_kib();
  const Timings t = stream_changes(mission, live, o, rng, u);
  const VerifyReport check = mission.verify();
  std::vector<double> all = t.add_us;
  all.insert(all.end(), t.remove_us.begin(), t.remove_us.end());
  std::printf("mission: %zu destinations, %zu UAVs, %zu adds + %zu removes (seed %zu)\n",
              o.destinations, o.uavs, o.ops, o.ops, o.seed);
  std::printf("build (one batch of %zu): %.1f ms\n", o.destinations, build_ms);
  std::printf("%-28s %12s %12s\n", "", "median (us)", "p99 (us)");
  print_row("incremental add", t.add_us);
  print_row("incremental remove", t.remove_us);
  print_row("incremental (all changes)", all);
  print_row("full recompute (geometric)", t.full_us);
  std::printf("peak memory: %ld KiB (mission build added %ld KiB, %.0f bytes per destination)\n",
              rss_after, rss_after - rss_before,
              1024.0 * static_cast<double>(rss_after - rss_before) /
                  static_cast<double>(std::max<std::size_t>(o.destinations, 1)));
  std::printf("verify after the stream: %s (incremental W %.6f, rebuilt W %.6f)\n",
              check.ok ? "ok" : check.detail.c_str(), check.incremental_weight,
              check.rebuilt_weight);
  std::printf("speedup: %.1f\n", quantile(t.full_us, 0.5) / std::max(quantile(all, 0.5), 1e-9));
  const auto t_best = Clock::now();
  const Solution best = solve_best(mission.problem());
  const double best_us = us_since(t_best);
  std::printf(
      "best from scratch: %.0f ms (cost %.0f, served %.0f), %.0f x the incremental median\n",
      best_us / 1000.0, best.cost, mission.cost(), best_us / std::max(quantile(all, 0.5), 1e-9));
  return check.ok ? cli::kOk : cli::kFailed;
}

}  // namespace

void add_incremental_bench(CLI::App& app, cli::Context& ctx) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("incremental", kDescription);
  cmd->add_option("--destinations", o->destinations, "N, destinations at the start")
      ->check(cli::whole_number(0, 10'000'000))
      ->capture_default_str();
  cmd->add_option("--uavs", o->uavs, "M, UAVs")
      ->check(cli::whole_number(1, 100'000))
      ->capture_default_str();
  cmd->add_option("--ops", o->ops, "K, adds (and as many removes)")
      ->check(cli::whole_number(0, 10'000'000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "random seed")
      ->check(cli::whole_number(0, 1LL << 62))
      ->capture_default_str();
  cli::on_run(cmd, ctx, [o] { return run(*o); });
}

}  // namespace uavroute::bench
