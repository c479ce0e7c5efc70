// Writing a map (a solution or a live mission) as GeoJSON, QGroundControl
// plans or SVG: the options `solve --format`, `export` and `render` share,
// and the one function that writes them.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "server/protocol/map_view.hpp"
#include "server/protocol/qgc_plan.hpp"

namespace uavroute::cli {

struct MapOutput {
  std::string format;   // geojson, plan, svg
  std::string out;      // -o FILE (stdout when empty)
  std::string out_dir;  // plan: one file per UAV here
  std::string uav;      // plan: this UAV only
  std::string origin;   // LAT,LON: places a planar map on the Earth
  protocol::PlanOptions plan;
};

/// Adds --uav, --out-dir, --origin, --altitude, --arc-step and
/// --no-takeoff (the format and -o are the command's own).
void add_map_output_options(CLI::App* cmd, MapOutput& o);

/// Writes the view as o.format asks. A plan needs --uav (one plan on
/// stdout or -o) or --out-dir (DIR/UAV.plan for every UAV). Returns kOk.
int write_map(const protocol::MapView& view, const MapOutput& o);

}  // namespace uavroute::cli
