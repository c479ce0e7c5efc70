// The commands that change a mission: `add`, `remove`, `uav add|remove|
// update|set-home` and `terminal add|remove`. Each prints the new version and the UAVs whose routes
// changed.
#include <charconv>
#include <cmath>
#include <memory>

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
};

// Points as ID X Y triples: destinations, landing sites.
json points_of(const std::vector<std::string>& words, const char* what) {
  if (words.size() % 3 != 0) {
    throw InputError(what, std::string(what) + "s come as ID X Y; got " +
                               std::to_string(words.size()) + " words");
  }
  json out = json::array();
  for (std::size_t i = 0; i < words.size(); i += 3) {
    const std::string& id = words[i];
    out.push_back({{"id", id},
                   {"x", parse_number(words[i + 1], id + ".x")},
                   {"y", parse_number(words[i + 2], id + ".y")}});
  }
  return out;
}

int add_destinations(const Context& ctx, const AddOptions& o) {
  return send_change(ctx, "destinations.add",
                     {{"mission", o.mission}, {"destinations", points_of(o.words, "DESTINATION")}});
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
  add->add_option("TERMINAL", a->words, "ID X Y (metres), repeated")
      ->type_name("ID X Y")
      ->required();
  on_run(add, ctx, [&ctx, a] {
    return send_change(ctx, "terminals.add",
                       {{"mission", a->mission}, {"terminals", points_of(a->words, "TERMINAL")}});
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

// The pose every `uav` subcommand but remove takes: X Y HEADING.
struct PoseArgs {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

void add_pose(CLI::App* cmd, PoseArgs& p, bool heading_required) {
  cmd->add_option("X", p.x, "east, in metres")->check(finite_number())->required();
  cmd->add_option("Y", p.y, "north, in metres")->check(finite_number())->required();
  CLI::Option* h = cmd->add_option("HEADING", p.heading,
                                   "radians counter-clockwise from +x (east)" +
                                       std::string(heading_required ? "" : "; default 0"))
                       ->check(finite_number());
  if (heading_required) h->required();
}

struct UavOptions {
  std::string mission;
  std::string id;
  PoseArgs pose;
  double radius = 0.0;
  std::string visited;
};

void add_uav_add(CLI::App* uav, Context& ctx) {
  auto o = std::make_shared<UavOptions>();
  CLI::App* cmd = uav->add_subcommand("add", "a UAV joins the mission (uavs.add)");
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  cmd->add_option("ID", o->id, "the new UAV's id")->required();
  add_pose(cmd, o->pose, true);
  cmd->add_option("RADIUS", o->radius, "minimum turning radius in metres (0: straight legs)")
      ->check(number_in(0, 1e9))
      ->required();
  on_run(cmd, ctx, [&ctx, o] {
    return send_change(ctx, "uavs.add",
                       {{"mission", o->mission},
                        {"uav",
                         {{"id", o->id},
                          {"x", o->pose.x},
                          {"y", o->pose.y},
                          {"heading", o->pose.heading},
                          {"turn_radius", o->radius}}}});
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
  on_run(cmd, ctx, [&ctx, o] {
    const std::vector<std::string> visited =
        o->visited.empty() ? std::vector<std::string>{} : split_ids(o->visited, "--visited");
    return send_change(
        ctx, "uavs.update",
        {{"mission", o->mission},
         {"uav", {{"id", o->id}, {"x", o->pose.x}, {"y", o->pose.y}, {"heading", o->pose.heading}}},
         {"visited", visited}});
  });
}

void add_uav_set_home(CLI::App* uav, Context& ctx) {
  auto o = std::make_shared<UavOptions>();
  CLI::App* cmd = uav->add_subcommand("set-home", "move the home a UAV returns to (uavs.set_home)");
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  cmd->add_option("ID", o->id, "the UAV")->required();
  add_pose(cmd, o->pose, false);
  on_run(cmd, ctx, [&ctx, o] {
    return send_change(
        ctx, "uavs.set_home",
        {{"mission", o->mission},
         {"id", o->id},
         {"home", {{"x", o->pose.x}, {"y", o->pose.y}, {"heading", o->pose.heading}}}});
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
  add->add_option("DESTINATION", a->words, "ID X Y (metres), repeated")
      ->type_name("ID X Y")
      ->required();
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
}

}  // namespace uavroute::cli
