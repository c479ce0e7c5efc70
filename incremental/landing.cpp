#include "incremental/landing.hpp"

#include <algorithm>
#include <map>

#include "core/mdmtsp.hpp"

namespace uavroute {

namespace {

bool same_points(const std::vector<Point>& a, const std::vector<Point>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](Point p, Point q) { return p.x == q.x && p.y == q.y; });
}

// previous_of for the repair: each point of `next` mapped to the point of
// `before` with the same kind, key and place (kNoVertex otherwise).
std::vector<VertexId> previous_points(const LandingInstance& before, const LandingInstance& next) {
  const std::size_t m0 = before.depot_keys.size(), m1 = next.depot_keys.size();
  std::vector<VertexId> out(next.points.size(), kNoVertex);
  auto match = [&](Point here, Point there, std::size_t was, std::size_t now) {
    if (here.x == there.x && here.y == there.y) out[now] = static_cast<VertexId>(was);
  };
  std::map<VertexId, std::size_t> depots;
  for (std::size_t i = 0; i < m0; ++i)
    depots.emplace(before.depot_keys[i], i);
  for (std::size_t i = 0; i < m1; ++i) {
    const auto it = depots.find(next.depot_keys[i]);
    if (it != depots.end())
      match(next.points.depots[i], before.points.depots[it->second], it->second, i);
  }
  std::map<std::uint64_t, std::size_t> terminals;
  for (std::size_t i = 0; i < before.terminal_keys.size(); ++i)
    terminals.emplace(before.terminal_keys[i], i);
  for (std::size_t i = 0; i < next.terminal_keys.size(); ++i) {
    const auto it = terminals.find(next.terminal_keys[i]);
    if (it != terminals.end()) {
      match(next.points.terminals[i], before.points.terminals[it->second], m0 + it->second, m1 + i);
    }
  }
  // Destinations are sorted by key in both: one merge.
  std::size_t j = 0;
  for (std::size_t i = 0; i < next.destination_keys.size(); ++i) {
    const VertexId k = next.destination_keys[i];
    while (j < before.destination_keys.size() && before.destination_keys[j] < k)
      ++j;
    if (j < before.destination_keys.size() && before.destination_keys[j] == k) {
      match(next.points.destinations[i], before.points.destinations[j], 2 * m0 + j, 2 * m1 + i);
    }
  }
  return out;
}

}  // namespace

bool LandingInstance::operator==(const LandingInstance& o) const {
  return depot_keys == o.depot_keys && terminal_keys == o.terminal_keys &&
         destination_keys == o.destination_keys && same_points(points.depots, o.points.depots) &&
         same_points(points.terminals, o.points.terminals) &&
         same_points(points.destinations, o.points.destinations);
}

void LandingForest::update(LandingInstance next, CfStats* stats) {
  if (next.points.depots.empty()) {
    instance_ = std::move(next);
    forest_ = {};
    return;
  }
  if (!empty() && next == instance_) return;  // nothing the forest depends on changed
  if (empty()) {
    forest_ = constrained_forest(next.points, {}, stats);
  } else {
    forest_ = constrained_forest_repair(next.points, forest_, previous_points(instance_, next), {},
                                        stats);
  }
  instance_ = std::move(next);
}

void LandingForest::rekey(const std::function<VertexId(VertexId)>& fresh) {
  for (VertexId& k : instance_.depot_keys)
    k = fresh(k);
  for (VertexId& k : instance_.destination_keys)
    k = fresh(k);
}

ConstrainedForest LandingForest::rebuilt() const {
  if (empty()) return {};
  return constrained_forest(instance_.points);
}

std::uint64_t LandingForest::terminal_key(std::size_t depot) const {
  return instance_.terminal_keys[forest_.terminal_of[depot]];
}

std::vector<Route> landing_routes(const Problem& problem, const ConstrainedForest& forest) {
  if (problem.uavs.empty()) return {};
  return cf_routes(problem, forest, true);
}

}  // namespace uavroute
