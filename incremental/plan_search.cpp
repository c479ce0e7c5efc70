#include "incremental/plan_search.hpp"

#include <algorithm>

#include "core/fleet_best.hpp"
#include "core/optimiser.hpp"
#include "core/search_instance.hpp"

namespace uavroute {

namespace {

SearchInstance instance_of(const PlanJob& job) {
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
  return SearchInstance(std::move(vehicles), job.points, Objective(job.objective, job.priorities));
}

bool ranged(const PlanJob& job) {
  return std::any_of(job.vehicles.begin(), job.vehicles.end(),
                     [](const Uav& u) { return u.max_length.has_value(); });
}

bool leaves_out(const PlanJob& job) {
  std::size_t served = 0;
  for (const auto& r : job.routes)
    served += r.size();
  return served < job.destinations.size();
}

// One search in this many of a capped mission that flies max_uavs UAVs
// hands one flying UAV's route to an idle one before it starts.
constexpr std::uint64_t kHandOverEvery = 4;

// The vehicles a capped mission's search may use: those with stops, and as
// many idle ones as the cap leaves room for (a different few for each seed).
// No move of the optimiser can then give stops to more than max_uavs
// vehicles: the others are not in its instance.
std::vector<std::size_t> searched_vehicles(const PlanJob& job, std::uint64_t seed) {
  std::vector<std::size_t> flying, idle, out;
  for (std::size_t v = 0; v < job.vehicles.size(); ++v)
    (job.routes[v].empty() ? idle : flying).push_back(v);
  if (!job.max_uavs || *job.max_uavs >= job.vehicles.size()) {
    out.resize(job.vehicles.size());
    for (std::size_t v = 0; v < out.size(); ++v)
      out[v] = v;
    return out;
  }
  out = flying;
  const std::size_t room = *job.max_uavs > flying.size() ? *job.max_uavs - flying.size() : 0;
  if (room == 0 && !idle.empty() && !flying.empty() && seed % kHandOverEvery == 0) {
    // Which UAVs fly is a choice too: an idle one takes over the route of a
    // flying one (restricted() moves it), and the search goes on from there.
    // Both picks from the seed's bits above the hand-over's turn (the seed
    // is a multiple of kHandOverEvery here), so every pair comes up.
    const std::uint64_t turn = seed / kHandOverEvery;
    out[turn % flying.size()] = idle[(turn / flying.size()) % idle.size()];
    std::sort(out.begin(), out.end());
    return out;
  }
  for (std::size_t k = 0; k < std::min(room, idle.size()); ++k)
    out.push_back(idle[(seed + k) % idle.size()]);
  std::sort(out.begin(), out.end());
  return out;
}

// The job restricted to those vehicles. A flying vehicle left out hands its
// route to the idle one that took its place (the only idle one in the set
// when it is a hand-over), so every destination stays in the job.
PlanJob restricted(const PlanJob& job, const std::vector<std::size_t>& vehicles) {
  PlanJob sub = job;
  sub.uavs.clear(), sub.vehicles.clear(), sub.routes.clear(), sub.headings.clear();
  sub.settled.clear();
  std::vector<char> in(job.vehicles.size(), 0);
  for (std::size_t v : vehicles)
    in[v] = 1;
  std::size_t handed = job.vehicles.size();  // the flying vehicle left out, if any
  for (std::size_t v = 0; v < job.vehicles.size(); ++v) {
    if (!in[v] && !job.routes[v].empty()) handed = v;
  }
  for (std::size_t v : vehicles) {
    const bool taker = handed < job.vehicles.size() && job.routes[v].empty();
    const std::size_t from = taker ? handed : v;
    sub.uavs.push_back(job.uavs[v]);
    sub.vehicles.push_back(job.vehicles[v]);
    sub.routes.push_back(job.routes[from]);
    sub.headings.push_back(job.headings[from]);
    sub.settled.push_back(taker ? 0 : job.settled[v]);
  }
  return sub;
}

PlanSearchResult search_all(const PlanJob& job, const PlanSearchOptions& options);

}  // namespace

PlanSearchResult search_plan(const PlanJob& job, const PlanSearchOptions& options) {
  const std::vector<std::size_t> vehicles = searched_vehicles(job, options.seed);
  if (vehicles.size() == job.vehicles.size()) return search_all(job, options);
  PlanSearchResult sub = search_all(restricted(job, vehicles), options);
  PlanSearchResult out;
  out.cost = sub.cost;
  // A hand-over's search starts from the handed plan, not the served one:
  // that it found nothing better than the hand-over does not make the
  // hand-over itself worthless. Offer it; apply_plan judges it against the
  // served plan.
  std::vector<char> in(job.vehicles.size(), 0);
  for (std::size_t v : vehicles)
    in[v] = 1;
  bool handed = false;
  for (std::size_t v = 0; v < job.vehicles.size(); ++v)
    handed = handed || (!in[v] && !job.routes[v].empty());
  out.improved = sub.improved || handed;
  out.routes.resize(job.vehicles.size());
  out.headings.resize(job.vehicles.size());
  for (std::size_t k = 0; k < vehicles.size(); ++k) {
    out.routes[vehicles[k]] = std::move(sub.routes[k]);
    out.headings[vehicles[k]] = std::move(sub.headings[k]);
  }
  return out;
}

namespace {

PlanSearchResult search_all(const PlanJob& job, const PlanSearchOptions& options) {
  const SearchInstance instance = instance_of(job);
  OptimiserOptions o;
  o.seed = options.seed;
  o.iterations = options.iterations;
  o.time_limit = options.seconds;
  o.stop = options.stop;
  o.headings = options.headings;
  o.temperature = options.temperature;
  o.warm = options.warm;
  StartPlan start;
  // Which destinations to serve, when the ranges leave some out, is a
  // choice over the whole plan that the served one made greedily, change
  // by change (first come, first served). One search in `restart_every`
  // therefore starts where `best` does — insertion by priority from empty
  // routes, a cold search at best's temperature — and the mission keeps
  // whichever serves more priority, then has the better objective.
  const bool restart =
      options.cold ||
      (options.restart_every > 0 && options.seed % options.restart_every == 0 && leaves_out(job));
  if (restart) {
    start = insertion_start(instance);
    o.temperature = OptimiserOptions{}.temperature;
    o.warm = false;
  } else {
    start.routes = job.routes;
    start.headings = job.headings;
    start.settled = job.settled;
  }
  OptimiserResult r = optimise_plan(instance, start, o);
  // Ranges are judged on straight lengths while searching: where the
  // search chose what to serve, a flown route may break its range; it
  // gives up stops until it fits, as best's plans do (fit_flown_ranges),
  // and the mission judges the plan by what it then serves.
  if (ranged(job)) fit_flown_ranges(instance, r.routes, r.unassigned, options.headings);
  PlanSearchResult out;
  out.cost = r.cost;
  out.improved = r.improved || restart;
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

}  // namespace

}  // namespace uavroute
