#include "core/optimiser.hpp"

#include <algorithm>

#include <cmath>
#include <limits>

#include "core/dubins_moves.hpp"
#include "core/error.hpp"
#include "core/fleet_anneal.hpp"
#include "core/fleet_plan.hpp"
#include "core/route_flight.hpp"
#include "core/ruin_recreate.hpp"
#include "core/tour_search.hpp"

namespace uavroute {

namespace {

using Node = FleetPlan::Node;

double total(const std::vector<Route>& routes) {
  double s = 0.0;
  for (const Route& r : routes)
    s += r.length;
  return s;
}

// The objective's value of flown routes (one per vehicle).
double value(const SearchInstance& inst, const std::vector<Route>& routes) {
  std::vector<double> lengths;
  for (const Route& r : routes)
    lengths.push_back(r.length);
  return inst.objective().value(lengths);
}

void check_start(const SearchInstance& inst, const StartPlan& start) {
  if (start.routes.size() != inst.vehicles()) {
    throw Error(Errc::invalid_argument, "routes", "one route per vehicle");
  }
  if (!start.headings.empty() && start.headings.size() != inst.vehicles()) {
    throw Error(Errc::invalid_argument, "headings", "none, or one list per vehicle");
  }
  for (std::size_t v = 0; v < start.headings.size(); ++v) {
    if (!start.headings[v].empty() && start.headings[v].size() != start.routes[v].size()) {
      throw Error(Errc::invalid_argument, "headings[" + std::to_string(v) + "]",
                  "one heading per destination of the route");
    }
    for (Angle h : start.headings[v]) {
      if (!std::isfinite(h)) {
        throw Error(Errc::non_finite, "headings[" + std::to_string(v) + "]", "not finite");
      }
    }
  }
}

const std::vector<Angle>& start_headings(const StartPlan& start, std::size_t v) {
  static const std::vector<Angle> none;
  return v < start.headings.size() ? start.headings[v] : none;
}

// Each destination's arrival heading in the start plan (NaN where the start
// gives none).
std::vector<Angle> headings_by_destination(const SearchInstance& inst, const StartPlan& start) {
  std::vector<Angle> out(inst.destinations(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t v = 0; v < start.headings.size(); ++v) {
    for (std::size_t i = 0; i < start.headings[v].size(); ++i)
      out[start.routes[v][i]] = start.headings[v][i];
  }
  return out;
}

// Extra heading candidates for a route whose order the search changed: each
// stop's heading in the start plan (so that what the headings were before
// stays on offer to the DP wherever the neighbourhood did not change), or,
// for a stop with none, the bearing from it to the next stop (or the end).
// Empty when the start gives no headings at all.
std::vector<Angle> candidate_headings(const SearchInstance& inst, std::size_t v,
                                      const std::vector<Node>& stops,
                                      const std::vector<Angle>& previous) {
  if (std::all_of(previous.begin(), previous.end(), [](Angle a) { return std::isnan(a); })) {
    return {};
  }
  std::vector<Angle> out;
  out.reserve(stops.size());
  for (std::size_t i = 0; i < stops.size(); ++i) {
    if (!std::isnan(previous[stops[i]])) {
      out.push_back(previous[stops[i]]);
      continue;
    }
    const Point p = inst.point(stops[i]);
    const Point q = i + 1 < stops.size() ? inst.point(stops[i + 1]) : inst.vehicle(v).end;
    out.push_back(mod2pi(std::atan2(q.y - p.y, q.x - p.x)));
  }
  return out;
}

// Iterated local search on vehicle v's order (every other route empty).
void search_one(FleetPlan& plan, std::size_t v, SearchBudget& budget, SearchRandom& rng) {
  const SearchInstance& inst = plan.instance();
  const std::vector<Node> stops = plan.stops(v);
  std::vector<Point> pts;
  for (Node d : stops)
    pts.push_back(inst.point(d));
  std::vector<std::size_t> identity(stops.size());
  for (std::size_t i = 0; i < identity.size(); ++i)
    identity[i] = i;
  const auto order = optimise_route_order(inst.vehicle(v).start.point(), pts, inst.vehicle(v).end,
                                          identity, budget, rng);
  std::vector<Node> next;
  for (std::size_t i : order)
    next.push_back(stops[i]);
  const double before = plan.length(v);
  plan.set_route(v, next);
  if (!(plan.length(v) <= before) || !inst.objective().allows(inst.vehicle(v), plan.length(v))) {
    plan.set_route(v, stops);
  }
}

// With every vehicle starting and ending at one and the same point, no
// range and the total objective, one vehicle flying everything is optimal:
// joining two routes at the shared depot never lengthens them (triangle
// inequality). Returns that vehicle (the smallest turning radius), or -1.
// (Not so when start and end differ: the idle vehicle still flies start →
// end, and joining can cost up to that leg.)
std::ptrdiff_t merged_vehicle(const SearchInstance& inst) {
  if (inst.objective().kind() != ObjectiveKind::total || inst.vehicles() < 2) return -1;
  std::ptrdiff_t best = 0;
  for (std::size_t v = 0; v < inst.vehicles(); ++v) {
    const SearchVehicle& x = inst.vehicle(v);
    if (!(x.start.point() == inst.vehicle(0).start.point()) || !(x.end == x.start.point()) ||
        std::isfinite(x.max_length)) {
      return -1;
    }
    if (x.turn_radius < inst.vehicle(static_cast<std::size_t>(best)).turn_radius) {
      best = static_cast<std::ptrdiff_t>(v);
    }
  }
  return best;
}

// Whether some Dubins vehicle's legs will be a few turning radii: the
// destinations' mean nearest-neighbour distance under 3 r (a tour's mean
// leg is about 1.2–1.5 times that; dubins_moves.hpp pays below 4 r).
bool dense_fleet(const SearchInstance& inst) {
  for (std::size_t v = 0; v < inst.vehicles(); ++v) {
    if (inst.vehicle(v).turn_radius > 0.0 && inst.scale() < 3.0 * inst.vehicle(v).turn_radius) {
      return true;
    }
  }
  return false;
}

}  // namespace

OptimiserResult optimise_plan(const SearchInstance& inst, const StartPlan& start,
                              const OptimiserOptions& options) {
  check_start(inst, start);
  if (options.headings < 1) throw Error(Errc::invalid_argument, "headings", "at least 1");
  if (std::isnan(options.time_limit)) {
    throw Error(Errc::invalid_argument, "time_limit", "a number of seconds (≤ 0: none)");
  }
  if (!(std::isfinite(options.temperature) && options.temperature >= 0.0)) {
    throw Error(Errc::invalid_argument, "temperature", "must be finite and >= 0");
  }
  OptimiserResult out;
  const std::size_t m = inst.vehicles();
  // The start as flown now.
  std::vector<Route> start_routes;
  for (std::size_t v = 0; v < m; ++v)
    start_routes.push_back(fly_route(inst, v, start.routes[v], start_headings(start, v)));
  out.start_cost = total(start_routes);
  FleetPlan plan(inst, start.routes);
  const bool complete = plan.unassigned().empty();
  if (!complete) {  // destinations in no route go where they cost least
    const RuinRecreate placer(inst);
    for (Node d : std::vector<Node>(plan.unassigned())) {
      const auto p = placer.best_position(plan, d, nullptr);
      if (p.route != FleetPlan::kUnassigned) plan.insert(d, p.route, p.slot);
    }
  }
  SearchBudget budget(options.time_limit, options.iterations, options.stop);
  SearchRandom rng(options.seed);
  // Where a Dubins vehicle's legs will be a few radii, the order found with
  // straight legs is only a start: the straight search stops after 10
  // iterations per destination (a count, so the run stays deterministic)
  // and leaves the rest of the time to the moves judged by real lengths.
  SearchBudget straight = dense_fleet(inst)
                              ? budget.child(std::min<std::uint64_t>(
                                    options.iterations, 10 * inst.destinations() + 100))
                              : budget;
  const std::ptrdiff_t merged = merged_vehicle(inst);
  // Destinations left out by the ranges: which ones a route serves is a
  // choice too, which ruin and recreate makes (for one vehicle as well).
  const bool selective = !plan.unassigned().empty();
  if (m == 1 && !selective) {
    search_one(plan, 0, straight, rng);
  } else if (merged >= 0) {
    const std::size_t v = static_cast<std::size_t>(merged);
    std::vector<Node> all;
    for (std::size_t r = 0; r < m; ++r) {
      all.insert(all.end(), plan.stops(r).begin(), plan.stops(r).end());
      if (r != v) plan.set_route(r, {});
    }
    plan.set_route(v, all);
    search_one(plan, v, straight, rng);
  } else if (m > 1 || selective) {
    AnnealOptions anneal;
    anneal.temperature = options.temperature;
    anneal.epoch = options.epoch;
    anneal.warm = options.warm;
    anneal_fleet(plan, straight, rng, anneal);
  }
  out.iterations = straight.iterations_done();
  const std::vector<Angle> previous = headings_by_destination(inst, start);
  for (std::size_t v = 0; v < m; ++v) {
    const bool same = plan.stops(v) == start.routes[v];
    if (same && v < start.settled.size() && start.settled[v] && !start_headings(start, v).empty()) {
      out.routes.push_back(start_routes[v]);  // flown by the DP before, in this order
      continue;
    }
    out.routes.push_back(plan_route(
        inst, v, plan.stops(v), options.headings,
        same ? start_headings(start, v) : candidate_headings(inst, v, plan.stops(v), previous)));
    if (dense_for_dubins(inst, v, plan.stops(v))) {  // legs of a few radii: real lengths decide
      const std::vector<std::uint32_t> order(out.routes[v].sequence.begin(),
                                             out.routes[v].sequence.end());
      out.routes[v] = improve_dubins_route(inst, v, order, arrival_headings(out.routes[v]),
                                           options.headings, budget);
    }
    // An unchanged order is never flown worse than it is now.
    if (same && start_routes[v].length < out.routes[v].length) out.routes[v] = start_routes[v];
  }
  out.cost = total(out.routes);
  // Ranges are judged on straight lengths during the search; a Dubins
  // flight is longer, so the flown routes are checked again.
  const auto within_ranges = [&](const std::vector<Route>& routes) {
    for (std::size_t v = 0; v < m; ++v) {
      if (!inst.objective().allows(inst.vehicle(v), routes[v].length)) return false;
    }
    return true;
  };
  const bool start_ok = within_ranges(start_routes);
  const bool better = value(inst, out.routes) < value(inst, start_routes);
  if (complete && (!better || (start_ok && !within_ranges(out.routes)))) {
    out.routes = start_routes;
    out.cost = out.start_cost;
  }
  out.unassigned = plan.unassigned();
  out.improved = value(inst, out.routes) < value(inst, start_routes) || !complete;
  return out;
}

}  // namespace uavroute
