// `uavroute solve`: one of the chapter's algorithms (or `best`) on a
// problem file, shown as a table or as JSON.
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "clients/cli/commands.hpp"
#include "clients/cli/map_output.hpp"
#include "clients/cli/route_table.hpp"
#include "clients/cli/tsplib.hpp"
#include "core/error.hpp"
#include "core/routing.hpp"
#include "server/protocol/values_json.hpp"

namespace uavroute::cli {

namespace {

constexpr const char* kDescription =
    "solve a problem file: best, or one of the chapter's algorithms\n"
    "\n"
    "Reads a problem (JSON, from --in or stdin; or a TSPLIB file with --tsplib),\n"
    "solves it and prints a table: cost, a certified lower bound, the gap between\n"
    "them and each UAV's route. --json prints the whole solution (with each leg)\n"
    "instead; --out FILE writes that JSON to FILE.\n"
    "\n"
    "Problem: {\"uavs\": [{\"id\", \"x\", \"y\", \"heading\"?, \"turn_radius\"?,\n"
    "          \"fixed_cost\"?, \"home\"?: {\"x\", \"y\", \"heading\"?},\n"
    "          \"speed\"? (m/s, 1), \"max_length\"? (m: its range)}],\n"
    "          \"destinations\": [{\"id\", \"x\", \"y\", \"priority\"? (1)}],\n"
    "          \"terminals\"?: [{\"id\", \"x\", \"y\"}], \"max_uavs\"?,\n"
    "          \"objective\"?: \"total\" | \"makespan\"}\n"
    "         (metres, radians; turn_radius 0: straight legs)\n"
    "\n"
    "best minimises the objective (total: the sum of route lengths; makespan:\n"
    "the time the last UAV is home), keeps every route within its UAV's\n"
    "max_length and lists what fits nowhere as unassigned (the most priority\n"
    "served first). The chapter's algorithms minimise the total, without ranges.\n"
    "\n"
    "Algorithms:\n"
    "  best           (default) the best routes known: Lin-Kernighan-style search,\n"
    "                 ruin and recreate, heading DP, from the chapter's routes and\n"
    "                 never worse; runs --time-limit seconds (default 1)\n"
    "  double-tree    one UAV, tour within 2x optimal\n"
    "  christofides   one UAV, tour within 1.5x optimal\n"
    "  alternating    one Dubins UAV (RAP(1)), the alternating algorithm\n"
    "  mva            m Dubins UAVs returning home (RAP(m)), algorithm MVA\n"
    "  ct             at most max_uavs UAVs, each returning home, algorithm CT\n"
    "  cf             each UAV from its start to its own terminal, algorithm CF\n"
    "  sdtsp          one depot, fixed cost per UAV used, Rao's transformation\n"
    "\n"
    "best is the same run for the same --seed and --iterations; a time limit\n"
    "can only end that run earlier (--time-limit 0 --iterations N: N iterations\n"
    "whatever the machine's speed).\n"

    "A problem in latitude and longitude: \"frame\": \"wgs84\" and \"origin\"?: {\"lat\",\n"
    "\"lon\"} at the top, every position {\"lat\", \"lon\"} (degrees) and every heading in\n"
    "degrees clockwise from north (docs/maps.md); the answer comes back so.\n"
    "--format geojson prints the routes as a GeoJSON FeatureCollection (sampled\n"
    "along their arcs), plan a QGroundControl plan (--uav ID, or --out-dir DIR for\n"
    "all), svg a picture; --origin LAT,LON places a planar problem on the Earth.\n"
    "\n"
    "--tsplib FILE reads a TSPLIB EUC_2D instance as one UAV at the first city\n"
    "(r = 0) and adds its TSPLIB length (rounded edges). Bad input prints\n"
    "'error: FIELD: reason' and exits with status 2.";

using Solver = std::function<Solution(const Problem&)>;

const std::map<std::string, Solver>& algorithms() {
  static const std::map<std::string, Solver> table = {
      {"double-tree", solve_double_tree},
      {"christofides", solve_christofides},
      {"alternating", solve_alternating},
      {"mva", solve_mva},
      {"ct", solve_ct},
      {"cf", solve_cf},
      {"sdtsp", solve_sdtsp},
      {"best", [](const Problem& p) { return solve_best(p); }}};
  return table;
}

CLI::Validator known_algorithm() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        if (algorithms().count(name)) return "";
        std::string known;
        for (const auto& [n, solver] : algorithms())
          known += (known.empty() ? "" : ", ") + n;
        return "unknown algorithm '" + name + "' (one of: " + known + ")";
      },
      "", "algorithm");
}

struct Options {
  std::string algorithm = "best";
  bool algorithm_given = false;
  BestOptions best;
  std::uint64_t iterations = 0;  // 0: no count (the time limit ends best)
  std::string in;
  std::string tsplib;
  std::string out;
  bool json = false;
  std::string format = "table";
  MapOutput map;
};

protocol::FramedProblem read_problem(const Options& o) {
  if (!o.tsplib.empty()) {
    return {problem_from_tsplib(read_text_file(o.tsplib, "--tsplib")), protocol::Frame{}};
  }
  if (o.in.empty() && stdin_is_terminal()) {
    std::fprintf(stderr,
                 "uavroute solve: algorithm %s%s\n"
                 "reading the problem as JSON from the terminal; end it with Ctrl-D (its shape:\n"
                 "'uavroute solve --help'; -i FILE reads a file)\n",
                 o.algorithm.c_str(),
                 o.algorithm_given ? "" : " (the default; -a NAME picks another)");
  }
  const std::string text = o.in.empty() ? read_stdin() : read_text_file(o.in, "--in");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(o.in.empty() ? "problem" : "--in", "empty (expected a JSON problem)");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError("problem", std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number too large for a double (1e999): not a finite number.
    throw InputError("problem", std::string("bad number: ") + e.what());
  }
  return protocol::framed_problem_from_json(j);
}

void print_table(const Problem& problem, const nlohmann::json& out) {
  print_routes_table("algorithm " + out.at("algorithm").get<std::string>(), out);
  std::set<std::string> flying;
  for (const auto& r : out.at("routes"))
    flying.insert(r.at("uav").get<std::string>());
  std::string idle;
  for (const Uav& u : problem.uavs) {
    if (!flying.count(u.id)) idle += (idle.empty() ? "" : ", ") + u.id;
  }
  if (!idle.empty()) std::printf("idle: %s\n", idle.c_str());
  if (out.contains("tsplib_length")) {
    std::printf("TSPLIB length: %lld\n", out.at("tsplib_length").get<long long>());
  }
}

int run(const Options& o) {
  const protocol::FramedProblem framed = read_problem(o);
  const Problem& problem = framed.problem;
  BestOptions best = o.best;
  if (o.iterations > 0) best.iterations = o.iterations;
  if (best.time_limit == 0.0 && o.iterations == 0) {
    throw InputError("--time-limit", "0 needs --iterations (best would never stop)");
  }
  const Solution solution =
      o.algorithm == "best" ? solve_best(problem, best) : algorithms().at(o.algorithm)(problem);
  if (o.format == "geojson" || o.format == "plan" || o.format == "svg") {
    MapOutput m = o.map;
    m.format = o.format;
    m.out = o.out;
    return write_map(protocol::map_from_solution(problem, solution, framed.frame, o.algorithm), m);
  }
  nlohmann::json out = protocol::solution_to_json(problem, solution, framed.frame);
  if (!o.tsplib.empty()) out["tsplib_length"] = tsplib_length(problem, solution);
  if (!o.out.empty()) write_text_file(o.out, "--out", out.dump(2) + "\n");
  if ((o.json || o.format == "json") && o.out.empty()) {
    const std::string dumped = out.dump(2) + "\n";
    std::fwrite(dumped.data(), 1, dumped.size(), stdout);
  } else if (!o.json && o.format != "json") {
    print_table(problem, out);
  }
  return kOk;
}

}  // namespace

void add_solve_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("solve", kDescription);
  cmd->add_option("-a,--algorithm", o->algorithm, "the algorithm (default: best)")
      ->check(known_algorithm())
      ->type_name("NAME")
      ->each([o](const std::string&) { o->algorithm_given = true; });
  CLI::Option* in =
      cmd->add_option("-i,--in", o->in, "read the problem (JSON) from FILE")->type_name("FILE");
  cmd->add_option("--tsplib", o->tsplib, "read a TSPLIB EUC_2D instance from FILE")
      ->type_name("FILE")
      ->excludes(in);
  cmd->add_option("-o,--out", o->out,
                  "write the solution as JSON to FILE (stdout keeps the table unless --json)")
      ->type_name("FILE");
  cmd->add_flag("--json", o->json, "print the solution as JSON instead of the table");
  cmd->add_option("--time-limit", o->best.time_limit,
                  "best: seconds to search, its bound included (0: only --iterations)")
      ->check(number_in(0.0, 86400.0))
      ->type_name("SECONDS")
      ->capture_default_str();
  cmd->add_option("--seed", o->best.seed, "best: the random seed")
      ->check(whole_number(0, 1'000'000'000'000))
      ->capture_default_str();
  cmd->add_option("--iterations", o->iterations, "best: stop after N iterations")
      ->check(whole_number(1, 1'000'000'000'000))
      ->type_name("N");
  cmd->add_option("--format", o->format, "table, json, geojson, plan or svg")
      ->check(CLI::IsMember({"table", "json", "geojson", "plan", "svg"}))
      ->capture_default_str();
  add_map_output_options(cmd, o->map);
  on_run(cmd, ctx, [o] { return run(*o); });
}

}  // namespace uavroute::cli
