#include "core/ruin_recreate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavroute {

RuinRecreate::RuinRecreate(const SearchInstance& instance, const RuinOptions& options)
    : inst_(instance), options_(options) {
  const std::size_t n = instance.destinations();
  depot_distance_.assign(n, std::numeric_limits<double>::infinity());
  for (std::uint32_t d = 0; d < n; ++d) {
    for (std::uint32_t v : instance.near_vehicles(d)) {
      depot_distance_[d] = std::min(depot_distance_[d], instance.cost(d, instance.start_node(v)));
    }
  }
}

std::vector<RuinRecreate::Node> RuinRecreate::ruin(FleetPlan& plan, SearchRandom& rng) const {
  std::vector<Node> removed;
  const std::size_t n = inst_.destinations();
  std::size_t assigned = 0, used = 0;
  for (std::size_t r = 0; r < plan.route_count(); ++r) {
    assigned += plan.size(r);
    used += plan.size(r) > 0 ? 1 : 0;
  }
  if (assigned == 0) return removed;
  // SISR's sizes: strings of at most l_max, about k_s of them.
  const double avg = static_cast<double>(assigned) / static_cast<double>(used);
  const double l_max = std::min(static_cast<double>(options_.max_string), avg);
  const double ks_max = 4.0 * options_.mean_removed / (1.0 + l_max) - 1.0;
  const std::size_t ks = static_cast<std::size_t>(std::floor(1.0 + rng.unit() * ks_max));
  Node seed = static_cast<Node>(rng.below(n));
  for (std::size_t tries = 0; plan.route_of(seed) == FleetPlan::kUnassigned && tries < 64; ++tries)
    seed = static_cast<Node>(rng.below(n));
  if (plan.route_of(seed) == FleetPlan::kUnassigned) return removed;
  std::vector<Node> ruined;
  const auto walk = [&](Node c) {
    const Node r = plan.route_of(c);
    if (r == FleetPlan::kUnassigned) return;
    if (std::find(ruined.begin(), ruined.end(), r) != ruined.end()) return;
    ruined.push_back(r);
    const std::size_t size = plan.size(r), s = plan.slot_of(c);
    const std::size_t cap =
        std::max<std::size_t>(1, std::min<std::size_t>(size, static_cast<std::size_t>(l_max)));
    const std::size_t len = rng.between(1, cap);
    // A string of `len` consecutive stops that contains c.
    const std::size_t lo = s >= len ? s - len + 1 : 1;
    const std::size_t hi = std::min(s, size - len + 1);
    const std::size_t first = rng.between(lo, hi);
    std::vector<Node> cut(plan.stops(r).begin() + static_cast<std::ptrdiff_t>(first - 1),
                          plan.stops(r).begin() + static_cast<std::ptrdiff_t>(first - 1 + len));
    for (Node x : cut) {
      plan.remove(x);
      removed.push_back(x);
    }
  };
  walk(seed);
  for (std::uint32_t c : near(seed)) {
    if (ruined.size() >= ks) break;
    walk(c);
  }
  return removed;
}

RuinRecreate::Position RuinRecreate::best_position(const FleetPlan& plan, Node d, SearchRandom* rng,
                                                   bool idle) const {
  Position best;
  double best_delta = std::numeric_limits<double>::infinity();
  const Objective& o = inst_.objective();
  const auto consider = [&](std::size_t r, std::size_t q) {  // between slots q and q + 1
    if (rng != nullptr && rng->unit() < options_.blink) return;
    const Node x = plan.at(r, q), y = plan.at(r, q + 1);
    const double add = inst_.cost(x, d) + inst_.cost(d, y) - inst_.cost(x, y);
    const double new_len = plan.length(r) + add;
    if (!o.allows(inst_.vehicle(r), new_len)) return;
    const double delta = o.delta(plan.lengths(), r, new_len);
    if (delta < best_delta) {
      best_delta = delta;
      best = {static_cast<Node>(r), q + 1, delta};
    }
  };
  const std::vector<std::uint32_t>& close = near(d);
  const std::size_t count = std::min(options_.insert_near, close.size());
  for (std::size_t k = 0; k < count; ++k) {
    const Node v = close[k];
    const Node r = plan.route_of(v);
    if (r == FleetPlan::kUnassigned) continue;
    consider(r, plan.slot_of(v) - 1);
    consider(r, plan.slot_of(v));
  }
  for (std::uint32_t w : inst_.near_vehicles(d)) {
    consider(w, 0);
    if (plan.size(w) > 0) consider(w, plan.size(w));
  }
  // An idle vehicle is one position, offered to every destination: the
  // near_vehicles lists name only the few nearest (at a shared base, the
  // same few for everyone), and an idle vehicle out of them would never be
  // given work again — under makespan, the one that should take it. (Not
  // while ranges leave destinations out: there a cheap place in an idle
  // vehicle of short range measured worse for the priority served.)
  if (idle) {
    for (std::size_t r = 0; r < plan.route_count(); ++r) {
      if (plan.size(r) == 0) consider(r, 0);
    }
  }
  if (best.route != FleetPlan::kUnassigned) return best;
  for (std::size_t r = 0; r < plan.route_count(); ++r) {  // nothing near fits: every position
    for (std::size_t q = 0; q <= plan.size(r); ++q)
      consider(r, q);
  }
  return best;
}

std::vector<RuinRecreate::Node> RuinRecreate::recreate(FleetPlan& plan, SearchRandom& rng,
                                                       bool selective) const {
  std::vector<Node> todo = plan.unassigned(), left;
  // SISR's orders: random, farthest from a depot first, nearest first.
  const std::size_t kind = rng.below(10);
  for (std::size_t i = todo.size(); i > 1; --i)
    std::swap(todo[i - 1], todo[rng.below(i)]);
  if (kind >= 5) {
    std::stable_sort(todo.begin(), todo.end(), [&](Node a, Node b) {
      return kind < 8 ? depot_distance_[a] > depot_distance_[b]
                      : depot_distance_[a] < depot_distance_[b];
    });
  }
  // Where ranges leave destinations out, the higher priorities claim the
  // room first.
  const Objective& o = inst_.objective();
  if (selective && o.prioritised()) {
    std::stable_sort(todo.begin(), todo.end(),
                     [&](Node a, Node b) { return o.priority(a) > o.priority(b); });
  }
  for (Node d : todo) {
    const Position p =
        best_position(plan, d, &rng, !selective && o.kind() == ObjectiveKind::makespan);
    if (p.route == FleetPlan::kUnassigned) {
      left.push_back(d);
      continue;
    }
    plan.insert(d, p.route, p.slot);
  }
  return left;
}

}  // namespace uavroute
