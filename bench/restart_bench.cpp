// `uavroute-bench restart`: how long a server takes to rebuild its missions
// from the store, with snapshots (the server's default: one every 1,000
// records of a mission) against the same history without them (the whole
// log replayed), in one run.
//
// Scenario A: one mission, 20 UAVs, N logged changes (adds of destinations,
// a third of them cancelled later, and UAV pose reports), then a restart.
// Scenario B: M missions of 2 UAVs and 20 destinations each, then a restart.
// Scenario C: a capped mission (max_uavs 3, 20 UAVs, N destinations)
// restored from its snapshot in process: the whole Mission::restore, and
// CT's tree alone built at once (CtForest::build, what restore does) against
// n insertions (what it did before), both followed by one update.
// Prints the median and the spread (min–max) over R restarts of each store.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"
#include "incremental/mission.hpp"
#include "server/service.hpp"
#include "server/store/sqlite_store.hpp"

namespace uavroute::bench {

using namespace uavroute::server;
namespace fs = std::filesystem;

namespace {

constexpr const char* kDescription =
    "restart time of the store, with snapshots against the whole log\n"
    "\n"
    "Scenario A: one mission, 20 UAVs, N logged changes (destination adds, a third\n"
    "of them cancelled later, UAV pose reports), restarted R times from a store with\n"
    "snapshots every 1,000 records (the server's default) and from one holding the\n"
    "whole log. Scenario B: M missions of 2 UAVs and 20 destinations. Prints, for\n"
    "each, when the server could listen (the store opened and checked) and when\n"
    "every mission was restored and verified: median (min-max) over R restarts.\n"
    "Scenario C: a capped mission (max_uavs 3, 20 UAVs, N destinations, --capped)\n"
    "restored from its snapshot R times in process; CT's tree built at once against\n"
    "n insertions, each with one update, in the same run.";

struct Options {
  int changes = 100000;
  int missions = 10000;
  int repeat = 5;
  std::vector<int> capped = {1000, 10000};
  bool capped_only = false;
};

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Applies a command through the service's path (validate, log, apply).
void change(Service& s, const std::string& mission, std::string_view method,
            const nlohmann::json& p) {
  nlohmann::json params = p;
  params["mission"] = mission;
  s.call(method, params, nullptr);
}

void one_big_mission(const std::string& dir, std::uint64_t snapshot_every, int changes) {
  SqliteStore store(dir, false);
  Service::Options o;
  o.snapshot_every = snapshot_every;
  Service s(&store, o);
  nlohmann::json uavs = nlohmann::json::array();
  for (int u = 0; u < 20; ++u)
    uavs.push_back(
        {{"id", "u" + std::to_string(u)}, {"x", 500.0 * u}, {"y", 0}, {"turn_radius", 50}});
  s.call("mission.create", {{"mission", "big"}, {"uavs", uavs}}, nullptr);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(0, 10000);
  std::vector<std::string> live;
  int next = 0;
  for (int i = 1; i < changes; ++i) {
    const int kind = i % 6;
    if (kind < 3 || live.size() < 10) {
      const std::string id = "d" + std::to_string(next++);
      change(s, "big", "destinations.add",
             {{"destinations", {{{"id", id}, {"x", coord(rng)}, {"y", coord(rng)}}}}});
      live.push_back(id);
    } else if (kind == 3) {
      std::uniform_int_distribution<std::size_t> pick(0, live.size() - 1);
      const std::size_t k = pick(rng);
      change(s, "big", "destinations.remove", {{"ids", {live[k]}}});
      live[k] = live.back();
      live.pop_back();
    } else {
      change(s, "big", "uavs.update",
             {{"uav",
               {{"id", "u" + std::to_string(i % 20)},
                {"x", coord(rng)},
                {"y", coord(rng)},
                {"heading", 1.0}}}});
    }
  }
}

void many_missions(const std::string& dir, std::uint64_t snapshot_every, int missions) {
  SqliteStore store(dir, false);
  Service::Options o;
  o.snapshot_every = snapshot_every;
  Service s(&store, o);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> coord(0, 2000);
  for (int m = 0; m < missions; ++m) {
    nlohmann::json dests = nlohmann::json::array();
    for (int d = 0; d < 20; ++d)
      dests.push_back({{"id", "d" + std::to_string(d)}, {"x", coord(rng)}, {"y", coord(rng)}});
    s.call("mission.create",
           {{"mission", "m" + std::to_string(m)},
            {"uavs",
             {{{"id", "a"}, {"x", 0}, {"y", 0}, {"turn_radius", 30}},
              {{"id", "b"}, {"x", 2000}, {"y", 0}, {"turn_radius", 30}}}},
            {"destinations", dests}},
           nullptr);
  }
}

struct Timing {
  double open_ms = 0.0;     // open + check every row: until the server could listen
  double restore_ms = 0.0;  // every mission replayed and verified
};

Timing restart(const std::string& dir) {
  Timing t;
  const auto t0 = Clock::now();
  SqliteStore store(dir, false);
  Service::Options o;
  Service s(&store, o);
  s.open_store();
  t.open_ms = ms_since(t0);
  for (const RestoreReport& r : s.restore_all()) {
    if (!r.ok) std::fprintf(stderr, "restore of %s: %s\n", r.mission.c_str(), r.problem.c_str());
  }
  t.restore_ms = ms_since(t0);
  return t;
}

void report(const char* what, const std::string& dir, int repeat) {
  std::vector<double> open, total;
  for (int i = 0; i < repeat; ++i) {
    const Timing t = restart(dir);
    open.push_back(t.open_ms);
    total.push_back(t.restore_ms);
  }
  std::sort(open.begin(), open.end());
  std::sort(total.begin(), total.end());
  std::uintmax_t bytes = 0;
  for (const auto& f : fs::directory_iterator(dir))
    bytes += f.is_regular_file() ? f.file_size() : 0;
  std::printf(
      "%-34s listening after %8.1f ms (%.1f–%.1f), restored after %9.1f ms (%.1f–%.1f), "
      "store %.1f MB\n",
      what, open[open.size() / 2], open.front(), open.back(), total[total.size() / 2],
      total.front(), total.back(), static_cast<double>(bytes) / 1e6);
}

std::string spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  char buf[96];
  std::snprintf(buf, sizeof buf, "%9.1f ms (%.1f–%.1f)", v[v.size() / 2], v.front(), v.back());
  return buf;
}

void capped_restart(int n, int repeat) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> coord(0, 10000);
  CreateMission c;
  c.max_uavs = 3;
  for (int u = 0; u < 20; ++u) {
    Uav a;
    a.id = "u" + std::to_string(u);
    a.pose = {coord(rng), coord(rng), 0.0};
    a.turn_radius = 50;
    c.uavs.push_back(a);
  }
  for (int d = 0; d < n; ++d)
    c.destinations.push_back({"d" + std::to_string(d), {coord(rng), coord(rng)}});
  Mission live;
  live.apply(c);
  const MissionSnapshot s = live.snapshot();
  std::vector<Point> anchors;
  for (const auto& u : s.uavs)
    anchors.push_back(u.anchor);
  std::vector<std::pair<VertexId, Point>> keyed;
  for (const auto& d : s.destinations)
    keyed.emplace_back(d.vertex, d.destination.at);
  std::vector<double> restore, inserted, built;
  bool same = true, ok = true;
  for (int i = 0; i < repeat; ++i) {
    auto t0 = Clock::now();
    Mission again = Mission::restore(s, {});
    restore.push_back(ms_since(t0));
    t0 = Clock::now();
    CtForest by_insertion;
    for (const auto& [key, at] : keyed)
      by_insertion.add(key, at);
    by_insertion.update(anchors, 3);
    inserted.push_back(ms_since(t0));
    t0 = Clock::now();
    CtForest at_once = CtForest::build(keyed);
    at_once.update(anchors, 3);
    built.push_back(ms_since(t0));
    same = same && at_once.weight() == by_insertion.weight();
    if (i == 0) ok = again.verify().ok;
  }
  std::printf(
      "  %6d destinations: restore %s; CT's tree by %d insertions %s, at once %s "
      "(ratio %.1f); same tree %s, restored mission verifies %s\n",
      n, spread(restore).c_str(), n, spread(inserted).c_str(), spread(built).c_str(),
      quantile(inserted, 0.5) / std::max(1e-9, quantile(built, 0.5)), same ? "yes" : "NO",
      ok ? "yes" : "NO");
}

int run(const Options& o) {
  if (!o.capped.empty()) {
    std::printf("a capped mission (max_uavs 3, 20 UAVs) restored from its snapshot:\n");
    for (int n : o.capped)
      capped_restart(n, o.repeat);
  }
  if (o.capped_only) return 0;
  const fs::path base =
      fs::temp_directory_path() / ("uavroute-restart-bench-" + std::to_string(::getpid()));
  fs::remove_all(base);
  const std::string with = (base / "snapshots").string(), without = (base / "log").string();
  std::printf("one mission, %d logged changes:\n", o.changes);
  one_big_mission(with, 1000, o.changes);
  one_big_mission(without, UINT64_MAX, o.changes);
  report("  snapshots every 1,000 (default)", with, o.repeat);
  report("  whole log replayed", without, o.repeat);
  fs::remove_all(base);
  std::printf("%d missions of 2 UAVs, 20 destinations:\n", o.missions);
  many_missions(with, 1000, o.missions);
  report("  snapshots every 1,000 (default)", with, o.repeat);
  fs::remove_all(base);
  return 0;
}

}  // namespace

void add_restart_bench(CLI::App& app, cli::Context& ctx) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("restart", kDescription);
  cmd->add_option("--changes", o->changes, "N, logged changes of the one mission")
      ->check(cli::whole_number(1, 100'000'000))
      ->capture_default_str();
  cmd->add_option("--missions", o->missions, "M, missions of scenario B")
      ->check(cli::whole_number(0, 1'000'000))
      ->capture_default_str();
  cmd->add_option("--repeat", o->repeat, "R, restarts of each store")
      ->check(cli::whole_number(1, 1000))
      ->capture_default_str();
  cmd->add_option("--capped", o->capped, "N, destinations of each capped mission (scenario C)")
      ->check(cli::whole_number(1, 1'000'000))
      ->capture_default_str();
  cmd->add_flag("--capped-only", o->capped_only, "only scenario C");
  cli::on_run(cmd, ctx, [o] { return run(*o); });
}

}  // namespace uavroute::bench
