#include "core/best_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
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

}  // namespace

SearchInstance search_instance(const Problem& problem) {
  std::vector<SearchVehicle> vehicles;
  for (const Uav& u : problem.uavs) {
    SearchVehicle v;
    v.start = u.pose;
    v.end = u.home_pose().point();
    v.turn_radius = u.turn_radius;
    vehicles.push_back(v);
  }
  std::vector<Point> dests;
  for (const Destination& d : problem.destinations)
    dests.push_back(d.at);
  return SearchInstance(std::move(vehicles), std::move(dests));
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
  const OptimiserResult r = optimise_plan(inst, start_from(chapter, m), o);
  Solution s;
  s.algorithm = "best";
  for (const Route& route : r.routes) {
    // A UAV with nothing to do and home where it is does not fly.
    if (route.sequence.empty() && route.length == 0.0) continue;
    s.routes.push_back(route);
  }
  s.cost = r.cost;
  s.lower_bound = std::max(mva.lower_bound, bound.bound);
  return s;
}

}  // namespace uavroute
