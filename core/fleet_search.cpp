#include "core/fleet_search.hpp"

#include <algorithm>

namespace uavroute {

FleetSearch::FleetSearch(FleetPlan& plan)
    : plan_(plan), inst_(plan.instance()), eps_(1e-9 * plan.instance().scale()) {
  queued_.assign(inst_.destinations(), 0);
}

void FleetSearch::enqueue(Node d) {
  if (d >= queued_.size() || queued_[d] || plan_.route_of(d) == FleetPlan::kUnassigned) return;
  queued_[d] = 1;
  queue_.push_back(d);
}

void FleetSearch::enqueue_all() {
  for (Node d = 0; d < inst_.destinations(); ++d)
    enqueue(d);
}

void FleetSearch::touch(std::size_t r, std::size_t slot) {
  const std::size_t k = plan_.size(r);
  for (std::size_t s = slot > 0 ? slot - 1 : 0; s <= std::min(slot + 1, k); ++s) {
    if (s >= 1) enqueue(plan_.at(r, s));
  }
}

bool FleetSearch::better(std::size_t a, double new_a, std::size_t b, double new_b) const {
  const Objective& o = inst_.objective();
  return o.allows(inst_.vehicle(a), new_a) && o.allows(inst_.vehicle(b), new_b) &&
         o.delta(plan_.lengths(), a, new_a, b, new_b) < -eps_;
}

bool FleetSearch::better(std::size_t a, double new_a) const {
  const Objective& o = inst_.objective();
  return o.allows(inst_.vehicle(a), new_a) && o.delta(plan_.lengths(), a, new_a) < -eps_;
}

std::size_t FleetSearch::optimise(const SearchBudget& budget) {
  std::size_t moves = 0;
  while (head_ < queue_.size()) {
    if (budget.expired()) break;
    const Node u = queue_[head_++];
    queued_[u] = 0;
    if (plan_.route_of(u) == FleetPlan::kUnassigned) continue;
    if (relocate(u) || exchange(u) || two_opt_star(u) || two_opt(u)) {
      ++moves;
      enqueue(u);
    }
    if (head_ > 4096 && 2 * head_ > queue_.size()) {
      queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(head_));
      head_ = 0;
    }
  }
  if (head_ == queue_.size()) queue_.clear(), head_ = 0;
  return moves;
}

bool FleetSearch::relocate(Node u) {
  const std::size_t a = plan_.route_of(u), i = plan_.slot_of(u), ka = plan_.size(a);
  for (std::size_t len = 1; len <= 3 && i + len - 1 <= ka; ++len) {
    const std::size_t j = i + len - 1;
    // What taking the segment out saves; a new edge longer than that cannot
    // pay (the gain criterion of Lin–Kernighan, as a filter).
    const double removal = plan_.cost_of(plan_.at(a, i - 1), plan_.at(a, i)) +
                           plan_.cost_of(plan_.at(a, j), plan_.at(a, j + 1)) -
                           plan_.cost_of(plan_.at(a, i - 1), plan_.at(a, j + 1));
    if (removal <= eps_) continue;
    for (std::size_t e = 0; e < (len == 1 ? 1u : 2u); ++e) {
      const Node end = plan_.at(a, e == 0 ? i : j);
      for (const Node v : inst_.neighbours(end)) {
        if (plan_.cost_of(end, v) >= removal) break;  // nearest first
        const std::size_t b = plan_.route_of(v);
        if (b == FleetPlan::kUnassigned) continue;
        const std::size_t s = plan_.slot_of(v);
        if (b == a && s >= i && s <= j) continue;
        if (relocate_to(u, len, b, s) || relocate_to(u, len, b, s - 1)) return true;
      }
    }
    for (const std::uint32_t w : inst_.near_vehicles(plan_.at(a, i))) {
      if (relocate_to(u, len, w, 0) || relocate_to(u, len, w, plan_.size(w))) return true;
    }
  }
  return false;
}

// The segment of `len` destinations from u moves between slots q and q + 1
// of route b, the cheaper way round.
bool FleetSearch::relocate_to(Node u, std::size_t len, std::size_t b, std::size_t q) {
  const std::size_t a = plan_.route_of(u), i = plan_.slot_of(u), j = i + len - 1;
  const Node f = plan_.at(a, i), l = plan_.at(a, j);
  const Node p = plan_.at(a, i - 1), nx = plan_.at(a, j + 1);
  const auto d = [&](Node x, Node y) { return plan_.cost_of(x, y); };
  if (b == a && !(q + 1 < i || q > j)) return false;  // the segment's own edges
  const Node x = plan_.at(b, q), y = plan_.at(b, q + 1);
  const double plain = d(x, f) + d(l, y), reversed = d(x, l) + d(f, y);
  const auto segment = [&] {
    std::vector<Node> seg(plan_.stops(a).begin() + static_cast<std::ptrdiff_t>(i - 1),
                          plan_.stops(a).begin() + static_cast<std::ptrdiff_t>(j));
    if (reversed < plain) std::reverse(seg.begin(), seg.end());
    return seg;
  };
  if (b == a) {
    const double removal = d(p, f) + d(l, nx) - d(p, nx);
    const double new_a = plan_.length(a) - removal + std::min(plain, reversed) - d(x, y);
    if (!better(a, new_a)) return false;
    const double predicted = inst_.objective().delta(plan_.lengths(), a, new_a);
    const std::vector<Node> seg = segment();
    std::vector<Node> rest = plan_.stops(a);
    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i - 1),
               rest.begin() + static_cast<std::ptrdiff_t>(j));
    const std::size_t at = q < i ? q : q - len;
    rest.insert(rest.begin() + static_cast<std::ptrdiff_t>(at), seg.begin(), seg.end());
    plan_.set_route(a, std::move(rest));
    notify(predicted);
  } else {
    const double new_a =
        plan_.prefix(a, i - 1) + d(p, nx) + (plan_.length(a) - plan_.prefix(a, j + 1));
    const double inner = plan_.prefix(a, j) - plan_.prefix(a, i);
    const double new_b = plan_.prefix(b, q) + std::min(plain, reversed) + inner +
                         (plan_.length(b) - plan_.prefix(b, q + 1));
    if (!better(a, new_a, b, new_b)) return false;
    const double predicted = inst_.objective().delta(plan_.lengths(), a, new_a, b, new_b);
    const std::vector<Node> seg = segment();
    std::vector<Node> ra = plan_.stops(a), rb = plan_.stops(b);
    ra.erase(ra.begin() + static_cast<std::ptrdiff_t>(i - 1),
             ra.begin() + static_cast<std::ptrdiff_t>(j));
    rb.insert(rb.begin() + static_cast<std::ptrdiff_t>(q), seg.begin(), seg.end());
    plan_.set_route(a, std::move(ra));
    plan_.set_route(b, std::move(rb));
    notify(predicted);
  }
  for (const Node t : {p, nx, x, y, f, l})
    enqueue(t);
  return true;
}

}  // namespace uavroute
