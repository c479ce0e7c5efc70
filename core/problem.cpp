#include "core/problem.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/checks.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/limits.hpp"

namespace uavroute {

void validate(const Problem& problem) {
  std::unordered_map<std::string, std::string> seen;  // id → where it was first used
  auto check_new_id = [&](const std::string& id, const std::string& field) {
    check_id(id, field + ".id");
    const auto [it, fresh] = seen.emplace(id, field);
    if (!fresh) {
      throw Error(Errc::duplicate_id, field + ".id",
                  "'" + id + "' is already used by " + it->second);
    }
  };
  for (std::size_t i = 0; i < problem.uavs.size(); ++i) {
    const Uav& u = problem.uavs[i];
    const std::string f = "uavs[" + std::to_string(i) + "]";
    check_new_id(u.id, f);
    check_pose(u.pose, f);
    if (u.home) check_pose(*u.home, f + ".home");
    check_turn_radius(u.turn_radius, f + ".turn_radius");
    if (!std::isfinite(u.fixed_cost) || u.fixed_cost < 0.0 ||
        u.fixed_cost > limits::kMaxFixedCost) {
      throw Error(Errc::invalid_argument, f + ".fixed_cost", "must be within [0, 1e9]");
    }
    check_speed(u.speed, f + ".speed");
    if (u.max_length) check_range(*u.max_length, f + ".max_length");
  }
  for (std::size_t i = 0; i < problem.destinations.size(); ++i) {
    const std::string f = "destinations[" + std::to_string(i) + "]";
    check_new_id(problem.destinations[i].id, f);
    check_point(problem.destinations[i].at, f);
    check_priority(problem.destinations[i].priority, f + ".priority");
  }
  for (std::size_t i = 0; i < problem.terminals.size(); ++i) {
    const std::string f = "terminals[" + std::to_string(i) + "]";
    check_new_id(problem.terminals[i].id, f);
    check_point(problem.terminals[i].at, f);
  }
}

void require_one_uav(const Problem& problem, const char* algorithm) {
  if (problem.uavs.size() != 1) {
    throw Error(Errc::invalid_argument, "uavs",
                std::string(algorithm) + " plans exactly one UAV (got " +
                    std::to_string(problem.uavs.size()) + ")");
  }
}

void require_some_uav(const Problem& problem, const char* algorithm) {
  if (problem.uavs.empty()) {
    throw Error(Errc::invalid_argument, "uavs", std::string(algorithm) + " needs at least one UAV");
  }
}

std::vector<Point> destination_points(const Problem& problem) {
  std::vector<Point> out;
  out.reserve(problem.destinations.size());
  for (const Destination& d : problem.destinations)
    out.push_back(d.at);
  return out;
}

Length total_length(const std::vector<Route>& routes) {
  Length total = 0.0;
  for (const Route& r : routes)
    total += r.length;
  return total;
}

double makespan(const std::vector<Route>& routes) {
  double most = 0.0;
  for (const Route& r : routes)
    most = std::max(most, r.time);
  return most;
}

void set_times(const Problem& problem, std::vector<Route>& routes) {
  for (Route& r : routes)
    r.time = r.length / problem.uavs[r.uav].speed;
}

const char* objective_name(ObjectiveKind kind) {
  return kind == ObjectiveKind::makespan ? "makespan" : "total";
}

std::optional<ObjectiveKind> objective_from_name(std::string_view name) {
  if (name == "total") return ObjectiveKind::total;
  if (name == "makespan") return ObjectiveKind::makespan;
  return std::nullopt;
}

}  // namespace uavroute
