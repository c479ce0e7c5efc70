// Subgradient ascent for Lagrangian bounds of degree-constrained spanning
// structures (Held & Karp, 1971), with the step rule of LKH (Helsgaun,
// 2000): the step T doubles while the bound improves in an initial phase,
// then period and step are halved together; each move follows
// 0.7 · (degree − target) + 0.3 · (the previous one), which damps the
// zig-zag of plain subgradient steps. Every evaluated w(π) is a lower
// bound, so stopping at any iteration leaves a valid bound (the best seen).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/search_budget.hpp"

namespace uavroute {

struct AscentResult {
  double bound = 0.0;      // the best w(π) evaluated
  std::vector<double> pi;  // its π
  int iterations = 0;      // evaluations of w
  bool optimal = false;    // the structure at the best π met every degree target
};

struct AscentSchedule {
  double step = 1.0;       // the first step T (in cost units per unit of degree)
  int period = 100;        // the initial period
  int max_iterations = 0;  // 0: until the schedule ends
  double min_step = 0.0;   // stop once T falls below this
  /// Stop once two periods in a row after the initial phase raised the
  /// bound by less than this fraction of it (0: never). The schedule's tail of
  /// ever smaller steps then adds almost nothing and costs most of its time.
  double stall = 0.0;
};

/// `evaluate(pi, g)` returns w(π) and sets g to the subgradient (degree −
/// target per entry; all zero means the structure is feasible, hence
/// optimal). `pi` is the start (a warm start, or zeros).
template <typename Evaluate>
AscentResult subgradient_ascent(std::vector<double> pi, Evaluate&& evaluate,
                                const AscentSchedule& schedule, const SearchBudget& budget) {
  const std::size_t n = pi.size();
  std::vector<double> g(n, 0.0), last(n, 0.0);
  AscentResult out;
  const auto norm = [&] {
    double s = 0.0;
    for (double x : g)
      s += x * x;
    return s;
  };
  double w = evaluate(pi, g);
  out.iterations = 1;
  out.bound = w;
  out.pi = pi;
  double norm2 = norm();
  if (norm2 == 0.0) {
    out.optimal = true;
    return out;
  }
  last = g;
  double best_norm = norm2;
  bool initial = true;
  int stalled = 0;  // periods in a row that gained less than `stall`
  double t = schedule.step;
  int period = std::max(1, schedule.period);
  for (; period > 0 && t > schedule.min_step && norm2 != 0.0; period /= 2, t /= 2) {
    const double period_start = out.bound;
    const bool was_initial = initial;
    for (int p = 1; p <= period && norm2 != 0.0; ++p) {
      if (budget.expired_now() ||
          (schedule.max_iterations > 0 && out.iterations >= schedule.max_iterations)) {
        return out;
      }
      for (std::size_t i = 0; i < n; ++i) {
        if (g[i] != 0.0) pi[i] += t * (0.7 * g[i] + 0.3 * last[i]);
      }
      last = g;
      w = evaluate(pi, g);
      ++out.iterations;
      norm2 = norm();
      if (w > out.bound || (w == out.bound && norm2 < best_norm)) {
        out.bound = w;
        out.pi = pi;
        best_norm = norm2;
        if (norm2 == 0.0) out.optimal = true;
        if (initial) t *= 2;
        if (p == period) period = std::min(2 * period, schedule.period);
      } else if (initial && p > period / 2) {
        initial = false;  // the step has found its scale
        p = 0;
        t *= 0.75;
      }
    }
    if (schedule.stall > 0.0 && !was_initial && !initial &&
        out.bound - period_start <= schedule.stall * std::abs(out.bound)) {
      if (++stalled == 2) return out;
    } else {
      stalled = 0;
    }
  }
  return out;
}

}  // namespace uavroute
