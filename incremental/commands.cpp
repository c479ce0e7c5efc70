#include "incremental/commands.hpp"

#include <unordered_set>

#include "core/checks.hpp"
#include "core/constrained_forest.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "incremental/mission.hpp"

namespace uavroute {

namespace {

std::string at(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "]";
}

// Ids new to the mission and to the change itself.
class NewIds {
 public:
  explicit NewIds(const Mission& m) : m_(m) {}
  void take(const std::string& id, const std::string& field) {
    check_id(id, field);
    if (m_.has_uav(id) || m_.has_destination(id) || m_.has_terminal(id) ||
        !batch_.insert(id).second) {
      throw Error(Errc::duplicate_id, field, "'" + id + "' is already used in this mission");
    }
  }

 private:
  const Mission& m_;
  std::unordered_set<std::string> batch_;
};

void check_uav(const Uav& u, const std::string& f, NewIds& ids, bool landing) {
  ids.take(u.id, f + ".id");
  check_pose(u.pose, f);
  if (u.home && landing) {
    throw Error(Errc::invalid_argument, f + ".home",
                "the routes of a mission with landing sites end at a landing site, not home");
  }
  if (u.home) check_pose(*u.home, f + ".home");
  check_turn_radius(u.turn_radius, f + ".turn_radius");
  check_speed(u.speed, f + ".speed");
  if (u.max_length) check_range(*u.max_length, f + ".max_length");
  if (u.fixed_cost != 0.0) {
    throw Error(Errc::invalid_argument, f + ".fixed_cost", "a live mission has no fixed costs");
  }
}

void check_destinations(const std::vector<Destination>& ds, const char* list, NewIds& ids) {
  for (std::size_t i = 0; i < ds.size(); ++i) {
    ids.take(ds[i].id, at(list, i) + ".id");
    check_point(ds[i].at, at(list, i));
    check_priority(ds[i].priority, at(list, i) + ".priority");
  }
}

// Known destinations, none listed twice.
void check_known_destinations(const Mission& m, const std::vector<std::string>& ids,
                              const char* list) {
  check_count(ids.size(), limits::kMaxItemsPerChange, list);
  std::unordered_set<std::string> seen;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!seen.insert(ids[i]).second) {
      throw Error(Errc::duplicate_id, at(list, i), "'" + ids[i] + "' is listed twice");
    }
    if (!m.has_destination(ids[i])) {
      throw Error(Errc::unknown_id, at(list, i), "no destination '" + ids[i] + "'");
    }
  }
}

void check_terminals(const std::vector<Terminal>& ts, NewIds& ids) {
  check_count(ts.size(), limits::kMaxUavs, "terminals");
  for (std::size_t i = 0; i < ts.size(); ++i) {
    ids.take(ts[i].id, at("terminals", i) + ".id");
    check_point(ts[i].at, at("terminals", i));
  }
}

// The constrained forest's size limit: UAVs + the sites in use (one each)
// + destinations.
void check_cf_size(std::size_t uavs, std::size_t destinations, const char* field) {
  const std::size_t points = 2 * uavs + destinations;
  if (points > kCfMaxPoints) {
    throw Error(Errc::limit_exceeded, field,
                "a mission with landing sites holds at most " + std::to_string(kCfMaxPoints) +
                    " UAVs + sites in use + destinations (this change makes " +
                    std::to_string(points) + ")");
  }
}

// Known sites, none listed twice, and a free site left for every site in
// use that goes.
void check_removed_terminals(const Mission& m, const std::vector<std::string>& ids) {
  check_count(ids.size(), limits::kMaxItemsPerChange, "ids");
  std::unordered_set<std::string> seen;
  std::size_t in_use = 0, free_removed = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (!seen.insert(ids[i]).second) {
      throw Error(Errc::duplicate_id, at("ids", i), "'" + ids[i] + "' is listed twice");
    }
    if (!m.has_terminal(ids[i])) {
      throw Error(Errc::unknown_id, at("ids", i), "no landing site '" + ids[i] + "'");
    }
    (m.terminal_in_use(ids[i]) ? in_use : free_removed) += 1;
  }
  const std::size_t spare = m.free_terminals() - free_removed;
  if (in_use <= spare) return;
  // Name the first site in use that finds no free site to take its place.
  std::size_t k = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (m.terminal_in_use(ids[i]) && ++k > spare) {
      throw Error(Errc::infeasible, at("ids", i),
                  "landing site '" + ids[i] +
                      "' is in use and no other site is free; add one first or remove a UAV");
    }
  }
}

// A cap on the UAVs that fly: 1..kMaxUavs, and not with landing sites (CF's
// certificate gives every UAV a site and a route; docs/incremental.md).
void check_cap(std::size_t p, bool landing) {
  if (p < 1 || p > limits::kMaxUavs) {
    throw Error(Errc::invalid_argument, "max_uavs",
                "must be between 1 and " + std::to_string(limits::kMaxUavs));
  }
  if (landing) {
    throw Error(Errc::invalid_argument, "max_uavs",
                "a mission with landing sites cannot cap the UAVs it flies");
  }
}

void check_known_uav(const Mission& m, const std::string& id, const std::string& field) {
  if (!m.has_uav(id)) throw Error(Errc::unknown_id, field, "no UAV '" + id + "'");
}

struct Validator {
  const Mission& m;

  void operator()(const CreateMission& c) const {
    check_count(c.uavs.size(), limits::kMaxUavs, "uavs");
    check_count(c.destinations.size(), limits::kMaxItemsPerChange, "destinations");
    NewIds ids(m);
    const bool landing = !c.terminals.empty();
    for (std::size_t i = 0; i < c.uavs.size(); ++i)
      check_uav(c.uavs[i], at("uavs", i), ids, landing);
    check_destinations(c.destinations, "destinations", ids);
    if (c.origin) check_lat_lon(*c.origin, "origin");
    check_terminals(c.terminals, ids);
    if (!c.destinations.empty() && c.uavs.empty()) {
      throw Error(Errc::infeasible, "destinations", "a mission needs a UAV before destinations");
    }
    if (landing && c.terminals.size() < c.uavs.size()) {
      throw Error(Errc::infeasible, "terminals",
                  "every UAV needs a landing site of its own: " + std::to_string(c.uavs.size()) +
                      " UAVs, " + std::to_string(c.terminals.size()) + " sites");
    }
    if (landing) check_cf_size(c.uavs.size(), c.destinations.size(), "destinations");
    if (c.max_uavs) check_cap(*c.max_uavs, landing);
  }
  void operator()(const AddDestinations& c) const {
    check_count(c.destinations.size(), limits::kMaxItemsPerChange, "destinations");
    check_count(m.destination_count() + c.destinations.size(), limits::kMaxDestinations,
                "destinations");
    NewIds ids(m);
    check_destinations(c.destinations, "destinations", ids);
    if (!c.destinations.empty() && m.uav_count() == 0) {
      throw Error(Errc::infeasible, "destinations", "a mission needs a UAV before destinations");
    }
    if (m.landing()) {
      check_cf_size(m.uav_count(), m.destination_count() + c.destinations.size(), "destinations");
    }
  }
  void operator()(const RemoveDestinations& c) const { check_known_destinations(m, c.ids, "ids"); }
  void operator()(const AddUav& c) const {
    check_count(m.uav_count() + 1, limits::kMaxUavs, "uav");
    NewIds ids(m);
    check_uav(c.uav, "uav", ids, m.landing());
    if (m.landing() && m.free_terminals() == 0) {
      throw Error(Errc::infeasible, "uav",
                  "no landing site is free for a new UAV; add one with terminals.add first");
    }
    if (m.landing()) check_cf_size(m.uav_count() + 1, m.destination_count(), "uav");
  }
  void operator()(const RemoveUav& c) const {
    check_known_uav(m, c.id, "id");
    if (m.uav_count() == 1 && m.destination_count() > 0) {
      throw Error(Errc::infeasible, "id",
                  "the last UAV cannot leave while destinations remain; remove them first");
    }
  }
  void operator()(const UpdateUav& c) const {
    check_known_uav(m, c.id, "uav.id");
    check_pose(c.pose, "uav");
    if (c.max_length) check_range(*c.max_length, "uav.max_length");
    check_known_destinations(m, c.visited, "visited");
  }
  void operator()(const SetHome& c) const {
    check_known_uav(m, c.id, "id");
    if (m.landing()) {
      throw Error(Errc::infeasible, "home",
                  "the routes of a mission with landing sites end at a landing site, not home");
    }
    check_pose(c.home, "home");
  }
  void operator()(const SetObjective&) const {}  // any ObjectiveKind is valid
  void operator()(const AddTerminals& c) const {
    if (!m.landing()) {
      throw Error(Errc::infeasible, "terminals",
                  "this mission's routes end at home: create it with terminals to land elsewhere");
    }
    check_count(m.terminal_count() + c.terminals.size(), limits::kMaxUavs, "terminals");
    NewIds ids(m);
    check_terminals(c.terminals, ids);
  }
  void operator()(const RemoveTerminals& c) const { check_removed_terminals(m, c.ids); }
};

struct Applier {
  Mission& m;
  ChangeResult operator()(const CreateMission& c) const {
    m.set_origin(c.origin);
    ChangeResult last{m.version(), {}};
    m.start_with_objective(c.objective);  // before the plan is built: no version of its own
    if (c.max_uavs) m.start_with_cap(*c.max_uavs);  // likewise
    if (!c.terminals.empty()) last = m.apply_start_landing(c.terminals);
    for (const Uav& u : c.uavs)
      last = m.apply_add_uav(u);
    if (!c.destinations.empty()) last = m.apply_add_destinations(c.destinations);
    return last;
  }
  ChangeResult operator()(const AddDestinations& c) const {
    return m.apply_add_destinations(c.destinations);
  }
  ChangeResult operator()(const RemoveDestinations& c) const {
    return m.apply_remove_destinations(c.ids);
  }
  ChangeResult operator()(const AddUav& c) const { return m.apply_add_uav(c.uav); }
  ChangeResult operator()(const RemoveUav& c) const { return m.apply_remove_uav(c.id); }
  ChangeResult operator()(const UpdateUav& c) const {
    return m.apply_update_uav(c.id, c.pose, c.visited, c.max_length);
  }
  ChangeResult operator()(const SetHome& c) const { return m.apply_set_home(c.id, c.home); }
  ChangeResult operator()(const SetObjective& c) const {
    return m.apply_set_objective(c.objective);
  }
  ChangeResult operator()(const AddTerminals& c) const {
    return m.apply_add_terminals(c.terminals);
  }
  ChangeResult operator()(const RemoveTerminals& c) const {
    return m.apply_remove_terminals(c.ids);
  }
};

struct Namer {
  std::string_view operator()(const CreateMission&) const { return "mission.create"; }
  std::string_view operator()(const AddDestinations&) const { return "destinations.add"; }
  std::string_view operator()(const RemoveDestinations&) const { return "destinations.remove"; }
  std::string_view operator()(const AddUav&) const { return "uavs.add"; }
  std::string_view operator()(const RemoveUav&) const { return "uavs.remove"; }
  std::string_view operator()(const UpdateUav&) const { return "uavs.update"; }
  std::string_view operator()(const SetHome&) const { return "uavs.set_home"; }
  std::string_view operator()(const SetObjective&) const { return "mission.set_objective"; }
  std::string_view operator()(const AddTerminals&) const { return "terminals.add"; }
  std::string_view operator()(const RemoveTerminals&) const { return "terminals.remove"; }
};

}  // namespace

std::string_view command_method(const Command& command) {
  return std::visit(Namer{}, command);
}

void validate(const Command& command, const Mission& mission) {
  if (std::holds_alternative<CreateMission>(command)) {
    const Mission empty;
    std::visit(Validator{empty}, command);
    return;
  }
  std::visit(Validator{mission}, command);
}

ChangeResult apply(const Command& command, Mission& mission) {
  return std::visit(Applier{mission}, command);
}

}  // namespace uavroute
