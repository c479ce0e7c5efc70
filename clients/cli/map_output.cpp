#include "clients/cli/map_output.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "clients/cli/cli_support.hpp"
#include "clients/cli/svg_render.hpp"
#include "server/protocol/geojson.hpp"

namespace uavroute::cli {

namespace {

void emit(const std::string& path, const std::string& field, const std::string& text) {
  if (path.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
  } else {
    write_text_file(path, field, text);
  }
}

protocol::MapView on_earth(const protocol::MapView& v, const MapOutput& o) {
  if (v.geographic || o.origin.empty()) return v;
  return protocol::place_on_earth(v, protocol::parse_lat_lon(o.origin, "--origin"));
}

// A UAV id as a file name: ids may hold any character, a file name may not.
std::string file_name(const std::string& id) {
  std::string out;
  for (char ch : id) {
    const bool safe =
        std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
    out += safe ? ch : '_';
  }
  if (out.empty() || out[0] == '.') out = "_" + out;
  return out + ".plan";
}

}  // namespace

void add_map_output_options(CLI::App* cmd, MapOutput& o) {
  cmd->add_option("--uav", o.uav, "plan: the UAV whose plan to write")->type_name("ID");
  cmd->add_option("--out-dir", o.out_dir, "plan: write DIR/UAV.plan for every UAV")
      ->type_name("DIR");
  cmd->add_option("--origin", o.origin, "a planar map's (0, 0) on the Earth, for GeoJSON and plans")
      ->type_name("LAT,LON");
  cmd->add_option("--altitude", o.plan.altitude, "plan: waypoint altitude above home (m)")
      ->check(number_in(0, 100000))
      ->capture_default_str();
  cmd->add_option("--arc-step", o.plan.arc_step_degrees,
                  "plan: a waypoint each time the planned arcs turn this many degrees (0: none)")
      ->check(number_in(0, 360))
      ->capture_default_str();
  cmd->add_flag_callback(
      "--no-takeoff", [&o] { o.plan.takeoff = false; },
      "plan: no take-off item, even for a UAV at its home");
}

int write_map(const protocol::MapView& view, const MapOutput& o) {
  if (o.format == "svg") {
    emit(o.out, "--out", render_svg(view));
    return kOk;
  }
  const protocol::MapView v = on_earth(view, o);
  if (!v.geographic) {
    throw InputError(
        "--origin",
        "'" + view.mission +
            "' is planar: GeoJSON and plans are in "
            "latitude and longitude; give --origin LAT,LON, the point its (0, 0) stands for");
  }
  if (o.format == "geojson") {
    emit(o.out, "--out", protocol::geojson_from_map(v).dump(1) + "\n");
    return kOk;
  }
  // plan
  if (!o.uav.empty()) {
    emit(o.out, "--out", protocol::plan_from_map(v, o.uav, o.plan).dump(2) + "\n");
    return kOk;
  }
  if (o.out_dir.empty()) {
    throw InputError("--uav", "a plan is one UAV's: give --uav ID, or --out-dir DIR for all");
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  for (const protocol::MapView::Uav& u : v.uavs) {
    const std::string path = (std::filesystem::path(o.out_dir) / file_name(u.id)).string();
    write_text_file(path, "--out-dir", protocol::plan_from_map(v, u.id, o.plan).dump(2) + "\n");
    std::fprintf(stderr, "wrote %s\n", path.c_str());
  }
  return kOk;
}

}  // namespace uavroute::cli
