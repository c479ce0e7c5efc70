#include "core/problem.hpp"

#include <cmath>
#include <unordered_map>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

void validate(const Problem& problem) {
  std::unordered_map<std::string, std::string> seen;  // id → where it was first used
  auto check_id = [&](const std::string& id, const std::string& field) {
    if (id.empty()) throw Error(Errc::invalid_argument, field + ".id", "must not be empty");
    if (id == "home") throw Error(Errc::invalid_argument, field + ".id", "'home' is reserved");
    const auto [it, fresh] = seen.emplace(id, field);
    if (!fresh) {
      throw Error(Errc::duplicate_id, field + ".id",
                  "'" + id + "' is already used by " + it->second);
    }
  };
  for (std::size_t i = 0; i < problem.uavs.size(); ++i) {
    const Uav& u = problem.uavs[i];
    const std::string f = "uavs[" + std::to_string(i) + "]";
    check_id(u.id, f);
    require_finite(u.pose, f.c_str());
    if (u.home) require_finite(*u.home, (f + ".home").c_str());
    if (!std::isfinite(u.turn_radius) || u.turn_radius < 0.0) {
      throw Error(Errc::bad_radius, f + ".turn_radius", "must be finite and >= 0");
    }
    if (!std::isfinite(u.fixed_cost) || u.fixed_cost < 0.0) {
      throw Error(Errc::invalid_argument, f + ".fixed_cost", "must be finite and >= 0");
    }
  }
  for (std::size_t i = 0; i < problem.destinations.size(); ++i) {
    const std::string f = "destinations[" + std::to_string(i) + "]";
    check_id(problem.destinations[i].id, f);
    require_finite(problem.destinations[i].at, f.c_str());
  }
  for (std::size_t i = 0; i < problem.terminals.size(); ++i) {
    const std::string f = "terminals[" + std::to_string(i) + "]";
    check_id(problem.terminals[i].id, f);
    require_finite(problem.terminals[i].at, f.c_str());
  }
}

}  // namespace uavroute
