// The map commands: `render` (SVG of a problem's solution) and `import`
// (destinations from GeoJSON Points or a QGroundControl plan's waypoints).
#include <cstdio>
#include <memory>

#include "clients/cli/commands.hpp"
#include "clients/cli/map_output.hpp"
#include "core/best.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/geojson.hpp"
#include "server/protocol/line.hpp"
#include "server/protocol/qgc_plan.hpp"
#include "server/protocol/values_json.hpp"

namespace uavroute::cli {

namespace {

using nlohmann::json;

json read_json_file(const std::string& path, const std::string& field) {
  const std::string text = read_text_file(path, field);
  try {
    return protocol::parse_line(text);
  } catch (const protocol::ProtocolError& e) {
    throw InputError(field, "'" + path + "' is not JSON: " + e.reason());
  }
}

struct RenderOptions {
  std::string in;
  MapOutput map;
};

int render(const RenderOptions& o) {
  const protocol::FramedProblem fp =
      protocol::framed_problem_from_json(read_json_file(o.in, "--in"));
  const Solution s = solve_best(fp.problem);
  MapOutput m = o.map;
  m.format = "svg";
  return write_map(protocol::map_from_solution(fp.problem, s, fp.frame, "best"), m);
}

struct ImportOptions {
  std::string file;
  std::string format;  // geojson, plan; empty: from the file's name or content
  std::string prefix;
};

int import(const ImportOptions& o) {
  const json doc = read_json_file(o.file, "FILE");
  std::string format = o.format;
  if (format.empty()) format = doc.is_object() && doc.contains("fileType") ? "plan" : "geojson";
  const std::vector<protocol::GeoPoint> points = format == "plan"
                                                     ? protocol::waypoints_from_plan(doc)
                                                     : protocol::destinations_from_geojson(doc);
  json dests = json::array();
  for (const protocol::GeoPoint& p : points)
    dests.push_back({{"id", o.prefix + p.id}, {"lat", p.at.lat}, {"lon", p.at.lon}});
  const json out = {{"frame", "wgs84"}, {"destinations", dests}};
  const std::string text = out.dump(2) + "\n";
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fprintf(stderr, "%zu destinations from %s\n", points.size(), o.file.c_str());
  return kOk;
}

}  // namespace

void add_map_commands(CLI::App& app, Context& ctx) {
  auto r = std::make_shared<RenderOptions>();
  CLI::App* render_cmd = app.add_subcommand(
      "render",
      "draw a problem's best routes as SVG\n"
      "\n"
      "Solves the problem (-i FILE, planar or wgs84) with best and writes an SVG\n"
      "picture (-o FILE, else stdout): each UAV's route along its arcs in its own\n"
      "colour, destinations, UAVs on their headings, homes, a scale bar, and the\n"
      "cost, lower bound and gap. 'solve --format svg' does the same for any\n"
      "algorithm.");
  render_cmd->add_option("-i,--in", r->in, "the problem (JSON)")->required()->type_name("FILE");
  render_cmd->add_option("-o,--out", r->map.out, "write the SVG to FILE")->type_name("FILE");
  on_run(render_cmd, ctx, [r] { return render(*r); });

  auto i = std::make_shared<ImportOptions>();
  CLI::App* import_cmd = app.add_subcommand(
      "import",
      "destinations from GeoJSON Points or a QGroundControl plan\n"
      "\n"
      "Reads FILE (GeoJSON: every Point and MultiPoint, ids from properties.id or\n"
      "the Feature's id; a .plan: every NAV_WAYPOINT, named wp1, wp2, ...) and\n"
      "prints {\"frame\": \"wgs84\", \"destinations\": [{\"id\", \"lat\", \"lon\"}]} for a\n"
      "problem file or a mission (docs/maps.md).");
  import_cmd->add_option("FILE", i->file, "the GeoJSON or .plan file")->required();
  import_cmd->add_option("--format", i->format, "geojson or plan (default: from the content)")
      ->check(CLI::IsMember({"geojson", "plan"}));
  import_cmd->add_option("--prefix", i->prefix, "put PREFIX before every id")->type_name("PREFIX");
  on_run(import_cmd, ctx, [i] { return import(*i); });
}

}  // namespace uavroute::cli
