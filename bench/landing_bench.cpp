// A live mission with landing sites: the per-change latency of the
// incremental certificate (constrained_forest_local, else the repair,
// inside Mission, with CF's fallback routes and the plan's repair) against
// a full CF solve of the same state, measured in the same run.
//   build/bin/landing_bench [--destinations N] [--uavs M] [--changes C] [--repeat R]
//                           [--seed S] [--anchor-slack F] [--trace]
// Defaults: 1,000 destinations, 10 UAVs and 10 landing sites uniform in a
// square of side 100·√N m; C = 60 changes, alternately a destination added
// and one removed. Each run (R, default 3, seeds S, S+1, …; S = 16) prints the median
// and min–max of the per-change wall time (Mission::apply: validation,
// the certificate, CF's fallback routes, the plan's repair), the median of
// the certificate alone (a second LandingForest brought to the mission's
// instance after each change), the median of a full solve
// (constrained_forest from scratch on the state after every 10th change,
// checked to have the same integer weight), the ratios of the full solve
// to both, and how many changes the local step proved. Then C pose reports
// of flying UAVs (each in turn 15 m further), timed the same way: their
// median and maximum, and how many moved a depot of the certificate
// (Mission::Options::landing_anchor_slack, --anchor-slack F; 0: every
// report re-anchors). --trace prints every change's times and path.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/constrained_forest.hpp"
#include "incremental/mission.hpp"

namespace {

using namespace uavroute;
using Clock = std::chrono::steady_clock;

double ms(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Run {
  double change_median, change_min, change_max, certificate_median, full_median;
  bool verified;
  std::size_t local;  // changes the local step proved
  double pose_median = 0.0, pose_max = 0.0;
  std::size_t reanchored = 0;  // pose reports that moved a depot of the certificate
};

// Pose reports of flying UAVs: each in turn 15 m further along x (a second
// at 15 m/s), timed through Mission::apply as the changes are.
void fly(Mission& mission, std::size_t reports, Run& out) {
  std::vector<Uav> uavs = mission.problem().uavs;
  std::vector<double> times;
  for (std::size_t k = 0; k < reports; ++k) {
    const std::size_t i = k % uavs.size();
    const std::vector<Point> before = mission.landing_forest().instance().points.depots;
    uavs[i].pose.x += 15.0;
    const auto t0 = Clock::now();
    mission.update_uav(uavs[i].id, uavs[i].pose);
    times.push_back(ms(t0));
    if (mission.landing_forest().instance().points.depots != before) ++out.reanchored;
  }
  out.pose_median = median(times);
  out.pose_max = *std::max_element(times.begin(), times.end());
}

Run run(std::size_t n, std::size_t m, std::size_t changes, unsigned seed, bool trace,
        const Mission::Options& options) {
  std::mt19937_64 rng(seed);
  const double side = 100.0 * std::sqrt(static_cast<double>(n));
  std::uniform_real_distribution<double> u(0.0, side);
  CreateMission c;
  for (std::size_t i = 0; i < m; ++i) {
    Uav v;
    v.id = "u" + std::to_string(i);
    v.pose = {u(rng), u(rng), 0.0};
    v.turn_radius = 20.0;
    c.uavs.push_back(v);
    c.terminals.push_back({"t" + std::to_string(i), {u(rng), u(rng)}});
  }
  for (std::size_t i = 0; i < n; ++i)
    c.destinations.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
  Mission mission(options);
  mission.apply(c);
  // The certificate alone: a second LandingForest given the mission's
  // instance after every change, timed (the same work the mission's does).
  LandingForest shadow;
  shadow.update(mission.landing_forest().instance());
  std::vector<double> per_change, certificate, full;
  const std::size_t local_at_start = mission.landing_forest().counts().local;
  std::size_t next = n;
  for (std::size_t k = 0; k < changes; ++k) {
    const std::size_t local_before = mission.landing_forest().counts().local;
    const auto t0 = Clock::now();
    if (k % 2 == 0) {
      mission.add_destinations({{"d" + std::to_string(next++), {u(rng), u(rng)}}});
    } else {
      const std::size_t victim = static_cast<std::size_t>(rng() % next);
      const std::string id = "d" + std::to_string(victim);
      mission.remove_destinations(
          {mission.has_destination(id) ? id : "d" + std::to_string(next - 1)});
    }
    per_change.push_back(ms(t0));
    LandingInstance instance = mission.landing_forest().instance();
    CfStats st;
    const auto t2 = Clock::now();
    shadow.update(std::move(instance), &st);
    certificate.push_back(ms(t2));
    if (shadow.forest().units != mission.landing_forest().forest().units) std::abort();
    if (trace) {
      const LandingCounts& now = mission.landing_forest().counts();
      static const char* const kind[] = {"-", "leaf added", "hub added", "leaf removed",
                                         "reconnected"};
      std::printf("  change %zu: %.3f ms, certificate %.3f ms (%s: %s, %zu pairs checked)\n", k,
                  per_change.back(), certificate.back(),
                  now.local > local_before ? "local" : "full", kind[static_cast<int>(st.local)],
                  st.pairs_checked);
    }
    if (k % 10 == 9) {
      const auto t1 = Clock::now();
      const ConstrainedForest f = constrained_forest(mission.landing_forest().instance().points);
      full.push_back(ms(t1));
      if (f.units != mission.landing_forest().forest().units) std::abort();  // not the optimum
    }
  }
  const std::size_t local = mission.landing_forest().counts().local - local_at_start;
  Run out{median(per_change),
          *std::min_element(per_change.begin(), per_change.end()),
          *std::max_element(per_change.begin(), per_change.end()),
          median(certificate),
          median(full),
          false,
          local};
  fly(mission, changes, out);
  out.verified = mission.verify().ok;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1000, m = 10, changes = 60, repeat = 3, first_seed = 16;
  bool trace = false;
  Mission::Options options;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--trace") {
      trace = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::fprintf(stderr, "option %s needs a value\n", argv[i]);
      return 2;
    }
    const std::string a = argv[i++];
    const auto v = static_cast<std::size_t>(std::strtoull(argv[i], nullptr, 10));
    if (a == "--anchor-slack")
      options.landing_anchor_slack = std::strtod(argv[i], nullptr);
    else if (a == "--destinations")
      n = v;
    else if (a == "--uavs")
      m = v;
    else if (a == "--changes")
      changes = v;
    else if (a == "--repeat")
      repeat = v;
    else if (a == "--seed")
      first_seed = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  std::printf(
      "live mission with landing sites: %zu destinations, %zu UAVs, %zu sites, %zu changes\n", n, m,
      m, changes);
  std::printf("%-4s %10s %18s %8s %10s %8s %8s %6s %9s %9s %7s %s\n", "run", "change ms", "min-max",
              "cert ms", "full CF ms", "ratio", "cert x", "local", "pose ms", "pose max", "anchor",
              "verify");
  for (std::size_t r = 0; r < repeat; ++r) {
    const Run x = run(n, m, changes, static_cast<unsigned>(first_seed + r), trace, options);
    std::printf(
        "%-4zu %10.3f %8.3f-%-9.2f %8.3f %10.2f %7.1fx %7.1fx %3zu/%-3zu %9.3f %9.2f %3zu/%-3zu "
        "%s\n",
        r + 1, x.change_median, x.change_min, x.change_max, x.certificate_median, x.full_median,
        x.full_median / x.change_median, x.full_median / x.certificate_median, x.local, changes,
        x.pose_median, x.pose_max, x.reanchored, changes, x.verified ? "ok" : "FAILED");
  }
  return 0;
}
