// Routing problems and their solutions as plain values (no I/O).
//
// Indices, not ids, link the pieces: a route names its UAV by its index in
// Problem::uavs and its destinations by their indices in
// Problem::destinations. Ids are carried for the edges (CLI, server) to
// print.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/dubins_path.hpp"
#include "core/types.hpp"

namespace uavroute {

struct Uav {
  std::string id;
  Pose pose;
  double turn_radius = 0.0;  // 0: no kinematic constraint (straight legs)
  double fixed_cost = 0.0;   // SDTSP: paid once if the UAV flies
  std::optional<Pose> home;  // where it returns; its pose when not given
  double speed = 1.0;        // m/s: a route's time is its length over this
  /// The most it can fly from its pose back home (range); none: unlimited.
  std::optional<double> max_length = std::nullopt;
  Pose home_pose() const { return home ? *home : pose; }
};

struct Destination {
  std::string id;
  Point at;
  /// When not everything fits within the ranges, the plan serves the most
  /// total priority first (`best`); the chapter's algorithms ignore it.
  std::uint32_t priority = 1;
};

struct Terminal {
  std::string id;
  Point at;
};

struct Problem {
  std::vector<Uav> uavs;
  std::vector<Destination> destinations;
  std::vector<Terminal> terminals;      // MDMTSP (cf): one per UAV
  std::optional<std::size_t> max_uavs;  // GMTSP (ct): at most this many fly
  /// What `best` minimises (the chapter's algorithms: always total).
  ObjectiveKind objective = ObjectiveKind::total;
};

/// One flown leg: to a destination, or to the route's end (home or terminal).
struct Leg {
  static constexpr std::size_t kEnd = static_cast<std::size_t>(-1);
  std::size_t to = kEnd;  // destination index, or kEnd
  DubinsWord word = DubinsWord::S;
  Length length = 0.0;
  Angle arrival_heading = 0.0;
};

struct Route {
  std::size_t uav = 0;
  std::vector<std::size_t> sequence;    // destination indices in flying order
  std::optional<std::size_t> terminal;  // the terminal it ends at, else home
  std::vector<Leg> legs;                // sequence.size() + 1 legs (the last to the end)
  Length length = 0.0;
  double time = 0.0;         // length / the UAV's speed, in seconds
  bool range_short = false;  // its range is shorter than the way home: flies home, no work
};

/// Why a destination is in no route: `range`, no UAV can take it within
/// its max_length (alone or beside the destinations served instead).
struct Unassigned {
  std::size_t destination = 0;
  std::string reason = "range";
};

struct Solution {
  std::string algorithm;
  std::vector<Route> routes;  // one per UAV that flies
  ObjectiveKind objective = ObjectiveKind::total;
  /// The objective's value: total flown length (+ fixed costs for sdtsp),
  /// or for makespan the time in seconds at which the last UAV is home.
  double cost = 0.0;
  double lower_bound = 0.0;  // a certified lower bound on the optimal cost (0: none known)
  std::vector<Unassigned> unassigned;  // `best` only; the others serve everything
};

/// Checks coordinates, radii, fixed costs, speeds, ranges, priorities and
/// ids (unique across UAVs, destinations and terminals; not "home"). Throws
/// Error naming the field.
void validate(const Problem& problem);

/// The solvers' shared preconditions: invalid_argument naming "uavs" unless
/// the problem has exactly one UAV (require_one_uav) or at least one
/// (require_some_uav); `algorithm` names the solver in the reason.
void require_one_uav(const Problem& problem, const char* algorithm);
void require_some_uav(const Problem& problem, const char* algorithm);

/// The destinations' points, in index order.
std::vector<Point> destination_points(const Problem& problem);

/// The sum of the routes' lengths.
Length total_length(const std::vector<Route>& routes);
/// The largest route time (Route::time; 0 without routes).
double makespan(const std::vector<Route>& routes);
/// Sets every route's time from its UAV's speed.
void set_times(const Problem& problem, std::vector<Route>& routes);
/// The objective's name ("total", "makespan") and its inverse (nullopt for
/// anything else).
const char* objective_name(ObjectiveKind kind);
std::optional<ObjectiveKind> objective_from_name(std::string_view name);

}  // namespace uavroute
