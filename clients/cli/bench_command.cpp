// `uavroute bench incremental`: the incremental mission engine against a
// from-scratch recomputation of the same state, in the same run.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "clients/cli/commands.hpp"
#include "clients/cli/problem_json.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include "clients/client/client.hpp"

#include <atomic>
#include <thread>
#include "core/routing.hpp"
#include "incremental/mission.hpp"

namespace uavroute::cli {

namespace {

constexpr const char* kHelp =
    "usage: uavroute bench incremental [--destinations N] [--uavs M] [--ops K] [--seed S]\n"
    "\n"
    "Builds a random mission (N destinations, M UAVs, uniform in a square\n"
    "whose side grows with sqrt(N)), then applies K random destination adds\n"
    "and K random removes. Each change is timed (the mission's whole update:\n"
    "forest, allocation, affected routes) against a from-scratch geometric\n"
    "MST forest (Delaunay + Kruskal) of the same state. Prints medians and\n"
    "p99, peak memory, and last 'speedup: X' (full median / incremental\n"
    "median). Defaults: N = 10000, M = 20, K = 1000.\n";

using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

bool parse_size(std::string_view s, std::size_t& out) {
  if (s.empty()) return false;
  std::size_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::size_t>(c - '0');
  }
  out = v;
  return true;
}

int bench_incremental(Args args) {
  std::size_t n = 10000, m = 20, k = 1000, seed = 1;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    std::size_t* target = a == "--destinations" ? &n
                          : a == "--uavs"       ? &m
                          : a == "--ops"        ? &k
                          : a == "--seed"       ? &seed
                                                : nullptr;
    if (!target || i + 1 >= args.size() || !parse_size(args[i + 1], *target)) {
      std::fprintf(stderr, "error: %.*s: expected a whole number option (see --help)\n",
                   static_cast<int>(a.size()), a.data());
      return 2;
    }
    ++i;
  }
  if (m == 0) {
    std::fprintf(stderr, "error: --uavs: at least one UAV\n");
    return 2;
  }
  std::mt19937_64 rng(seed);
  const double side = 100.0 * std::sqrt(static_cast<double>(std::max<std::size_t>(n, 1)));
  std::uniform_real_distribution<double> u(0.0, side);
  std::uniform_real_distribution<double> h(-kPi, kPi);
  const long rss_before = peak_rss_kib();
  const auto t_build = Clock::now();
  Mission mission;
  for (std::size_t i = 0; i < m; ++i) {
    mission.add_uav({"u" + std::to_string(i), {u(rng), u(rng), h(rng)}, 50.0, 0.0, std::nullopt});
  }
  std::vector<Destination> batch;
  std::vector<std::string> live;
  for (std::size_t i = 0; i < n; ++i) {
    batch.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
    live.push_back(batch.back().id);
  }
  mission.add_destinations(batch);
  const double build_ms = us_since(t_build) / 1000.0;
  const long rss_after = peak_rss_kib();

  // The from-scratch method: the geometric MST forest of the same state.
  auto full_recompute = [&]() {
    const Problem p = mission.problem();
    std::vector<Point> uavs, dests;
    for (const Uav& x : p.uavs)
      uavs.push_back(x.pose.point());
    for (const Destination& d : p.destinations)
      dests.push_back(d.at);
    const auto t0 = Clock::now();
    const SpanningTree f = mva_forest(uavs, dests);
    const double us = us_since(t0);
    if (f.edges.size() != dests.size()) std::abort();
    return us;
  };
  std::vector<double> add_us, remove_us, full_us;
  const std::size_t full_every = std::max<std::size_t>(1, (2 * k) / 100);  // ~100 full runs
  std::size_t next = n;
  for (std::size_t op = 0; op < 2 * k; ++op) {
    auto t0 = Clock::now();
    if (op % 2 == 0) {
      const std::string id = "d" + std::to_string(next++);
      mission.add_destinations({{id, {u(rng), u(rng)}}});
      add_us.push_back(us_since(t0));
      live.push_back(id);
    } else {
      const std::size_t j = std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(rng);
      std::swap(live[j], live.back());
      t0 = Clock::now();
      mission.remove_destinations({live.back()});
      remove_us.push_back(us_since(t0));
      live.pop_back();
    }
    if (op % full_every == 0) full_us.push_back(full_recompute());
  }
  const VerifyReport check = mission.verify();
  std::vector<double> all = add_us;
  all.insert(all.end(), remove_us.begin(), remove_us.end());
  std::printf("mission: %zu destinations, %zu UAVs, %zu adds + %zu removes (seed %zu)\n", n, m, k,
              k, seed);
  std::printf("build (one batch of %zu): %.1f ms\n", n, build_ms);
  std::printf("%-28s %12s %12s\n", "", "median (us)", "p99 (us)");
  std::printf("%-28s %12.1f %12.1f\n", "incremental add", quantile(add_us, 0.5),
              quantile(add_us, 0.99));
  std::printf("%-28s %12.1f %12.1f\n", "incremental remove", quantile(remove_us, 0.5),
              quantile(remove_us, 0.99));
  std::printf("%-28s %12.1f %12.1f\n", "incremental (all changes)", quantile(all, 0.5),
              quantile(all, 0.99));
  std::printf("%-28s %12.1f %12.1f\n", "full recompute (geometric)", quantile(full_us, 0.5),
              quantile(full_us, 0.99));
  std::printf("peak memory: %ld KiB (mission build added %ld KiB, %.0f bytes per destination)\n",
              rss_after, rss_after - rss_before,
              1024.0 * static_cast<double>(rss_after - rss_before) /
                  static_cast<double>(std::max<std::size_t>(n, 1)));
  std::printf("verify after the stream: %s (incremental W %.6f, rebuilt W %.6f)\n",
              check.ok ? "ok" : check.detail.c_str(), check.incremental_weight,
              check.rebuilt_weight);
  std::printf("speedup: %.1f\n", quantile(full_us, 0.5) / std::max(quantile(all, 0.5), 1e-9));
  return check.ok ? 0 : 1;
}

constexpr const char* kServerHelp =
    "usage: uavroute bench server [--server HOST:PORT] [--seconds S] [--destinations N]\n"
    "\n"
    "Load on a running uavrouted: for 1 and then 16 clients (each on one of four\n"
    "missions of N destinations and 4 UAVs), every client adds a destination and\n"
    "removes one in turn for S seconds (default 5), waiting for each reply.\n"
    "Prints changes per second and latency percentiles for both runs.\n";

int bench_server(Args args) {
  std::string server = "127.0.0.1:7878";
  std::size_t seconds = 5, n = 1000;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kServerHelp, stdout);
      return 0;
    }
    if (a == "--server" && i + 1 < args.size()) {
      server = std::string(args[++i]);
    } else if (a == "--seconds" && i + 1 < args.size() && parse_size(args[i + 1], seconds)) {
      ++i;
    } else if (a == "--destinations" && i + 1 < args.size() && parse_size(args[i + 1], n)) {
      ++i;
    } else {
      std::fprintf(stderr, "error: %.*s: bad option (see --help)\n", static_cast<int>(a.size()),
                   a.data());
      return 2;
    }
  }
  try {
    client::Client setup(server);
    const std::string tag =
        std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0.0, 100.0 * std::sqrt(static_cast<double>(n)));
    std::vector<std::string> missions;
    for (int m = 0; m < 4; ++m) {
      missions.push_back("bench-" + tag + "-" + std::to_string(m));
      nlohmann::json uavs = nlohmann::json::array(), dests = nlohmann::json::array();
      for (int k = 0; k < 4; ++k) {
        uavs.push_back(
            {{"id", "u" + std::to_string(k)}, {"x", u(rng)}, {"y", u(rng)}, {"turn_radius", 50}});
      }
      for (std::size_t k = 0; k < n; ++k) {
        dests.push_back({{"id", "d" + std::to_string(k)}, {"x", u(rng)}, {"y", u(rng)}});
      }
      setup.call("mission.create",
                 {{"mission", missions.back()}, {"uavs", uavs}, {"destinations", dests}});
    }
    std::printf("server %s, 4 missions of %zu destinations, %zu s a run\n", server.c_str(), n,
                seconds);
    std::printf("%-8s %14s %12s %12s %12s\n", "clients", "changes/s", "p50 (ms)", "p99 (ms)",
                "max (ms)");
    for (const std::size_t clients : {std::size_t{1}, std::size_t{16}}) {
      std::vector<std::vector<double>> lat(clients);
      std::atomic<bool> failed{false};
      std::vector<std::thread> threads;
      const auto stop_at = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
      for (std::size_t c = 0; c < clients; ++c) {
        threads.emplace_back([&, c] {
          try {
            client::Client cl(server);
            std::mt19937_64 r(100 + c);
            const std::string& mission = missions[c % 4];
            for (long i = 0; std::chrono::steady_clock::now() < stop_at; ++i) {
              const std::string id = "c" + std::to_string(clients) + "-" + std::to_string(c) + "-" +
                                     std::to_string(i / 2);
              const auto t0 = Clock::now();
              if (i % 2 == 0) {
                cl.call("destinations.add",
                        {{"mission", mission},
                         {"destinations", {{{"id", id}, {"x", u(r)}, {"y", u(r)}}}}});
              } else {
                cl.call("destinations.remove", {{"mission", mission}, {"ids", {id}}});
              }
              lat[c].push_back(us_since(t0) / 1000.0);
            }
          } catch (const std::exception& e) {
            std::fprintf(stderr, "client %zu: %s\n", c, e.what());
            failed = true;
          }
        });
      }
      for (auto& t : threads)
        t.join();
      std::vector<double> all;
      for (auto& l : lat)
        all.insert(all.end(), l.begin(), l.end());
      std::printf("%-8zu %14.0f %12.3f %12.3f %12.3f\n", clients,
                  static_cast<double>(all.size()) / static_cast<double>(seconds),
                  quantile(all, 0.5), quantile(all, 0.99), quantile(all, 1.0));
      if (failed) return 1;
    }
    for (const auto& m : missions)
      setup.call("mission.delete", {{"mission", m}});
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

constexpr const char* kQualityHelp =
    "usage: uavroute bench quality [--tsplib DIR] [--max-cities N]\n"
    "\n"
    "Route quality, one row per case:\n"
    "  - TSPLIB instances in DIR (optima from DIR/README.md), one UAV at the first\n"
    "    city, r = 0: 'best' against the optimum (TSPLIB rounding) and its time;\n"
    "  - m = 2, 3, 5, 7 UAVs at the first city of eil51, berlin52, eil76, rat99:\n"
    "    MVA and best against the forest bound;\n"
    "  - Dubins sets with mean nearest-neighbour spacing about 1, 2 and 4 r:\n"
    "    best against the alternating algorithm (one UAV) and MVA (four UAVs).\n";

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

int bench_quality(Args args) {
  std::string dir = "../shared/instances/tsplib";
  std::size_t max_cities = 1002;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help" || args[i] == "-h") {
      std::fputs(kQualityHelp, stdout);
      return 0;
    }
    if (args[i] == "--tsplib" && i + 1 < args.size()) {
      dir = std::string(args[++i]);
    } else if (args[i] == "--max-cities" && i + 1 < args.size() &&
               parse_size(args[i + 1], max_cities)) {
      ++i;
    } else {
      std::fprintf(stderr, "error: %.*s: bad option (see --help)\n",
                   static_cast<int>(args[i].size()), args[i].data());
      return 2;
    }
  }
  // Optima: the README's table rows "| name | cities | optimum |".
  std::map<std::string, std::pair<long, long>> optima;
  const std::string readme = slurp(dir + "/README.md");
  const std::regex row(R"(\|\s*([a-zA-Z0-9]+)\s*\|\s*([0-9]+)\s*\|\s*([0-9]+)\s*\|)");
  for (auto it = std::sregex_iterator(readme.begin(), readme.end(), row);
       it != std::sregex_iterator(); ++it) {
    optima[(*it)[1]] = {std::stol((*it)[2]), std::stol((*it)[3])};
  }
  if (optima.empty()) {
    std::fprintf(stderr, "error: --tsplib: no optima table in %s/README.md\n", dir.c_str());
    return 2;
  }
  std::printf("## One UAV, r = 0: best vs the TSPLIB optimum\n\n");
  std::printf(
      "| instance | cities | optimum | best | above optimum | time (ms) "
      "|\n|---|---|---|---|---|---|\n");
  double worst = 0.0;
  for (const auto& [name, info] : optima) {
    if (static_cast<std::size_t>(info.first) > max_cities) continue;
    const std::string path = dir + "/" + name + ".tsp";
    if (!std::filesystem::exists(path)) continue;
    const Problem p = problem_from_tsplib(slurp(path));
    const auto t0 = Clock::now();
    const Solution s = solve_best(p);
    const double ms = us_since(t0) / 1000.0;
    const long long len = tsplib_length(p, s);
    const double above =
        100.0 * (static_cast<double>(len) / static_cast<double>(info.second) - 1.0);
    worst = std::max(worst, above);
    std::printf("| %s | %ld | %ld | %lld | %.2f%% | %.0f |\n", name.c_str(), info.first,
                info.second, len, above, ms);
    std::fflush(stdout);
  }
  std::printf("\nworst: %.2f%% above optimal\n\n", worst);
  std::printf("## m UAVs at the first city (r = 0): cost vs the forest bound\n\n");
  std::printf(
      "| instance | m | MVA | best | forest bound | best / bound |\n|---|---|---|---|---|---|\n");
  for (const char* name : {"eil51", "berlin52", "eil76", "rat99"}) {
    const std::string path = dir + "/" + name + ".tsp";
    if (!std::filesystem::exists(path)) continue;
    const Problem base = problem_from_tsplib(slurp(path));
    for (int m : {2, 3, 5, 7}) {
      Problem p = base;
      for (int k = 1; k < m; ++k) {
        Uav extra = base.uavs[0];
        extra.id = "uav" + std::to_string(k);
        p.uavs.push_back(extra);
      }
      const Solution mva = solve_mva(p);
      const Solution best = solve_best(p);
      std::printf("| %s | %d | %.1f | %.1f | %.1f | %.3f |\n", name, m, mva.cost, best.cost,
                  best.lower_bound, best.cost / best.lower_bound);
    }
  }
  std::printf("\n## Dubins: spacing vs r, best vs the chapter's algorithms\n\n");
  std::printf(
      "| spacing / r | UAVs | destinations | chapter (alternating or MVA) | best | shorter by | "
      "lower bound |\n|---|---|---|---|---|---|---|\n");
  for (const double spacing : {1.0, 2.0, 4.0}) {
    for (const std::size_t m : {std::size_t{1}, std::size_t{4}}) {
      // 200 points uniform in a square: mean nearest-neighbour spacing is
      // about 0.5 · side / √n, so r = that / spacing.
      std::mt19937_64 rng(static_cast<std::uint64_t>(spacing * 10) + m);
      const std::size_t n = 200;
      const double side = 10000.0;
      std::uniform_real_distribution<double> u(0.0, side);
      const double r = 0.5 * side / std::sqrt(static_cast<double>(n)) / spacing;
      Problem p;
      for (std::size_t k = 0; k < m; ++k) {
        p.uavs.push_back({"u" + std::to_string(k), {u(rng), u(rng), 0.0}, r, 0.0, std::nullopt});
      }
      for (std::size_t k = 0; k < n; ++k)
        p.destinations.push_back({"d" + std::to_string(k), {u(rng), u(rng)}});
      const Solution chapter = m == 1 ? solve_alternating(p) : solve_mva(p);
      const Solution best = solve_best(p);
      std::printf("| %.0f | %zu | %zu | %.0f | %.0f | %.1f%% | %.0f |\n", spacing, m, n,
                  chapter.cost, best.cost, 100.0 * (1.0 - best.cost / chapter.cost),
                  best.lower_bound);
      std::fflush(stdout);
    }
  }
  std::printf("\n## Incremental: served after a stream vs best from scratch\n\n");
  std::printf(
      "| UAVs | destinations | changes | served after the stream | after idle improvement | best "
      "from scratch | served / best |\n|---|---|---|---|---|---|---|\n");
  {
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
    const double best = solve_best(m.problem()).cost;
    std::printf("| 4 | 1000 | 2000 | %.0f | %.0f | %.0f | %.3f |\n", streamed, idle, best,
                idle / best);
  }
  return 0;
}

}  // namespace

int bench_command(Args args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kHelp, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "incremental") return bench_incremental(Args(args.data() + 1, args.size() - 1));
  if (args[0] == "server") return bench_server(Args(args.data() + 1, args.size() - 1));
  if (args[0] == "quality") return bench_quality(Args(args.data() + 1, args.size() - 1));
  std::fprintf(stderr, "error: unknown benchmark '%.*s' (known: incremental, server, quality)\n",
               static_cast<int>(args[0].size()), args[0].data());
  return 2;
}

}  // namespace uavroute::cli
