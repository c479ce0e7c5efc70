#include "core/fleet_anneal.hpp"

#include <algorithm>
#include <cmath>

#include "core/fleet_search.hpp"
#include "core/ruin_recreate.hpp"
#include "core/tour_search.hpp"

namespace uavroute {

namespace {

using Node = FleetPlan::Node;

std::vector<std::vector<Node>> snapshot(const FleetPlan& plan) {
  std::vector<std::vector<Node>> out(plan.route_count());
  for (std::size_t r = 0; r < plan.route_count(); ++r)
    out[r] = plan.stops(r);
  return out;
}

}  // namespace

bool polish_route(FleetPlan& plan, std::size_t r, const SearchBudget& budget, SearchRandom& rng,
                  std::uint64_t kicks) {
  const SearchInstance& inst = plan.instance();
  const std::vector<Node>& stops = plan.stops(r);
  if (stops.size() < 3) return false;
  std::vector<Point> pts;
  pts.reserve(stops.size());
  for (Node d : stops)
    pts.push_back(inst.point(d));
  std::vector<std::size_t> identity(stops.size());
  for (std::size_t i = 0; i < identity.size(); ++i)
    identity[i] = i;
  SearchBudget phase = budget.child(kicks);
  const auto order = optimise_route_order(inst.vehicle(r).start.point(), pts, inst.vehicle(r).end,
                                          identity, phase, rng);
  if (order == identity) return false;
  std::vector<Node> next;
  next.reserve(order.size());
  for (std::size_t i : order)
    next.push_back(stops[i]);
  const std::vector<double> before = plan.lengths();
  std::vector<Node> old = stops;
  plan.set_route(r, std::move(next));
  const Objective& o = inst.objective();
  if (o.allows(inst.vehicle(r), plan.length(r)) && o.delta(before, r, plan.length(r)) < 0.0) {
    return true;
  }
  plan.set_route(r, std::move(old));
  return false;
}

void anneal_fleet(FleetPlan& plan, SearchBudget& budget, SearchRandom& rng,
                  const AnnealOptions& options) {
  const SearchInstance& inst = plan.instance();
  const std::size_t n = inst.destinations();
  if (n == 0) return;
  FleetSearch ls(plan);
  if (!options.warm) {  // a cold start: every destination's moves, every route's
    ls.enqueue_all();
    ls.optimise(budget);
    for (std::size_t r = 0; r < plan.route_count(); ++r) {
      if (polish_route(plan, r, budget, rng)) {
        for (Node d : plan.stops(r))
          ls.enqueue(d);
      }
    }
    ls.optimise(budget);
  }
  std::vector<std::vector<Node>> best = snapshot(plan);
  double best_cost = plan.cost(), current = best_cost;
  // The priority left out (destinations that fit nowhere within the
  // ranges): less is always better, whatever the cost.
  const Objective& objective = inst.objective();
  double best_lost = objective.priority_of(plan.unassigned()), current_lost = best_lost;
  const RuinRecreate rr(inst);
  std::uint64_t epoch = options.epoch;
  if (epoch == 0) {  // one cooling over a given iteration count, else 20 n and doubling
    epoch = budget.iterations_left() < (std::uint64_t{1} << 40)
                ? budget.iterations_left()
                : std::max<std::uint64_t>(1000, 20 * n);
  }
  std::uint64_t it = 0;
  const double t0 = options.temperature * inst.scale(), tf = t0 / 100.0;
  const double eps = 1e-9 * inst.scale();
  while (budget.next_iteration()) {
    const double progress = static_cast<double>(it) / static_cast<double>(epoch);
    const double t = t0 * std::pow(tf / t0, progress);
    plan.begin_trial();
    const std::vector<Node> removed = rr.ruin(plan, rng);
    // A plan that serves everything keeps only steps that serve everything
    // again: the priorities need not order the insertions (always putting
    // the same ones first trapped the search under makespan and ranges,
    // where the low-priority ones decided which vehicle had room).
    const double lost = objective.priority_of(rr.recreate(plan, rng, current_lost > 0.0));
    if (lost > current_lost) {
      plan.rollback();  // more priority fits nowhere now than before
    } else if (lost < current_lost) {
      plan.commit();  // more served: taken whatever it costs
      current_lost = lost, current = plan.cost();
      if (lost < best_lost) best_lost = lost, best_cost = current, best = snapshot(plan);
    } else {
      // Local search only where it can make the step pay: when the
      // recreated plan already beats the current one (measured: as good
      // per iteration as searching after every step, at about half the cost).
      if (plan.cost() < current) {
        for (Node d : removed)
          ls.enqueue(d);
        ls.optimise(budget);
      }
      const double cost = plan.cost();
      // Accept when cost < current − T · ln U (SISR's form of the rule).
      const double u = std::max(rng.unit(), 1e-300);
      if (t > 0.0 ? cost < current - t * std::log(u) : cost < current - eps) {
        plan.commit();
        current = cost;
        if (cost < best_cost - eps || current_lost < best_lost) {
          best_cost = cost, best_lost = current_lost;
          best = snapshot(plan);
        }
      } else {
        plan.rollback();
      }
    }
    if (++it == epoch) {  // the next cooling, twice as long, from the best plan
      it = 0;
      epoch *= 2;
      plan = FleetPlan(inst, best);
      // Long routes (all the work merged onto few vehicles) gain most from
      // the single-route search: up to 4 kicks per stop on each, and never
      // more kicks in all than the epoch just ended had iterations.
      const std::uint64_t per_stop = std::min<std::uint64_t>(4, epoch / (2 * n));
      for (std::size_t r = 0; r < plan.route_count(); ++r)
        polish_route(plan, r, budget, rng, per_stop * plan.size(r));
      if (plan.cost() < best_cost - eps) best_cost = plan.cost(), best = snapshot(plan);
      current = plan.cost();
      current_lost = best_lost;
    }
  }
  plan = FleetPlan(inst, best);
  if (options.warm) return;
  // The best plan's routes polished once more (cut short by the budget).
  for (std::size_t r = 0; r < plan.route_count(); ++r)
    polish_route(plan, r, budget, rng);
}

}  // namespace uavroute
