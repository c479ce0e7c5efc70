#include "core/best_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/fleet_best.hpp"
#include "core/forest_bound.hpp"
#include "core/optimiser.hpp"
#include "core/routing.hpp"

namespace uavroute {

namespace {

StartPlan start_from(const Solution& s, std::size_t m) {
  StartPlan start;
  start.routes.resize(m);
  start.headings.resize(m);
  for (const Route& r : s.routes) {
    start.routes[r.uav].assign(r.sequence.begin(), r.sequence.end());
    for (std::size_t i = 0; i < r.sequence.size(); ++i)
      start.headings[r.uav].push_back(r.legs[i].arrival_heading);
  }
  return start;
}

Solution solution_of(const Problem& problem, const std::vector<Route>& flown,
                     const std::vector<std::uint32_t>& unassigned) {
  Solution s;
  s.algorithm = "best";
  s.objective = problem.objective;
  for (Route route : flown) {
    // A UAV with nothing to do and home where it is does not fly.
    if (route.sequence.empty() && route.length == 0.0) continue;
    const Uav& u = problem.uavs[route.uav];
    route.range_short = route.sequence.empty() && u.max_length && route.length > *u.max_length;
    s.routes.push_back(route);
  }
  set_times(problem, s.routes);
  std::vector<std::uint32_t> out = unassigned;
  std::sort(out.begin(), out.end());
  for (std::uint32_t d : out)
    s.unassigned.push_back({d, "range"});
  s.cost =
      problem.objective == ObjectiveKind::makespan ? makespan(s.routes) : total_length(s.routes);
  return s;
}

// The bound of the problem's objective (docs/algorithms.md): over every
// destination some vehicle can reach, when the plan serves all of those;
// otherwise (a choice between destinations was made) only what every plan
// flies: each UAV's straight way home.
double constrained_bound(const Problem& problem, const SearchInstance& inst,
                         const std::vector<std::uint32_t>& unassigned, double all_bound) {
  const std::vector<std::uint32_t> forced = unreachable(inst);
  std::vector<char> served(inst.destinations(), 1);
  for (std::uint32_t d : forced)
    served[d] = 0;
  const bool chosen = std::any_of(unassigned.begin(), unassigned.end(),
                                  [&](std::uint32_t d) { return served[d] != 0; });
  const bool mak = problem.objective == ObjectiveKind::makespan;
  if (chosen)
    return mak ? makespan_bound(inst, std::vector<char>(inst.destinations(), 0), 0.0)
               : idle_length(inst);
  double total = all_bound;
  if (!forced.empty()) {  // the bound of the problem without the forced-out destinations
    Problem reduced = problem;
    reduced.destinations.clear();
    for (std::uint32_t d = 0; d < inst.destinations(); ++d) {
      if (served[d]) reduced.destinations.push_back(problem.destinations[d]);
    }
    total = solve_mva(reduced).lower_bound;
  }
  total = std::max(total, idle_length(inst));
  return mak ? makespan_bound(inst, served, total) : total;
}

}  // namespace

SearchInstance search_instance(const Problem& problem) {
  std::vector<SearchVehicle> vehicles;
  for (const Uav& u : problem.uavs) {
    SearchVehicle v;
    v.start = u.pose;
    v.end = u.home_pose().point();
    v.turn_radius = u.turn_radius;
    v.speed = u.speed;
    if (u.max_length) v.max_length = *u.max_length;
    vehicles.push_back(v);
  }
  std::vector<Point> dests;
  std::vector<std::uint32_t> priorities;
  for (const Destination& d : problem.destinations) {
    dests.push_back(d.at);
    priorities.push_back(d.priority);
  }
  return SearchInstance(std::move(vehicles), std::move(dests),
                        Objective(problem.objective, std::move(priorities)));
}

Solution best_search(const Problem& problem, const BestSearchOptions& options) {
  validate(problem);
  if (problem.uavs.empty())
    throw Error(Errc::invalid_argument, "uavs", "best needs at least one UAV");
  if (!(options.time_limit >= 0.0)) {
    throw Error(Errc::invalid_argument, "time_limit", "must be a number of seconds >= 0");
  }
  if (options.headings < 1) throw Error(Errc::invalid_argument, "headings", "at least 1");
  const std::size_t m = problem.uavs.size();
  const SearchInstance inst = search_instance(problem);
  // The chapter's routes: the start, and the guarantee.
  const Solution mva = solve_mva(problem);
  Solution chapter = mva;
  if (m == 1) {
    const Solution alt = solve_alternating(problem);
    if (alt.cost < chapter.cost) chapter = alt;
  }
  // The bound first, with at most a fifth of the time; the search gets
  // what is left.
  const auto t0 = std::chrono::steady_clock::now();
  const double limit = options.time_limit > 0.0 ? options.time_limit : 0.0;
  ForestBound bound;
  {
    const SearchBudget budget(limit > 0.0 ? 0.2 * limit : 0.0,
                              std::numeric_limits<std::uint64_t>::max(), options.stop);
    bound = forest_bound(inst, budget);
  }
  const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  OptimiserOptions o;
  o.seed = options.seed;
  o.iterations = options.iterations;
  o.time_limit = limit > 0.0 ? std::max(1e-3, limit - spent) : 0.0;
  o.stop = options.stop;
  o.headings = options.headings;
  if (!constrained(problem)) {
    const OptimiserResult r = optimise_plan(inst, start_from(chapter, m), o);
    Solution s = solution_of(problem, r.routes, {});
    s.lower_bound = std::max(mva.lower_bound, bound.bound);
    return s;
  }
  // Makespan or ranges: the chapter's routes start only when they keep
  // every range and the objective is theirs; otherwise insertion by the
  // objective spreads the work over the fleet.
  StartPlan start = start_from(chapter, m);
  if (problem.objective != ObjectiveKind::total || !start_within_ranges(inst, start)) {
    start = insertion_start(inst);
  }
  OptimiserResult r = optimise_plan(inst, start, o);
  fit_flown_ranges(inst, r.routes, r.unassigned, options.headings);
  Solution s = solution_of(problem, r.routes, r.unassigned);
  s.lower_bound =
      constrained_bound(problem, inst, r.unassigned, std::max(mva.lower_bound, bound.bound));
  return s;
}

}  // namespace uavroute
