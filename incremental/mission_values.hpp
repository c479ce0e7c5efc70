// The values a Mission answers with and is restored from: its served
// routes and their legs, unassigned destinations, the snapshot a store
// keeps, a change's result and verify's report (incremental/mission.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/dubins_path.hpp"
#include "core/geo_frame.hpp"
#include "core/problem.hpp"
#include "incremental/commands.hpp"

namespace uavroute {

struct MissionLeg {
  std::string to;  // a destination id, or "home"
  DubinsWord word = DubinsWord::S;
  Length length = 0.0;
  Angle arrival_heading = 0.0;
};

struct MissionRoute {
  std::string uav;
  std::vector<std::string> sequence;
  std::vector<MissionLeg> legs;
  Length length = 0.0;
  double time = 0.0;         // length / the UAV's speed, in seconds
  bool range_short = false;  // its range is shorter than the way home: no stops, straight home
  std::string end = "home";  // "home", or the landing site it ends at
};

/// A live destination in no served route, and why.
struct MissionUnassigned {
  std::string id;
  std::string reason = "range";  // no UAV can take it within its max_length
  std::uint32_t priority = 1;
};

/// What determines a mission's certificate, as plain values (what a store
/// keeps). Vertices are the forest's ids.
struct MissionSnapshot {
  struct UavEntry {
    Uav uav;  // id, latest pose, radius, home (always set)
    VertexId vertex;
    Point anchor;  // where the forest holds it
  };
  struct DestinationEntry {
    Destination destination;
    VertexId vertex;
  };
  struct TerminalEntry {
    Terminal terminal;
    bool in_use = false;  // one of the sites the certificate's UAVs end at
  };
  std::uint64_t version = 0;
  ObjectiveKind objective = ObjectiveKind::total;
  std::vector<UavEntry> uavs;                  // in insertion order
  std::vector<DestinationEntry> destinations;  // by vertex
  std::optional<LatLon> origin;                // a WGS84 mission's (CreateMission)
  bool landing = false;                        // a mission with landing sites
  std::vector<TerminalEntry> terminals;        // in insertion order
  std::optional<std::size_t> max_uavs;         // a capped mission's p (CT's certificate)
};

struct ChangeResult {
  std::uint64_t version = 0;
  std::vector<std::string> changed_uavs;  // sorted; includes removed UAVs
};

struct VerifyReport {
  bool ok = false;
  bool edges_match = false;
  bool weight_match = false;
  bool allocation_match = false;
  bool mva_cache_match = false;  // every cached MVA route equals a freshly flown one
  // served no worse than MVA's routes on the same state (less priority left
  // out, then the objective) whenever MVA's routes keep every range
  bool served_within_mva = false;
  bool within_ranges = false;      // every served route within its UAV's range, as flown
  bool destinations_once = false;  // every live destination in exactly one served route or
                                   // unassigned, never both
  bool plan_flown_match = false;   // every served leg equals a fresh flight of it
  bool bound_within_cost = false;  // the reported lower bound ≤ the served objective
  // A mission with landing sites: the weight is CF's constrained forest
  // (compared as integers with a full solve), the cached fallback routes
  // are CF's, and the incremental forest passes its certificate.
  bool landing = false;
  bool certificate_ok = true;
  // A mission with max_uavs: the weight is CT's tree (against solve_ct's on
  // the same state), the cached fallback routes are CT's, and at most
  // max_uavs routes have stops, served and fallback alike.
  bool capped = false;
  bool within_cap = true;
  // The weights, each check in its own field: the MVA forest's (the
  // maintained forest against one rebuilt, every mission) and CT's tree's
  // (incremental against solve_ct's, a capped mission; true otherwise).
  // weight_match is all of the mission's weight checks at once (CF's too,
  // with landing sites); incremental_weight and rebuilt_weight are the
  // certificate's (CF's forest, CT's tree, or the MVA forest).
  bool forest_weight_match = false;
  bool ct_weight_match = true;
  Length forest_weight = 0.0;
  Length forest_rebuilt_weight = 0.0;
  Length incremental_weight = 0.0;
  Length rebuilt_weight = 0.0;
  Length served_cost = 0.0;     // total length
  Length mva_cost = 0.0;        // total length
  double incremental_ms = 0.0;  // reading the incremental state's cost and weight
  double rebuild_ms = 0.0;      // the from-scratch forest and routes
  bool replaced = false;        // the rebuilt state replaced the incremental one
  std::string detail;           // what differed, when something did
};

/// ok from a report's checks: true when every one of them passed.
bool verify_passed(const VerifyReport& r);
/// The failed checks of a report, each named ("weights differ; ..."); empty
/// when it passed.
std::string verify_failures(const VerifyReport& r);

}  // namespace uavroute
