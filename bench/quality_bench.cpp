// `uavroute-bench quality`: route quality of `best` against known optima,
// the certified bounds, the chapter's algorithms, and of the live plan
// against `best` from scratch. The tables are bench/route_quality.hpp's.
#include <memory>
#include <string>

#include "bench/bench_support.hpp"
#include "bench/route_quality.hpp"

namespace uavroute::bench {

namespace {

constexpr const char* kDescription =
    "route quality: best against optima, bounds and the chapter's algorithms\n"
    "\n"
    "One table per case, in Markdown, best run as `solve --time-limit S` runs it:\n"
    "  tsplib  TSPLIB instances in DIR (optima from DIR/README.md), one UAV at the\n"
    "          first city, r = 0: best after S seconds (median of R seeds, their\n"
    "          spread) and after --long seconds, in TSPLIB lengths; the certified\n"
    "          lower bound against the best tour found;\n"
    "  fleet   random uniform fleets (5 bases / 100 destinations, 10 UAVs at one\n"
    "          base / 200, 20 bases / 1,000, 50 / 5,000): best against MVA, the\n"
    "          forest weight and the certified bound, with time and peak memory;\n"
    "  dubins  spacing about 1, 2 and 4 r, 200 destinations: best against the\n"
    "          alternating algorithm (one UAV) and MVA (four UAVs);\n"
    "  live    a live mission after 2,000 changes and its idle improvement,\n"
    "          against best from scratch.";

struct Options {
  QualityOptions quality;
  std::string only;
};

int run(const Options& o) {
  if (o.only.empty() || o.only == "tsplib") tsplib_quality_table(o.quality);
  if (o.only.empty() || o.only == "fleet") fleet_quality_table(o.quality);
  if (o.only.empty() || o.only == "dubins") dubins_quality_table(o.quality);
  if (o.only.empty() || o.only == "live") live_quality_table();
  return cli::kOk;
}

}  // namespace

void add_quality_bench(CLI::App& app, cli::Context& ctx) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("quality", kDescription);
  cmd->add_option("--tsplib", o->quality.tsplib, "the TSPLIB directory (with README.md's optima)")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_option("--max-cities", o->quality.max_cities, "skip larger TSPLIB instances")
      ->check(cli::whole_number(1, 1'000'000))
      ->capture_default_str();
  cmd->add_option("--time-limit", o->quality.seconds, "best's time limit, seconds")
      ->check(cli::number_in(0.001, 3600.0))
      ->capture_default_str();
  cmd->add_option("--long", o->quality.long_seconds, "a longer run, seconds (0: none)")
      ->check(cli::number_in(0.0, 3600.0))
      ->capture_default_str();
  cmd->add_option("--repeat", o->quality.repeat, "runs (seeds 1 .. R) at --time-limit")
      ->check(cli::whole_number(1, 100))
      ->capture_default_str();
  cmd->add_option("--export", o->quality.export_dir,
                  "write the fleet instances to DIR as text, for other solvers")
      ->type_name("DIR")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--only", o->only, "one table: tsplib, fleet, dubins or live")
      ->check(CLI::IsMember({"tsplib", "fleet", "dubins", "live"}));
  cli::on_run(cmd, ctx, [o] { return run(*o); });
}

}  // namespace uavroute::bench
