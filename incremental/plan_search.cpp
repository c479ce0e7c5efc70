#include "incremental/plan_search.hpp"

#include "core/optimiser.hpp"
#include "core/search_instance.hpp"

namespace uavroute {

PlanSearchResult search_plan(const PlanJob& job, const PlanSearchOptions& options) {
  std::vector<SearchVehicle> vehicles;
  vehicles.reserve(job.vehicles.size());
  for (const Uav& u : job.vehicles) {
    SearchVehicle v;
    v.start = u.pose;
    v.end = u.home_pose().point();
    v.turn_radius = u.turn_radius;
    v.speed = u.speed;
    if (u.max_length) v.max_length = *u.max_length;
    vehicles.push_back(v);
  }
  const SearchInstance instance(std::move(vehicles), job.points,
                                Objective(job.objective, job.priorities));
  StartPlan start;
  start.routes = job.routes;
  start.headings = job.headings;
  start.settled = job.settled;
  OptimiserOptions o;
  o.seed = options.seed;
  o.iterations = options.iterations;
  o.time_limit = options.seconds;
  o.stop = options.stop;
  o.headings = options.headings;
  o.temperature = options.temperature;
  o.warm = options.warm;
  const OptimiserResult r = optimise_plan(instance, start, o);
  PlanSearchResult out;
  out.cost = r.cost;
  out.improved = r.improved;
  for (const Route& route : r.routes) {
    std::vector<std::uint32_t> order;
    std::vector<Angle> headings;
    for (std::size_t i = 0; i < route.sequence.size(); ++i) {
      order.push_back(static_cast<std::uint32_t>(route.sequence[i]));
      headings.push_back(route.legs[i].arrival_heading);
    }
    out.routes.push_back(std::move(order));
    out.headings.push_back(std::move(headings));
  }
  return out;
}

}  // namespace uavroute
