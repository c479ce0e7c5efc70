#include "core/search_instance.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/nearest.hpp"

namespace uavroute {

namespace {

void check_vehicle(const SearchVehicle& v, std::size_t i) {
  const std::string f = "vehicles[" + std::to_string(i) + "]";
  require_finite(v.start, (f + ".start").c_str());
  require_finite(v.end, (f + ".end").c_str());
  if (!(std::isfinite(v.turn_radius) && v.turn_radius >= 0.0)) {
    throw Error(Errc::bad_radius, f + ".turn_radius", "must be finite and >= 0");
  }
  if (!(std::isfinite(v.speed) && v.speed > 0.0)) {
    throw Error(Errc::invalid_argument, f + ".speed", "must be finite and > 0");
  }
  if (!(v.max_length >= 0.0)) {  // NaN fails too; +infinity means no range limit
    throw Error(Errc::invalid_argument, f + ".max_length", "must be >= 0");
  }
}

}  // namespace

void Objective::bind(const std::vector<SearchVehicle>& vehicles) {
  double fastest = 0.0;
  for (const SearchVehicle& v : vehicles)
    fastest = std::max(fastest, v.speed);
  weights_.clear();
  for (const SearchVehicle& v : vehicles)
    weights_.push_back(fastest / v.speed);
}

SearchInstance::SearchInstance(std::vector<SearchVehicle> vehicles, std::vector<Point> destinations,
                               Objective objective, const SearchInstanceOptions& options)
    : n_(destinations.size()), vehicles_(std::move(vehicles)), objective_(objective) {
  if (n_ + 2 * vehicles_.size() >= std::numeric_limits<std::uint32_t>::max() / 2) {
    throw Error(Errc::limit_exceeded, "destinations", "too many nodes for the search");
  }
  for (std::size_t i = 0; i < vehicles_.size(); ++i)
    check_vehicle(vehicles_[i], i);
  objective_.bind(vehicles_);
  for (std::size_t i = 0; i < n_; ++i)
    require_finite(destinations[i], ("destinations[" + std::to_string(i) + "]").c_str());
  points_ = std::move(destinations);
  for (const SearchVehicle& v : vehicles_)
    points_.push_back(v.start.point());
  for (const SearchVehicle& v : vehicles_)
    points_.push_back(v.end);
  // Neighbour lists over destinations only (the grid sees the first n points).
  const std::vector<Point> dests(points_.begin(),
                                 points_.begin() + static_cast<std::ptrdiff_t>(n_));
  if (options.wide_neighbours > options.neighbours) {
    // One query for both lists: the short one is the wide one's head.
    wide_ = nearest_neighbours(dests, options.wide_neighbours);
    neighbours_.resize(n_);
    for (std::size_t d = 0; d < n_; ++d) {
      const std::size_t k = std::min(options.neighbours, wide_[d].size());
      neighbours_[d].assign(wide_[d].begin(), wide_[d].begin() + static_cast<std::ptrdiff_t>(k));
    }
  } else {
    neighbours_ = nearest_neighbours(dests, options.neighbours);
  }
  double sum = 0.0;
  std::size_t counted = 0;
  for (std::size_t d = 0; d < n_; ++d) {
    if (neighbours_[d].empty()) continue;
    sum += distance(dests[d], dests[neighbours_[d][0]]);
    ++counted;
  }
  if (counted > 0 && sum > 0.0) scale_ = sum / static_cast<double>(counted);
  // Nearest vehicles by their start or end.
  const std::size_t m = vehicles_.size();
  near_vehicles_.assign(n_, {});
  if (m == 0) return;
  std::vector<Point> depots;
  for (std::size_t v = 0; v < m; ++v)
    depots.push_back(vehicles_[v].start.point());
  for (std::size_t v = 0; v < m; ++v)
    depots.push_back(vehicles_[v].end);
  const PointGrid grid(depots);
  const std::size_t want = std::min(options.depots, m);
  // Each vehicle owns two of the depot points, so the 2·want nearest
  // points name at least `want` distinct vehicles.
  for (std::size_t d = 0; d < n_; ++d) {
    std::vector<std::uint32_t>& out = near_vehicles_[d];
    for (std::uint32_t i : grid.nearest(dests[d], 2 * want)) {
      const std::uint32_t v = static_cast<std::uint32_t>(i % m);
      if (out.size() < want && std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
  }
}

}  // namespace uavroute
