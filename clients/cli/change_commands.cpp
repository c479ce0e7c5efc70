// The commands that change a mission: `add`, `remove`, `uav add|remove|
// update|set-home`, `terminal add|remove` and `objective`. Each prints the
// new version and the UAVs whose routes changed. Positions are planar x, y
// in metres and headings radians counter-clockwise from east, or with
// --wgs84 (a mission created in WGS84) lat, lon in degrees and headings in
// degrees clockwise from north.
#include <charconv>
#include <cmath>
#include <memory>
#include <optional>

#include "clients/cli/commands.hpp"
#include "clients/cli/online_support.hpp"

namespace uavroute::cli {

namespace {

using nlohmann::json;

double parse_number(const std::string& text, const std::string& field) {
  double v = 0.0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size()) {
    throw InputError(field, res.ec == std::errc::result_out_of_range
                                ? "must be a finite number"
                                : "not a number: '" + text + "'");
  }
  if (!std::isfinite(v)) throw InputError(field, "must be a finite number");
  return v;
}

int send_change(const Context& ctx, const std::string& method, const json& params) {
  client::Client c = connect(ctx);
  print_change(c.call(method, params));
  return kOk;
}

struct AddOptions {
  std::string mission;
  std::vector<std::string> words;  // ID X Y, repeated
  bool wgs84 = false;
  std::optional<std::uint32_t> priority;
};

// Puts a position's two numbers under the frame's keys.
void put_position(json& j, bool wgs84, double a, double b) {
  j[wgs84 ? "lat" : "x"] = a;
  j[wgs84 ? "lon" : "y"] = b;
}

// Points as ID X Y (or ID LAT LON) triples: destinations, landing sites.
json points_of(const AddOptions& o, const char* what) {
  const std::vector<std::string>& words = o.words;
  if (words.size() % 3 != 0) {
    throw InputError(what, std::string(what) + "s come as ID " + (o.wgs84 ? "LAT LON" : "X Y") +
                               "; got " + std::to_string(words.size()) + " words");
  }
  const char* a = o.wgs84 ? ".lat" : ".x";
  const char* b = o.wgs84 ? ".lon" : ".y";
  json out = json::array();
  for (std::size_t i = 0; i < words.size(); i += 3) {
    const std::string& id = words[i];
    json p = {{"id", id}};
    put_position(p, o.wgs84, parse_number(words[i + 1], id + a),
                 parse_number(words[i + 2], id + b));
    if (o.priority) p["priority"] = *o.priority;
    out.push_back(std::move(p));
  }
  return out;
}

int add_destinations(const Context& ctx, const AddOptions& o) {
  return send_change(ctx, "destinations.add",
                     {{"mission", o.mission}, {"destinations", points_of(o, "DESTINATION")}});
}

void add_wgs84_flag(CLI::App* cmd, bool& wgs84) {
  cmd->add_flag("--wgs84", wgs84,
                "positions as LAT LON (degrees), headings in degrees clockwise from north: "
                "for a mission created in WGS84");
}

void add_terminal_commands(CLI::App& app, Context& ctx) {
  CLI::App* terminal = app.add_subcommand(
      "terminal", "landing sites of a mission created with terminals: add, remove");
  terminal->require_subcommand(1);
  add_online_footer(terminal);
  auto a = std::make_shared<AddOptions>();
  CLI::App* add = terminal->add_subcommand(
      "add",
      "add free landing sites (terminals.add)\n\nExample: uavroute terminal add ferry pad4 0 300");
  add->add_option("MISSION", a->mission, "the mission")->required();
  add->add_option("TERMINAL", a->words, "ID X Y (metres), or ID LAT LON with --wgs84, repeated")
      ->type_name("ID X Y")
      ->required();
  add_wgs84_flag(add, a->wgs84);
  on_run(add, ctx, [&ctx, a] {
    return send_change(ctx, "terminals.add",
                       {{"mission", a->mission}, {"terminals", points_of(*a, "TERMINAL")}});
  });
  auto r = std::make_shared<AddOptions>();
  CLI::App* remove = terminal->add_subcommand(
      "remove",
      "remove landing sites; one in use hands over to the nearest free one (terminals.remove)");
  remove->add_option("MISSION", r->mission, "the mission")->required();
  remove->add_option("ID", r->words, "the sites")->type_name("ID")->required();
  on_run(remove, ctx, [&ctx, r] {
    return send_change(ctx, "terminals.remove", {{"mission", r->mission}, {"ids", r->words}});
  });
}

// The pose every `uav` subcommand but remove takes: X Y HEADING (with
// --wgs84: LAT LON HEADING in degrees).
struct PoseArgs {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  bool wgs84 = false;
  json to_json() const {
    json j;
    put_position(j, wgs84, x, y);
    j["heading"] = heading;
    return j;
  }
};

void add_pose(CLI::App* cmd, PoseArgs& p, bool heading_required) {
  cmd->add_option("X", p.x, "east, in metres (--wgs84: latitude, degrees)")
      ->check(finite_number())
      ->required();
  cmd->add_option("Y", p.y, "north, in metres (--wgs84: longitude, degrees)")
      ->check(finite_number())
      ->required();
  CLI::Option* h =
      cmd->add_option("HEADING", p.heading,
                      "radians counter-clockwise from +x (east); --wgs84: degrees clockwise "
                      "from north" +
                          std::string(heading_required ? "" : "; default 0"))
          ->check(finite_number());
  if (heading_required) h->required();
  add_wgs84_flag(cmd, p.wgs84);
}

struct UavOptions {
  std::string mission;
  std::string id;
  PoseArgs pose;
  double radius = 0.0;
  std::string visited;
  std::optional<double> speed;
  std::optional<double> max_length;
};

void add_max_length(CLI::App* cmd, UavOptions& o, const char* what) {
  cmd->add_option("--max-length", o.max_length, what)->check(number_in(0, 1e12));
}

void add_uav_add(CLI::App* uav, Context& ctx) {
  auto o = std::make_shared<UavOptions>();
  CLI::App* cmd = uav->add_subcommand("add", "a UAV joins the mission (uavs.add)");
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  cmd->add_option("ID", o->id, "the new UAV's id")->required();
  add_pose(cmd, o->pose, true);
  cmd->add_option("RADIUS", o->radius, "minimum turning radius in metres (0: straight legs)")
      ->check(number_in(0, 1e9))
      ->required();
  cmd->add_option("--speed", o->speed, "metres per second (default 1)")
      ->check(number_in(0.001, 1e4));
  add_max_length(cmd, *o, "its range in metres from its pose back home");
  on_run(cmd, ctx, [&ctx, o] {
    json u = o->pose.to_json();
    u["id"] = o->id;
    u["turn_radius"] = o->radius;
    if (o->speed) u["speed"] = *o->speed;
    if (o->max_length) u["max_length"] = *o->max_length;
    return send_change(ctx, "uavs.add", {{"mission", o->mission}, {"uav", u}});
  });
}

void add_uav_remove(CLI::App* uav, Context& ctx) {
  auto o = std::make_shared<UavOptions>();
  CLI::App* cmd =
      uav->add_subcommand("remove", "a UAV leaves; others take its destinations (uavs.remove)");
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  cmd->add_option("ID", o->id, "the UAV")->required();
  on_run(cmd, ctx, [&ctx, o] {
    return send_change(ctx, "uavs.remove", {{"mission", o->mission}, {"id", o->id}});
  });
}

void add_uav_update(CLI::App* uav, Context& ctx) {
  auto o = std::make_shared<UavOptions>();
  CLI::App* cmd = uav->add_subcommand(
      "update",
      "a UAV reports its pose and its visits (uavs.update)\n"
      "\n"
      "A move under 1 m from where the plan holds the UAV only re-flies its route\n"
      "from the new pose; visited destinations leave the mission.");
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  cmd->add_option("ID", o->id, "the UAV")->required();
  add_pose(cmd, o->pose, true);
  cmd->add_option("--visited", o->visited, "destinations it visited, comma-separated")
      ->type_name("ID,ID,...");
  add_max_length(cmd, *o, "the range it has left, in metres from this pose back home");
  on_run(cmd, ctx, [&ctx, o] {
    const std::vector<std::string> visited =
        o->visited.empty() ? std::vector<std::string>{} : split_ids(o->visited, "--visited");
    json u = o->pose.to_json();
    u["id"] = o->id;
    if (o->max_length) u["max_length"] = *o->max_length;
    return send_change(ctx, "uavs.update",
                       {{"mission", o->mission}, {"uav", u}, {"visited", visited}});
  });
}

void add_uav_set_home(CLI::App* uav, Context& ctx) {
  auto o = std::make_shared<UavOptions>();
  CLI::App* cmd = uav->add_subcommand("set-home", "move the home a UAV returns to (uavs.set_home)");
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  cmd->add_option("ID", o->id, "the UAV")->required();
  add_pose(cmd, o->pose, false);
  on_run(cmd, ctx, [&ctx, o] {
    return send_change(ctx, "uavs.set_home",
                       {{"mission", o->mission}, {"id", o->id}, {"home", o->pose.to_json()}});
  });
}

void add_objective_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<AddOptions>();
  CLI::App* cmd = app.add_subcommand(
      "objective",
      "what a mission's plan minimises from now on (mission.set_objective)\n\nExample: "
      "uavroute objective demo makespan");
  add_online_footer(cmd);
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  auto objective = std::make_shared<std::string>();
  cmd->add_option("OBJECTIVE", *objective,
                  "total (the sum of route lengths) or makespan (when the last UAV is home)")
      ->check(CLI::IsMember({"total", "makespan"}))
      ->required();
  on_run(cmd, ctx, [&ctx, o, objective] {
    return send_change(ctx, "mission.set_objective",
                       {{"mission", o->mission}, {"objective", *objective}});
  });
}

}  // namespace

void add_change_commands(CLI::App& app, Context& ctx) {
  auto a = std::make_shared<AddOptions>();
  CLI::App* add = app.add_subcommand(
      "add",
      "add destinations to a mission (destinations.add)\n\nExample: uavroute add demo "
      "new1 1500 1500 new2 1600 -200");
  add_online_footer(add);
  add->add_option("MISSION", a->mission, "the mission")->required();
  add->add_option("DESTINATION", a->words, "ID X Y (metres), or ID LAT LON with --wgs84, repeated")
      ->type_name("ID X Y")
      ->required();
  add_wgs84_flag(add, a->wgs84);
  add->add_option("--priority", a->priority, "of every destination added (default 1)")
      ->check(CLI::Range(0u, 1000000u));
  on_run(add, ctx, [&ctx, a] { return add_destinations(ctx, *a); });

  auto r = std::make_shared<AddOptions>();
  CLI::App* remove = app.add_subcommand("remove", "cancel destinations (destinations.remove)");
  add_online_footer(remove);
  remove->add_option("MISSION", r->mission, "the mission")->required();
  remove->add_option("ID", r->words, "the destinations")->type_name("ID")->required();
  on_run(remove, ctx, [&ctx, r] {
    return send_change(ctx, "destinations.remove", {{"mission", r->mission}, {"ids", r->words}});
  });

  CLI::App* uav = app.add_subcommand("uav", "UAVs join, leave, report their pose, move home");
  uav->require_subcommand(1);
  add_online_footer(uav);  // set first: its subcommands inherit it
  add_uav_add(uav, ctx);
  add_uav_remove(uav, ctx);
  add_uav_update(uav, ctx);
  add_uav_set_home(uav, ctx);
  add_terminal_commands(app, ctx);
  add_objective_command(app, ctx);
}

}  // namespace uavroute::cli
