// The protocol's values ⇄ JSON: UAVs, destinations, problems, typed
// commands, routes, verification reports. One reader and one writer per
// value, shared by the server, the C++ client and the CLI; a UAV or a
// destination has the same shape in a `solve` problem and in a mission
// (docs/schema/problem.schema.json).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/problem.hpp"
#include "incremental/commands.hpp"
#include "incremental/mission.hpp"
#include "server/protocol/frame_json.hpp"

namespace uavroute::protocol {

using nlohmann::json;

/// A UAV or destination in `frame` (docs/protocol.md, "Frames"): positions
/// and headings converted to the plane.
Uav uav_from_json(const json& j, const std::string& where, const Frame& frame = {});
json uav_to_json(const Uav& u, const Frame& frame = {});
Destination destination_from_json(const json& j, const std::string& where, const Frame& frame = {});
json destination_to_json(const Destination& d, const Frame& frame = {});
/// The same with the fleet's fields: a UAV's speed and max_length, a
/// destination's priority (a `solve` problem's and a mission's UAVs and
/// destinations; uav_from_json and destination_from_json read the shapes
/// without them, e.g. terminals).
Uav problem_uav_from_json(const json& j, const std::string& where, const Frame& frame = {});
Destination problem_destination_from_json(const json& j, const std::string& where,
                                          const Frame& frame = {});

/// A problem and the frame it was given in.
struct FramedProblem {
  Problem problem;  // in the plane (metres, radians)
  Frame frame;
};
/// A problem for `solve`: {frame?, origin?, uavs, destinations?,
/// terminals?, max_uavs?, objective?}. Validated (core validate: ids,
/// ranges); errors name the field.
FramedProblem framed_problem_from_json(const json& j);
Problem problem_from_json(const json& j);
json problem_to_json(const Problem& p, const Frame& frame = {});
/// The solution in `frame`: arrival headings in its unit, and its
/// description ("frame", "origin") at the top.
json solution_to_json(const Problem& problem, const Solution& solution, const Frame& frame = {});

/// The typed command of a mutating method from its params (which may hold
/// `mission` besides the command's own fields), positions and headings in
/// the mission's `frame` (mission.create reads its own: "frame", "origin",
/// and keeps a wgs84 origin in CreateMission::origin). Types and shapes
/// are checked here, values by validate() (commands.hpp).
Command command_from_json(std::string_view method, const json& params, const Frame& frame = {});
/// The params of a command (without `mission`).
json command_to_json(const Command& command);

/// Where a leg of a UAV's route ends (a destination's id, or "home"): what
/// a geographic frame needs to turn its arrival heading into degrees.
using LegEnd = std::function<Point(const std::string& uav, const std::string& to)>;
/// A live route; arrival headings in `frame`'s unit (`end` is required
/// when the frame is geographic).
json route_to_json(const MissionRoute& route, const Frame& frame = {}, const LegEnd& end = {});
json routes_to_json(const std::vector<MissionRoute>& routes, const Frame& frame = {},
                    const LegEnd& end = {});
json unassigned_to_json(const std::vector<MissionUnassigned>& unassigned);
/// A mission's plan in figures: objective, cost (the objective's value),
/// total_length, makespan, lower_bound, gap, unassigned.
json plan_summary_to_json(const Mission& mission);
json verify_to_json(const VerifyReport& report);
json change_to_json(const ChangeResult& change);

}  // namespace uavroute::protocol
