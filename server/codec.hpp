// JSON ⇄ core and incremental values for the wire (the only JSON outside
// the CLI). Every reader names the field at fault.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/problem.hpp"
#include "incremental/mission.hpp"

namespace uavroute::server {

using nlohmann::json;

Uav uav_from_json(const json& j, const std::string& where);
Destination destination_from_json(const json& j, const std::string& where);
std::vector<Destination> destinations_from_json(const json& params, const char* key);
Pose pose_from_json(const json& j, const std::string& where, bool heading_required);

json route_to_json(const MissionRoute& route);
json routes_to_json(const std::vector<MissionRoute>& routes);
json verify_to_json(const VerifyReport& report);

}  // namespace uavroute::server
