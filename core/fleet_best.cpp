#include "core/fleet_best.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/fleet_plan.hpp"
#include "core/route_flight.hpp"

namespace uavroute {

namespace {

using Node = FleetPlan::Node;

// The straight round trip of vehicle v through destination d.
double round_trip(const SearchInstance& inst, std::size_t v, std::uint32_t d) {
  return inst.cost(inst.start_node(v), d) + inst.cost(d, inst.end_node(v));
}

struct Choice {
  std::size_t route = FleetPlan::kUnassigned;
  std::size_t slot = 0;
  double delta = std::numeric_limits<double>::infinity();
};

Choice cheapest(const FleetPlan& plan, Node d) {
  const SearchInstance& inst = plan.instance();
  const Objective& o = inst.objective();
  Choice best;
  const auto consider = [&](std::size_t r, std::size_t q) {  // between slots q and q + 1
    const Node x = plan.at(r, q), y = plan.at(r, q + 1);
    const double len = plan.length(r) + inst.cost(x, d) + inst.cost(d, y) - inst.cost(x, y);
    if (!o.allows(inst.vehicle(r), len)) return;
    const double delta = o.delta(plan.lengths(), r, len);
    if (delta < best.delta) best = {r, q + 1, delta};
  };
  for (std::uint32_t w : inst.wide_neighbours(d)) {
    const Node r = plan.route_of(w);
    if (r == FleetPlan::kUnassigned) continue;
    consider(r, plan.slot_of(w) - 1);
    consider(r, plan.slot_of(w));
  }
  for (std::size_t r = 0; r < plan.route_count(); ++r) {
    consider(r, 0);
    if (plan.size(r) > 0) consider(r, plan.size(r));
  }
  return best;
}

}  // namespace

bool constrained(const Problem& problem) {
  if (problem.objective != ObjectiveKind::total) return true;
  return std::any_of(problem.uavs.begin(), problem.uavs.end(),
                     [](const Uav& u) { return u.max_length.has_value(); });
}

StartPlan insertion_start(const SearchInstance& inst) {
  const std::size_t n = inst.destinations(), m = inst.vehicles();
  const Objective& o = inst.objective();
  std::vector<double> depot(n, std::numeric_limits<double>::infinity());
  for (std::uint32_t d = 0; d < n; ++d) {
    for (std::size_t v = 0; v < m; ++v)
      depot[d] = std::min(depot[d], inst.cost(d, inst.start_node(v)));
  }
  std::vector<Node> order(n);
  for (Node d = 0; d < n; ++d)
    order[d] = d;
  std::stable_sort(order.begin(), order.end(), [&](Node a, Node b) {
    if (o.priority(a) != o.priority(b)) return o.priority(a) > o.priority(b);
    return depot[a] > depot[b];
  });
  FleetPlan plan(inst, std::vector<std::vector<Node>>(m));
  for (Node d : order) {
    const Choice c = cheapest(plan, d);
    if (c.route != FleetPlan::kUnassigned) plan.insert(d, c.route, c.slot);
  }
  StartPlan start;
  for (std::size_t v = 0; v < m; ++v)
    start.routes.push_back(plan.stops(v));
  return start;
}

bool start_within_ranges(const SearchInstance& inst, const StartPlan& start) {
  const FleetPlan plan(inst, start.routes);
  for (std::size_t v = 0; v < inst.vehicles(); ++v) {
    if (!inst.objective().allows(inst.vehicle(v), plan.length(v))) return false;
  }
  return true;
}

void fit_flown_ranges(const SearchInstance& inst, std::vector<Route>& routes,
                      std::vector<std::uint32_t>& unassigned, int headings) {
  const Objective& o = inst.objective();
  for (std::size_t v = 0; v < routes.size(); ++v) {
    while (!routes[v].sequence.empty() && !o.allows(inst.vehicle(v), routes[v].length)) {
      std::vector<std::uint32_t> stops(routes[v].sequence.begin(), routes[v].sequence.end());
      std::size_t worst = 0;
      double worst_saving = -1.0;
      for (std::size_t i = 0; i < stops.size(); ++i) {
        const std::uint32_t prev = i == 0 ? inst.start_node(v) : stops[i - 1];
        const std::uint32_t next = i + 1 == stops.size() ? inst.end_node(v) : stops[i + 1];
        const double saving =
            inst.cost(prev, stops[i]) + inst.cost(stops[i], next) - inst.cost(prev, next);
        const bool lower = o.priority(stops[i]) < o.priority(stops[worst]);
        const bool same = o.priority(stops[i]) == o.priority(stops[worst]);
        if (worst_saving < 0.0 || lower || (same && saving > worst_saving)) {
          worst = i, worst_saving = saving;
        }
      }
      unassigned.push_back(stops[worst]);
      stops.erase(stops.begin() + static_cast<std::ptrdiff_t>(worst));
      routes[v] = plan_route(inst, v, stops, headings);
    }
  }
}

std::vector<std::uint32_t> unreachable(const SearchInstance& inst) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t d = 0; d < inst.destinations(); ++d) {
    bool some = false;
    for (std::size_t v = 0; v < inst.vehicles() && !some; ++v)
      some = inst.objective().allows(inst.vehicle(v), round_trip(inst, v, d));
    if (!some) out.push_back(d);
  }
  return out;
}

double makespan_bound(const SearchInstance& inst, const std::vector<char>& served, double total) {
  double bound = 0.0, speeds = 0.0;
  for (std::size_t v = 0; v < inst.vehicles(); ++v) {
    const SearchVehicle& x = inst.vehicle(v);
    bound = std::max(bound, inst.cost(inst.start_node(v), inst.end_node(v)) / x.speed);
    speeds += x.speed;
  }
  for (std::uint32_t d = 0; d < inst.destinations(); ++d) {
    if (!served[d]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < inst.vehicles(); ++v) {
      const double trip = round_trip(inst, v, d);
      if (inst.objective().allows(inst.vehicle(v), trip)) {
        best = std::min(best, trip / inst.vehicle(v).speed);
      }
    }
    if (std::isfinite(best)) bound = std::max(bound, best);
  }
  if (speeds > 0.0) bound = std::max(bound, total / speeds);
  return bound;
}

double idle_length(const SearchInstance& inst) {
  double s = 0.0;
  for (std::size_t v = 0; v < inst.vehicles(); ++v)
    s += inst.cost(inst.start_node(v), inst.end_node(v));
  return s;
}

}  // namespace uavroute
