// What the uavroute-bench benchmarks share: timing, quantiles, memory.
#pragma once

#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include "clients/cli/cli_support.hpp"

namespace uavroute::bench {

using Clock = std::chrono::steady_clock;

inline double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

/// The q-quantile of `v` (nearest rank, from below); 0 for an empty set.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

/// The process's peak resident memory so far, in KiB.
inline long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// Each declares one benchmark command on the root app.
void add_incremental_bench(CLI::App& app, cli::Context& ctx);
void add_server_bench(CLI::App& app, cli::Context& ctx);
void add_quality_bench(CLI::App& app, cli::Context& ctx);
void add_restart_bench(CLI::App& app, cli::Context& ctx);
void add_live_bench(CLI::App& app, cli::Context& ctx);
void add_projection_bench(CLI::App& app, cli::Context& ctx);

}  // namespace uavroute::bench
