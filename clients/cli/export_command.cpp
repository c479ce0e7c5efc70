// `uavroute export MISSION --format geojson|plan|svg`: a live mission's
// routes as a map file (mission.map; docs/maps.md, "Exports of a live
// mission"), written by the same code as `solve --format`.
#include <memory>

#include "clients/cli/commands.hpp"
#include "clients/cli/map_output.hpp"
#include "clients/cli/online_support.hpp"
#include "server/protocol/map_view.hpp"

namespace uavroute::cli {

namespace {

struct ExportOptions {
  std::string mission;
  MapOutput map;
};

int export_mission(const Context& ctx, const ExportOptions& o) {
  client::Client c = connect(ctx);
  const nlohmann::json view = c.call("mission.map", {{"mission", o.mission}});
  return write_map(protocol::map_from_json(view), o.map);
}

}  // namespace

void add_export_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<ExportOptions>();
  o->map.format = "geojson";
  CLI::App* cmd = app.add_subcommand(
      "export",
      "a live mission's routes as GeoJSON, QGroundControl plans or SVG (mission.map)\n"
      "\n"
      "Writes what the live map draws: each UAV's route sampled along its Dubins\n"
      "arcs (at most every r/4), its position and heading, the destinations and\n"
      "the unassigned ones. GeoJSON and plans are in latitude and longitude: a\n"
      "planar mission needs --origin LAT,LON, the point its (0, 0) stands for.\n"
      "--format plan writes one QGroundControl plan per UAV (--uav ID on stdout\n"
      "or -o, --out-dir DIR for all). See docs/maps.md.");
  add_online_footer(cmd);
  cmd->add_option("MISSION", o->mission, "the mission")->required();
  cmd->add_option("--format", o->map.format, "geojson, plan or svg")
      ->check(CLI::IsMember({"geojson", "plan", "svg"}))
      ->capture_default_str();
  cmd->add_option("-o,--out", o->map.out, "write to FILE (default: stdout)")->type_name("FILE");
  add_map_output_options(cmd, o->map);
  on_run(cmd, ctx, [&ctx, o] { return export_mission(ctx, *o); });
}

}  // namespace uavroute::cli
