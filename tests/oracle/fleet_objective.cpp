#include "tests/oracle/fleet_objective.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "core/geometry.hpp"
#include "tests/oracle/exact.hpp"

namespace uavroute::oracle {

FleetOptimum exact_fleet_objective(const FleetCase& c, ObjectiveKind objective) {
  const std::size_t n = c.destinations.size(), m = c.starts.size();
  if (n > 10 || m == 0 || c.ends.size() != m || c.speeds.size() != m || c.max_length.size() != m ||
      c.priorities.size() != n) {
    throw std::invalid_argument("exact_fleet_objective: bad sizes");
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Point> all(c.destinations);
  all.insert(all.end(), c.starts.begin(), c.starts.end());
  all.insert(all.end(), c.ends.begin(), c.ends.end());
  const CostFn cost = [&](VertexId a, VertexId b) { return distance(all[a], all[b]); };
  std::vector<VertexId> d(n);
  for (std::size_t i = 0; i < n; ++i)
    d[i] = i;
  const std::size_t full = std::size_t{1} << n;
  const bool mak = objective == ObjectiveKind::makespan;
  // best[s]: the least value with the vehicles so far serving exactly s.
  std::vector<double> best(full, inf);
  best[0] = 0.0;
  for (std::size_t v = 0; v < m; ++v) {
    std::vector<Length> own = paths_to(n + v, n + m + v, d, cost);
    for (std::size_t t = 1; t < full; ++t) {
      if (own[t] > c.max_length[v]) own[t] = inf;  // the empty route is always flown
    }
    for (Length& x : own)
      x = mak ? x / c.speeds[v] : x;
    std::vector<double> next(full, inf);
    for (std::size_t s = 0; s < full; ++s) {
      for (std::size_t t = s;; t = (t - 1) & s) {
        const double x = mak ? std::max(best[s & ~t], own[t]) : best[s & ~t] + own[t];
        next[s] = std::min(next[s], x);
        if (t == 0) break;
      }
    }
    best = std::move(next);
  }
  FleetOptimum out{-1.0, inf};
  for (std::size_t s = 0; s < full; ++s) {
    if (best[s] == inf) continue;
    double p = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (s >> i & 1) p += c.priorities[i];
    }
    if (p > out.priority || (p == out.priority && best[s] < out.value)) out = {p, best[s]};
  }
  return out;
}

FleetCase fleet_case(const Problem& p) {
  FleetCase c;
  for (const Destination& d : p.destinations) {
    c.destinations.push_back(d.at);
    c.priorities.push_back(d.priority);
  }
  for (const Uav& u : p.uavs) {
    c.starts.push_back(u.pose.point());
    c.ends.push_back(u.home_pose().point());
    c.speeds.push_back(u.speed);
    c.max_length.push_back(u.max_length.value_or(std::numeric_limits<double>::infinity()));
  }
  return c;
}

}  // namespace uavroute::oracle
