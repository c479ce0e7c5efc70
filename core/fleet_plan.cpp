#include "core/fleet_plan.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace uavroute {

FleetPlan::FleetPlan(const SearchInstance& instance, const std::vector<std::vector<Node>>& routes)
    : inst_(&instance) {
  const std::size_t n = instance.destinations(), m = instance.vehicles();
  if (routes.size() != m) throw Error(Errc::invalid_argument, "routes", "one route per vehicle");
  route_of_.assign(n, kUnassigned);
  slot_of_.assign(n, 0);
  routes_.resize(m);
  lengths_.assign(m, 0.0);
  for (std::size_t r = 0; r < m; ++r) {
    for (Node d : routes[r]) {
      if (d >= n) throw Error(Errc::out_of_range, "routes", "destination index out of range");
      if (route_of_[d] != kUnassigned) {
        throw Error(Errc::invalid_argument, "routes", "destination in two places");
      }
      route_of_[d] = static_cast<Node>(r);
    }
    routes_[r].stops = routes[r];
  }
  for (Node d = 0; d < n; ++d) {
    if (route_of_[d] == kUnassigned) unassigned_.push_back(d);
  }
  for (std::size_t r = 0; r < m; ++r)
    refresh(r);
}

void FleetPlan::refresh(std::size_t r) {
  Route& x = routes_[r];
  const double old = x.prefix.empty() ? 0.0 : x.prefix.back();
  x.prefix.resize(x.stops.size() + 2);
  x.prefix[0] = 0.0;
  Node prev = inst_->start_node(r);
  for (std::size_t i = 0; i < x.stops.size(); ++i) {
    const Node d = x.stops[i];
    x.prefix[i + 1] = x.prefix[i] + inst_->cost(prev, d);
    prev = d;
  }
  x.prefix.back() = x.prefix[x.stops.size()] + inst_->cost(prev, inst_->end_node(r));
  lengths_[r] = x.prefix.back();
  x.shifted = 0;
  reslot(r, 0);
  total_ += x.prefix.back() - old;
}

void FleetPlan::reslot(std::size_t r, std::size_t from) {
  const Route& x = routes_[r];
  for (std::size_t i = from; i < x.stops.size(); ++i) {
    route_of_[x.stops[i]] = static_cast<Node>(r);
    slot_of_[x.stops[i]] = static_cast<std::uint32_t>(i + 1);
  }
}

void FleetPlan::save(std::size_t r) {
  if (!trial_ || saved_[r]) return;
  saved_[r] = 1;
  journal_.emplace_back(r, routes_[r]);
}

void FleetPlan::begin_trial() {
  for (const auto& entry : journal_)
    saved_[entry.first] = 0;
  journal_.clear();
  saved_.resize(routes_.size(), 0);
  saved_unassigned_ = unassigned_;
  saved_total_ = total_;
  trial_ = true;
}

void FleetPlan::rollback() {
  trial_ = false;
  for (auto& [r, route] : journal_) {
    routes_[r] = std::move(route);
    lengths_[r] = routes_[r].prefix.back();
    reslot(r, 0);
    saved_[r] = 0;
  }
  journal_.clear();
  unassigned_ = saved_unassigned_;
  for (Node d : unassigned_)
    route_of_[d] = kUnassigned;
  total_ = saved_total_;  // exactly as before, without the rounding of the updates
}

void FleetPlan::set_route(std::size_t r, std::vector<Node> stops) {
  save(r);
  routes_[r].stops = std::move(stops);
  refresh(r);
}

// Removal and insertion shift the prefixes after the change by a constant
// (no square roots but the three new or old legs); every 64 such updates
// a full refresh clears the rounding they accumulate.
void FleetPlan::remove(Node d) {
  const Node r = route_of_[d];
  if (r == kUnassigned) return;
  save(r);
  Route& x = routes_[r];
  const std::size_t s = slot_of_[d];
  const double delta =
      inst_->cost(at(r, s - 1), at(r, s + 1)) - (x.prefix[s + 1] - x.prefix[s - 1]);
  x.stops.erase(x.stops.begin() + static_cast<std::ptrdiff_t>(s - 1));
  x.prefix.erase(x.prefix.begin() + static_cast<std::ptrdiff_t>(s));
  for (std::size_t j = s; j < x.prefix.size(); ++j)
    x.prefix[j] += delta;
  total_ += delta;
  lengths_[r] = x.prefix.back();
  route_of_[d] = kUnassigned;
  unassigned_.push_back(d);
  if (++x.shifted > 64) {
    refresh(r);
  } else {
    reslot(r, s - 1);
  }
}

void FleetPlan::insert(Node d, std::size_t r, std::size_t slot) {
  const auto it = std::find(unassigned_.begin(), unassigned_.end(), d);
  if (it == unassigned_.end()) throw Error(Errc::invalid_argument, "d", "not unassigned");
  *it = unassigned_.back();
  unassigned_.pop_back();
  save(r);
  Route& x = routes_[r];
  const Node a = at(r, slot - 1), b = at(r, slot);
  const double in = inst_->cost(a, d);
  const double delta = in + inst_->cost(d, b) - (x.prefix[slot] - x.prefix[slot - 1]);
  x.stops.insert(x.stops.begin() + static_cast<std::ptrdiff_t>(slot - 1), d);
  x.prefix.insert(x.prefix.begin() + static_cast<std::ptrdiff_t>(slot), x.prefix[slot - 1] + in);
  for (std::size_t j = slot + 1; j < x.prefix.size(); ++j)
    x.prefix[j] += delta;
  total_ += delta;
  lengths_[r] = x.prefix.back();
  if (++x.shifted > 64) {
    refresh(r);
  } else {
    reslot(r, slot - 1);
  }
}

double FleetPlan::check() const {
  double worst = 0.0, total = 0.0;
  for (std::size_t r = 0; r < routes_.size(); ++r) {
    double len = 0.0;
    for (std::size_t i = 1; i < routes_[r].stops.size() + 2; ++i) {
      len += inst_->cost(at(r, i - 1), at(r, i));
      worst = std::max(worst, std::abs(len - routes_[r].prefix[i]));
    }
    for (std::size_t i = 0; i < routes_[r].stops.size(); ++i) {
      const Node d = routes_[r].stops[i];
      if (route_of_[d] != r || slot_of_[d] != i + 1) worst = std::max(worst, 1e300);
    }
    total += len;
  }
  return std::max(worst, std::abs(total - total_));
}

}  // namespace uavroute
