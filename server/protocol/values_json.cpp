#include "server/protocol/values_json.hpp"

#include <algorithm>

#include "core/limits.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/read.hpp"

namespace uavroute::protocol {

namespace {

json pose_to_json(const Pose& p) {
  return {{"x", p.x}, {"y", p.y}, {"heading", p.heading}};
}

std::vector<Destination> destinations_from_json(const json& params, const char* key, bool required,
                                                const Frame& frame) {
  const json& a = read_array(params, "", key, required);
  std::vector<Destination> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    out.push_back(problem_destination_from_json(a[i], index_path(key, i), frame));
  return out;
}

ObjectiveKind objective_from_json(const json& p) {
  const std::string name = read_string(p, "", "objective");
  const auto kind = objective_from_name(name);
  if (!kind) bad_field("objective", "expected \"total\" or \"makespan\"");
  return *kind;
}

// Landing sites have a destination's shape: {id, x, y} (lat, lon in WGS84).
std::vector<Terminal> terminals_from_json(const json& params, bool required, const Frame& frame) {
  const json& a = read_array(params, "", "terminals", required);
  std::vector<Terminal> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Destination d = destination_from_json(a[i], index_path("terminals", i), frame);
    out.push_back({d.id, d.at});
  }
  return out;
}

json terminals_to_json(const std::vector<Terminal>& ts) {
  json out = json::array();
  for (const Terminal& t : ts)
    out.push_back({{"id", t.id}, {"x", t.at.x}, {"y", t.at.y}});
  return out;
}

Command create_from_json(const json& p) {
  require_object(
      p, "",
      {"mission", "frame", "origin", "uavs", "destinations", "objective", "terminals", "max_uavs"});
  CreateMission c;
  const json& uavs = read_array(p, "", "uavs");
  const Frame frame = frame_from_json(p, uavs.empty() ? nullptr : &uavs[0]);
  if (frame.geographic()) c.origin = frame.geo().origin();
  for (std::size_t i = 0; i < uavs.size(); ++i)
    c.uavs.push_back(problem_uav_from_json(uavs[i], index_path("uavs", i), frame));
  c.destinations = destinations_from_json(p, "destinations", false, frame);
  if (p.contains("objective")) c.objective = objective_from_json(p);
  c.terminals = terminals_from_json(p, false, frame);
  if (p.contains("max_uavs")) {
    c.max_uavs = static_cast<std::size_t>(
        read_integer(p, "", "max_uavs", 1, static_cast<long long>(limits::kMaxUavs)));
  }
  return c;
}

// A pose of uavs.update ("uav": id and pose) or uavs.set_home ("home").
Pose framed_pose(const json& j, const std::string& where, const Frame& frame, bool with_id,
                 bool heading_required) {
  frame.refuse_other_keys(j, where);
  if (frame.geographic()) {
    with_id ? require_object(j, where, {"id", "lat", "lon", "heading"})
            : require_object(j, where, {"lat", "lon", "heading"});
  } else {
    with_id ? require_object(j, where, {"id", "x", "y", "heading"})
            : require_object(j, where, {"x", "y", "heading"});
  }
  return frame.read_pose(j, where, heading_required);
}

Uav uav_members(const json& j, const std::string& where, const Frame& frame) {
  frame.refuse_other_keys(j, where);
  Uav u;
  u.id = read_string(j, where, "id");
  u.pose = frame.read_pose(j, where, false);
  u.turn_radius = read_number(j, where, "turn_radius", 0.0);
  u.fixed_cost = read_number(j, where, "fixed_cost", 0.0);
  if (j.contains("home")) {
    const std::string w = field_path(where, "home");
    frame.refuse_other_keys(j.at("home"), w);
    if (frame.geographic()) {
      require_object(j.at("home"), w, {"lat", "lon", "heading"});
    } else {
      require_object(j.at("home"), w, {"x", "y", "heading"});
    }
    u.home = frame.read_pose(j.at("home"), w, false);
  }
  return u;
}

}  // namespace

Uav uav_from_json(const json& j, const std::string& where, const Frame& frame) {
  frame.refuse_other_keys(j, where);
  if (frame.geographic()) {
    require_object(j, where, {"id", "lat", "lon", "heading", "turn_radius", "fixed_cost", "home"});
  } else {
    require_object(j, where, {"id", "x", "y", "heading", "turn_radius", "fixed_cost", "home"});
  }
  return uav_members(j, where, frame);
}

Uav problem_uav_from_json(const json& j, const std::string& where, const Frame& frame) {
  frame.refuse_other_keys(j, where);
  if (frame.geographic()) {
    require_object(j, where,
                   {"id", "lat", "lon", "heading", "turn_radius", "fixed_cost", "home", "speed",
                    "max_length"});
  } else {
    require_object(
        j, where,
        {"id", "x", "y", "heading", "turn_radius", "fixed_cost", "home", "speed", "max_length"});
  }
  Uav u = uav_members(j, where, frame);
  u.speed = read_number(j, where, "speed", 1.0);
  if (j.contains("max_length")) u.max_length = read_number(j, where, "max_length");
  return u;
}

json uav_to_json(const Uav& u, const Frame& frame) {
  json j = {{"id", u.id}};
  frame.put_point(j, u.pose.point());
  j["heading"] = frame.heading_out(u.pose.point(), u.pose.heading);
  j["turn_radius"] = u.turn_radius;
  if (u.fixed_cost != 0.0) j["fixed_cost"] = u.fixed_cost;
  if (u.home) {
    json h;
    frame.put_point(h, u.home->point());
    h["heading"] = frame.heading_out(u.home->point(), u.home->heading);
    j["home"] = h;
  }
  if (u.speed != 1.0) j["speed"] = u.speed;
  if (u.max_length) j["max_length"] = *u.max_length;
  return j;
}

Destination destination_from_json(const json& j, const std::string& where, const Frame& frame) {
  frame.refuse_other_keys(j, where);
  if (frame.geographic()) {
    require_object(j, where, {"id", "lat", "lon"});
  } else {
    require_object(j, where, {"id", "x", "y"});
  }
  Destination d;
  d.id = read_string(j, where, "id");
  d.at = frame.read_point(j, where);
  return d;
}

Destination problem_destination_from_json(const json& j, const std::string& where,
                                          const Frame& frame) {
  frame.refuse_other_keys(j, where);
  if (frame.geographic()) {
    require_object(j, where, {"id", "lat", "lon", "priority"});
  } else {
    require_object(j, where, {"id", "x", "y", "priority"});
  }
  Destination d;
  d.id = read_string(j, where, "id");
  d.at = frame.read_point(j, where);
  d.priority =
      static_cast<std::uint32_t>(read_integer(j, where, "priority", 0, limits::kMaxPriority, 1));
  return d;
}

json destination_to_json(const Destination& d, const Frame& frame) {
  json j = {{"id", d.id}};
  frame.put_point(j, d.at);
  if (d.priority != 1) j["priority"] = d.priority;
  return j;
}

Problem problem_from_json(const json& j) {
  return framed_problem_from_json(j).problem;
}

FramedProblem framed_problem_from_json(const json& j) {
  require_object(j, "",
                 {"frame", "origin", "uavs", "destinations", "terminals", "max_uavs", "objective"});
  FramedProblem out;
  const json& uavs = read_array(j, "", "uavs");
  out.frame = frame_from_json(j, uavs.empty() ? nullptr : &uavs[0]);
  const Frame& frame = out.frame;
  Problem& p = out.problem;
  for (std::size_t i = 0; i < uavs.size(); ++i)
    p.uavs.push_back(problem_uav_from_json(uavs[i], index_path("uavs", i), frame));
  const json& dests = read_array(j, "", "destinations");
  for (std::size_t i = 0; i < dests.size(); ++i)
    p.destinations.push_back(
        problem_destination_from_json(dests[i], index_path("destinations", i), frame));
  if (j.contains("objective")) p.objective = objective_from_json(j);
  const json& terminals = read_array(j, "", "terminals");
  for (std::size_t i = 0; i < terminals.size(); ++i) {
    const Destination d = destination_from_json(terminals[i], index_path("terminals", i), frame);
    p.terminals.push_back({d.id, d.at});
  }
  if (j.contains("max_uavs")) {
    p.max_uavs = static_cast<std::size_t>(read_integer(j, "", "max_uavs", 0, 1'000'000));
  }
  try {
    validate(p);
  } catch (const Error& e) {
    throw from_core(e);
  }
  return out;
}

json problem_to_json(const Problem& p, const Frame& frame) {
  json uavs = json::array(), dests = json::array(), terms = json::array();
  for (const Uav& u : p.uavs)
    uavs.push_back(uav_to_json(u, frame));
  for (const Destination& d : p.destinations)
    dests.push_back(destination_to_json(d, frame));
  for (const Terminal& t : p.terminals)
    terms.push_back(destination_to_json({t.id, t.at}, frame));
  json j = {{"uavs", uavs}, {"destinations", dests}};
  if (frame.geographic()) frame.describe(j);
  if (!p.terminals.empty()) j["terminals"] = terms;
  if (p.max_uavs) j["max_uavs"] = *p.max_uavs;
  if (p.objective != ObjectiveKind::total) j["objective"] = objective_name(p.objective);
  return j;
}

json solution_to_json(const Problem& problem, const Solution& s, const Frame& frame) {
  json routes = json::array();
  for (const Route& r : s.routes) {
    json seq = json::array();
    for (std::size_t d : r.sequence)
      seq.push_back(problem.destinations[d].id);
    const std::string end = r.terminal ? problem.terminals[*r.terminal].id : "home";
    const Point end_at =
        r.terminal ? problem.terminals[*r.terminal].at : problem.uavs[r.uav].home_pose().point();
    json legs = json::array();
    for (const Leg& l : r.legs) {
      const Point at = l.to == Leg::kEnd ? end_at : problem.destinations[l.to].at;
      legs.push_back({{"to", l.to == Leg::kEnd ? end : problem.destinations[l.to].id},
                      {"word", std::string(word_name(l.word))},
                      {"length", l.length},
                      {"arrival_heading", frame.heading_out(at, l.arrival_heading)}});
    }
    json route = {{"uav", problem.uavs[r.uav].id},
                  {"sequence", seq},
                  {"end", end},
                  {"length", r.length},
                  {"time", r.length / problem.uavs[r.uav].speed},
                  {"legs", legs}};
    if (r.range_short) route["range_short"] = true;
    routes.push_back(route);
  }
  json unassigned = json::array();
  for (const Unassigned& u : s.unassigned)
    unassigned.push_back({{"id", problem.destinations[u.destination].id}, {"reason", u.reason}});
  double longest = 0.0, total = 0.0;
  for (const Route& r : s.routes) {
    longest = std::max(longest, r.length / problem.uavs[r.uav].speed);
    total += r.length;
  }
  json out = {{"algorithm", s.algorithm}, {"objective", objective_name(s.objective)},
              {"cost", s.cost},           {"lower_bound", s.lower_bound},
              {"total_length", total},    {"makespan", longest},
              {"routes", routes},         {"unassigned", unassigned}};
  if (frame.geographic()) frame.describe(out);
  // gap = cost / lower bound − 1: how far from optimal, at worst.
  out["gap"] = s.lower_bound > 0 ? json(s.cost / s.lower_bound - 1.0) : json(nullptr);
  return out;
}

Command command_from_json(std::string_view method, const json& p, const Frame& frame) {
  if (method == "mission.create") return create_from_json(p);
  if (method == "destinations.add") {
    require_object(p, "", {"mission", "destinations"});
    return AddDestinations{destinations_from_json(p, "destinations", true, frame)};
  }
  if (method == "destinations.remove") {
    require_object(p, "", {"mission", "ids"});
    return RemoveDestinations{read_strings(p, "", "ids", true)};
  }
  if (method == "uavs.add") {
    require_object(p, "", {"mission", "uav"});
    read_object(p, "", "uav");
    return AddUav{problem_uav_from_json(p.at("uav"), "uav", frame)};
  }
  if (method == "uavs.remove") {
    require_object(p, "", {"mission", "id"});
    return RemoveUav{read_string(p, "", "id")};
  }
  if (method == "uavs.update") {
    require_object(p, "", {"mission", "uav", "visited"});
    const json& u = read_object(p, "", "uav");
    frame.refuse_other_keys(u, "uav");
    if (frame.geographic()) {
      require_object(u, "uav", {"id", "lat", "lon", "heading", "max_length"});
    } else {
      require_object(u, "uav", {"id", "x", "y", "heading", "max_length"});
    }
    UpdateUav c{read_string(u, "uav", "id"), frame.read_pose(u, "uav", true),
                read_strings(p, "", "visited", false)};
    if (u.contains("max_length")) c.max_length = read_number(u, "uav", "max_length");
    return c;
  }
  if (method == "mission.set_objective") {
    require_object(p, "", {"mission", "objective"});
    if (!p.contains("objective")) bad_field("objective", "required");
    return SetObjective{objective_from_json(p)};
  }
  if (method == "terminals.add") {
    require_object(p, "", {"mission", "terminals"});
    return AddTerminals{terminals_from_json(p, true, frame)};
  }
  if (method == "terminals.remove") {
    require_object(p, "", {"mission", "ids"});
    return RemoveTerminals{read_strings(p, "", "ids", true)};
  }
  if (method == "uavs.set_home") {
    require_object(p, "", {"mission", "id", "home"});
    const json& h = read_object(p, "", "home");
    const Pose home = framed_pose(h, "home", frame, false, false);
    return SetHome{read_string(p, "", "id"), home};
  }
  throw ProtocolError(kMethodNotFound, "method", "'" + std::string(method) + "' is no change");
}

namespace {

struct ToJson {
  json operator()(const CreateMission& c) const {
    json uavs = json::array(), dests = json::array();
    for (const Uav& u : c.uavs)
      uavs.push_back(uav_to_json(u));
    for (const Destination& d : c.destinations)
      dests.push_back(destination_to_json(d));
    json out = {{"uavs", uavs}, {"destinations", dests}};
    if (c.objective != ObjectiveKind::total) out["objective"] = objective_name(c.objective);
    if (!c.terminals.empty()) out["terminals"] = terminals_to_json(c.terminals);
    if (c.max_uavs) out["max_uavs"] = *c.max_uavs;
    return out;
  }
  json operator()(const AddDestinations& c) const {
    json dests = json::array();
    for (const Destination& d : c.destinations)
      dests.push_back(destination_to_json(d));
    return {{"destinations", dests}};
  }
  json operator()(const RemoveDestinations& c) const { return {{"ids", c.ids}}; }
  json operator()(const AddUav& c) const { return {{"uav", uav_to_json(c.uav)}}; }
  json operator()(const RemoveUav& c) const { return {{"id", c.id}}; }
  json operator()(const UpdateUav& c) const {
    json u = pose_to_json(c.pose);
    u["id"] = c.id;
    if (c.max_length) u["max_length"] = *c.max_length;
    return {{"uav", u}, {"visited", c.visited}};
  }
  json operator()(const SetHome& c) const { return {{"id", c.id}, {"home", pose_to_json(c.home)}}; }
  json operator()(const SetObjective& c) const {
    return {{"objective", objective_name(c.objective)}};
  }
  json operator()(const AddTerminals& c) const {
    return {{"terminals", terminals_to_json(c.terminals)}};
  }
  json operator()(const RemoveTerminals& c) const { return {{"ids", c.ids}}; }
};

}  // namespace

json command_to_json(const Command& command) {
  return std::visit(ToJson{}, command);
}

}  // namespace uavroute::protocol
