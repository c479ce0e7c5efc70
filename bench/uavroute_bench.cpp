// uavroute-bench: the benchmarks of docs/benchmarks.md, one command each.
// (Dubins paths have their own Google Benchmark program, dubins_bench.)
#include "bench/bench_support.hpp"

int main(int argc, char** argv) {
  uavroute::cli::Context ctx;
  CLI::App app{
      "The benchmarks of docs/benchmarks.md: each measures uavroute against a\n"
      "baseline in the same run and prints the figures the page quotes.",
      "uavroute-bench"};
  uavroute::cli::use_summary_formatter(app);
  uavroute::bench::add_incremental_bench(app, ctx);
  uavroute::bench::add_server_bench(app, ctx);
  uavroute::bench::add_quality_bench(app, ctx);
  uavroute::bench::add_restart_bench(app, ctx);
  uavroute::bench::add_live_bench(app, ctx);
  uavroute::bench::add_projection_bench(app, ctx);
  uavroute::cli::name_command_groups(app, "Benchmarks");
  app.footer(
      "Run 'uavroute-bench BENCHMARK --help' for its options. Dubins paths:\n"
      "dubins_bench (Google Benchmark).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return uavroute::cli::report_parse_error(app, e);
  }
  if (app.get_subcommands().empty()) return uavroute::cli::report_no_command(app);
  return ctx.status;
}
