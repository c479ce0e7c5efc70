#include "incremental/commands.hpp"

#include <unordered_set>

#include "core/checks.hpp"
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
    if (m_.has_uav(id) || m_.has_destination(id) || !batch_.insert(id).second) {
      throw Error(Errc::duplicate_id, field, "'" + id + "' is already used in this mission");
    }
  }

 private:
  const Mission& m_;
  std::unordered_set<std::string> batch_;
};

void check_uav(const Uav& u, const std::string& f, NewIds& ids) {
  ids.take(u.id, f + ".id");
  check_pose(u.pose, f);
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

void check_known_uav(const Mission& m, const std::string& id, const std::string& field) {
  if (!m.has_uav(id)) throw Error(Errc::unknown_id, field, "no UAV '" + id + "'");
}

struct Validator {
  const Mission& m;

  void operator()(const CreateMission& c) const {
    check_count(c.uavs.size(), limits::kMaxUavs, "uavs");
    check_count(c.destinations.size(), limits::kMaxItemsPerChange, "destinations");
    NewIds ids(m);
    for (std::size_t i = 0; i < c.uavs.size(); ++i)
      check_uav(c.uavs[i], at("uavs", i), ids);
    check_destinations(c.destinations, "destinations", ids);
    if (c.origin) check_lat_lon(*c.origin, "origin");
    if (!c.destinations.empty() && c.uavs.empty()) {
      throw Error(Errc::infeasible, "destinations", "a mission needs a UAV before destinations");
    }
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
  }
  void operator()(const RemoveDestinations& c) const { check_known_destinations(m, c.ids, "ids"); }
  void operator()(const AddUav& c) const {
    check_count(m.uav_count() + 1, limits::kMaxUavs, "uav");
    NewIds ids(m);
    check_uav(c.uav, "uav", ids);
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
    check_pose(c.home, "home");
  }
  void operator()(const SetObjective&) const {}  // any ObjectiveKind is valid
};

struct Applier {
  Mission& m;
  ChangeResult operator()(const CreateMission& c) const {
    m.set_origin(c.origin);
    ChangeResult last{m.version(), {}};
    m.start_with_objective(c.objective);  // before the plan is built: no version of its own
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
