// uavroute: the command-line tool. Dispatches to one command per verb.
#include <cstdio>
#include <string_view>
#include <vector>

#include "clients/cli/commands.hpp"

namespace {

constexpr const char* kUsage =
    "usage: uavroute [--help] [--version] COMMAND [ARGS]\n"
    "\n"
    "Plans routes for UAVs with bounded turning radii.\n"
    "\n"
    "commands:\n"
    "  dubins     shortest Dubins paths: lines 'x0 y0 th0 x1 y1 th1 r' on stdin,\n"
    "             'LENGTH WORD' on stdout\n"
    "  solve      run one of the chapter's algorithms on a problem file\n"
    "  bench      benchmarks: 'bench incremental', 'bench server'\n"
    "  mission, add, remove, uav, routes, watch, verify, replay:\n"
    "             talk to a running uavrouted ('uavroute routes --help')\n"
    "\n"
    "Run 'uavroute COMMAND --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string_view cmd = args.front();
  const uavroute::cli::Args rest(args.data() + 1, args.size() - 1);
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (cmd == "--version" || cmd == "-V") {
    std::printf("uavroute %s\n", UAVROUTE_VERSION);
    return 0;
  }
  if (cmd == "dubins") return uavroute::cli::dubins_command(rest);
  if (cmd == "solve") return uavroute::cli::solve_command(rest);
  if (cmd == "bench") return uavroute::cli::bench_command(rest);
  for (const char* online :
       {"mission", "add", "remove", "uav", "routes", "watch", "verify", "replay"}) {
    if (cmd == online) return uavroute::cli::online_command(cmd, rest);
  }
  std::fprintf(stderr, "uavroute: unknown command '%.*s'\n\n%s", static_cast<int>(cmd.size()),
               cmd.data(), kUsage);
  return 2;
}
