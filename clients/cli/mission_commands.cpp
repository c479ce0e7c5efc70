// `uavroute mission create|list|delete` and `uavroute improve`.
#include <cstdio>
#include <memory>
#include <optional>

#include "clients/cli/commands.hpp"
#include "clients/cli/online_support.hpp"
#include "clients/cli/route_table.hpp"
#include "server/protocol/methods.hpp"

namespace uavroute::cli {

namespace {

using nlohmann::json;

struct CreateOptions {
  std::string name;
  std::string in;
  std::optional<long long> max_uavs;  // checked by the server (-32602 naming max_uavs)
};

int create(const Context& ctx, const CreateOptions& o) {
  json params = json::object();
  if (!o.in.empty()) {
    params = json::parse(read_text_file(o.in, "--in"));
    if (!params.is_object()) throw InputError("--in", "expected a JSON object in '" + o.in + "'");
  }
  params["mission"] = o.name;
  if (o.max_uavs) params["max_uavs"] = *o.max_uavs;
  client::Client c = connect(ctx);
  const json r = c.call("mission.create", params);
  std::printf("created %s, version %lld\n", o.name.c_str(), r.at("version").get<long long>());
  return kOk;
}

int list(const Context& ctx, bool as_json) {
  client::Client c = connect(ctx);
  const json r = c.call("mission.list");
  if (as_json) {
    print_json(r);
    return kOk;
  }
  if (r.at("missions").empty()) std::printf("no missions on %s\n", ctx.server.c_str());
  for (const auto& m : r.at("missions")) {
    std::printf("%-20s version %-6lld uavs %-3zu destinations %-6zu %s\n",
                m.at("mission").get<std::string>().c_str(), m.at("version").get<long long>(),
                m.at("uavs").get<std::size_t>(), m.at("destinations").get<std::size_t>(),
                cost_summary(m).c_str());
  }
  return kOk;
}

int remove_mission(const Context& ctx, const std::string& name) {
  client::Client c = connect(ctx);
  c.call("mission.delete", {{"mission", name}});
  std::printf("deleted %s\n", name.c_str());
  return kOk;
}

struct ImproveOptions {
  std::string mission;
  double budget_ms = 50.0;
  int headings = 16;
};

int improve(const Context& ctx, const ImproveOptions& o) {
  client::Client c = connect(ctx);
  const json r =
      c.call("mission.improve",
             {{"mission", o.mission}, {"budget_ms", o.budget_ms}, {"headings", o.headings}});
  const json now = c.call("routes.get", {{"mission", o.mission}});
  if (r.at("changed").empty()) {
    std::printf("no route got shorter; version %lld, %s\n", now.at("version").get<long long>(),
                cost_summary(now).c_str());
  } else {
    std::printf("version %lld; routes changed: %s; %s\n", r.at("version").get<long long>(),
                id_list(r.at("changed")).c_str(), cost_summary(now).c_str());
  }
  return kOk;
}

void add_create(CLI::App* mission, Context& ctx) {
  auto o = std::make_shared<CreateOptions>();
  CLI::App* cmd = mission->add_subcommand(
      "create",
      "create a mission (mission.create)\n"
      "\n"
      "FILE holds its UAVs and destinations: {\"uavs\": [...], \"destinations\": [...]}\n"
      "(objects as in docs/protocol.md); without --in the mission starts empty.");
  cmd->add_option("NAME", o->name, "the mission's name (1-200 characters)")->required();
  cmd->add_option("-i,--in", o->in, "read the UAVs and destinations from FILE (JSON)")
      ->type_name("FILE");
  cmd->add_option("--max-uavs", o->max_uavs,
                  "fly at most N of its UAVs (1-10,000; CT's certificate; overrides the file's "
                  "max_uavs)")
      ->type_name("N");
  on_run(cmd, ctx, [&ctx, o] { return create(ctx, *o); });
}

}  // namespace

void add_improve_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<ImproveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "improve",
      "improve the served routes for longer (mission.improve)\n"
      "\n"
      "Local search, then arrival headings by dynamic programming, for up to\n"
      "--budget-ms. Routes that get shorter are served (and pushed to watchers)\n"
      "with a new version; the server also does this by itself when a mission is\n"
      "left alone for half a second.");
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  cmd->add_option("--budget-ms", o->budget_ms, "time to spend, in ms (0-1000)")
      ->check(number_in(0, protocol::kMaxImproveMs))
      ->capture_default_str();
  cmd->add_option("--headings", o->headings, "arrival headings tried per destination (1-64)")
      ->check(whole_number(1, 64))
      ->capture_default_str();
  add_online_footer(cmd);
  on_run(cmd, ctx, [&ctx, o] { return improve(ctx, *o); });
}

void add_mission_commands(CLI::App& app, Context& ctx) {
  CLI::App* mission = app.add_subcommand("mission", "create, list or delete missions");
  mission->require_subcommand(1);
  add_online_footer(mission);  // set first: its subcommands inherit it
  add_create(mission, ctx);

  auto as_json = std::make_shared<bool>(false);
  CLI::App* list_cmd =
      mission->add_subcommand("list", "the missions, their sizes and costs (mission.list)");
  list_cmd->add_flag("--json", *as_json, "print the raw answer");
  on_run(list_cmd, ctx, [&ctx, as_json] { return list(ctx, *as_json); });

  auto name = std::make_shared<std::string>();
  CLI::App* del =
      mission->add_subcommand("delete", "delete a mission and its stored changes (mission.delete)");
  del->add_option("NAME", *name, "the mission")->required();
  on_run(del, ctx, [&ctx, name] { return remove_mission(ctx, *name); });
}

}  // namespace uavroute::cli
