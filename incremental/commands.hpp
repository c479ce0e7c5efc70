// The changes a mission accepts, as typed values: one type per change.
//
// Every change travels the same path (docs/architecture.md): decoded from
// the wire into a Command, validated once against the mission's current
// state (validate() is const and names the field at fault, as the wire
// names it), appended to the store, then applied. apply() on a validated
// command cannot fail for a reason of the input; it reports the new version
// and the UAVs whose routes changed.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/geo_frame.hpp"
#include "core/problem.hpp"

namespace uavroute {

class Mission;
struct ChangeResult;

/// mission.create: the mission's first UAVs and destinations, what its
/// plan minimises, its landing sites (with any, every UAV's route ends at
/// one: at most one UAV each, as many sites as UAVs at least, and the
/// mission stays one with landing sites), and for a mission given in WGS84
/// the origin of its plane (positions here are always the plane's; the
/// origin is kept so that answers go back in the frame the mission was
/// created in, also after a restart), and a cap on the UAVs it flies
/// (max_uavs: at most that many have stops, 1..10,000; the certificate is
/// then CT's tree; not with landing sites; kept for the mission's life).
struct CreateMission {
  std::vector<Uav> uavs;
  std::vector<Destination> destinations;
  ObjectiveKind objective = ObjectiveKind::total;
  std::optional<LatLon> origin = std::nullopt;
  std::vector<Terminal> terminals = {};
  std::optional<std::size_t> max_uavs = std::nullopt;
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
/// uavs.update: a UAV's new pose, the destinations it reports visited, and
/// (when it reports one) its remaining range from that pose back home. A
/// report without a range keeps the last one.
struct UpdateUav {
  std::string id;
  Pose pose;
  std::vector<std::string> visited;
  std::optional<double> max_length = std::nullopt;
};
/// uavs.set_home
struct SetHome {
  std::string id;
  Pose home;
};

/// mission.set_objective: what the plan minimises from now on.
struct SetObjective {
  ObjectiveKind objective = ObjectiveKind::total;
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
                             UpdateUav, SetHome, SetObjective, AddTerminals, RemoveTerminals>;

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
