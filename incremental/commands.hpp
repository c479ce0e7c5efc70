// The changes a mission accepts, as typed values: one type per change.
//
// Every change travels the same path (docs/architecture.md): decoded from
// the wire into a Command, validated once against the mission's current
// state (validate() is const and names the field at fault, as the wire
// names it), appended to the store, then applied. apply() on a validated
// command cannot fail for a reason of the input; it reports the new version
// and the UAVs whose routes changed.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/problem.hpp"

namespace uavroute {

class Mission;
struct ChangeResult;

/// mission.create: the mission's first UAVs and destinations, and its
/// landing sites: with any, every UAV's route ends at one (at most one UAV
/// each, as many sites as UAVs at least), and the mission stays one with
/// landing sites.
struct CreateMission {
  std::vector<Uav> uavs;
  std::vector<Destination> destinations;
  std::vector<Terminal> terminals;
};
/// destinations.add
struct AddDestinations {
  std::vector<Destination> destinations;
};
/// destinations.remove (cancelled destinations)
struct RemoveDestinations {
  std::vector<std::string> ids;
};
/// uavs.add
struct AddUav {
  Uav uav;
};
/// uavs.remove (a UAV that drops out; its destinations go to the others)
struct RemoveUav {
  std::string id;
};
/// uavs.update: a UAV's new pose and the destinations it reports visited.
struct UpdateUav {
  std::string id;
  Pose pose;
  std::vector<std::string> visited;
};
/// uavs.set_home
struct SetHome {
  std::string id;
  Pose home;
};

/// terminals.add: landing sites, free until a UAV needs one.
struct AddTerminals {
  std::vector<Terminal> terminals;
};
/// terminals.remove: a free site goes; a site in use is replaced by the
/// free site nearest to it (none free: infeasible, nothing changed).
struct RemoveTerminals {
  std::vector<std::string> ids;
};

using Command = std::variant<CreateMission, AddDestinations, RemoveDestinations, AddUav, RemoveUav,
                             UpdateUav, SetHome, AddTerminals, RemoveTerminals>;

/// The wire method of a command ("destinations.add", ...).
std::string_view command_method(const Command& command);

/// Checks every value of the command and its consistency with the mission
/// (ids known or new, counts within limits, the last UAV kept while
/// destinations remain). Throws Error naming the field; changes nothing.
/// A CreateMission is checked against an empty mission.
void validate(const Command& command, const Mission& mission);

/// Applies a validated command. Throws only on an engine fault (a bug), never
/// for the input.
ChangeResult apply(const Command& command, Mission& mission);

}  // namespace uavroute
