// uavroute: the command-line tool. Every command line is parsed by CLI11;
// global options (--server) go before or after the command.
#include <cstdio>
#include <string>

#include "clients/cli/commands.hpp"

namespace {

using namespace uavroute::cli;

constexpr const char* kFooter =
    "Run 'uavroute COMMAND --help' for a command's arguments and options.\n"
    "Exit status: 0 done, 1 some work failed (a bad line, a refused request, a failed\n"
    "verification, no server), 2 bad usage or input ('error: FIELD: reason').\n"
    "Benchmarks are in a program of their own: uavroute-bench --help.";

}  // namespace

int main(int argc, char** argv) {
  Context ctx;
  CLI::App app{"Plans and re-plans routes for UAVs with bounded turning radii.", "uavroute"};
  // Options of a command that it does not know go to its parents: this is
  // what lets --server come after the command.
  app.fallthrough();
  use_summary_formatter(app);
  app.set_version_flag("-V,--version", std::string("uavroute ") + UAVROUTE_VERSION);
  app.add_option("--server", ctx.server,
                 "the uavrouted to talk to (online commands), or a list A:P,B:P of servers "
                 "sharing a store; before or after the command")
      ->envname("UAVROUTE_SERVER")
      ->check(host_port())
      ->type_name("HOST:PORT")
      ->capture_default_str();
  app.add_option("--token-file", ctx.token_file,
                 "present the token in FILE to the server (session.auth); without it, the "
                 "token in $UAVROUTE_TOKEN if set")
      ->type_name("FILE");
  app.add_flag("--tls", ctx.tls, "speak TLS, checking the server's certificate");
  app.add_option("--tls-ca", ctx.tls_ca,
                 "with TLS, trust the certificates in FILE (implies --tls); else the system's")
      ->envname("UAVROUTE_TLS_CA")
      ->type_name("FILE");
  add_dubins_command(app, ctx);
  add_solve_command(app, ctx);
  add_map_commands(app, ctx);
  name_command_groups(app, "Offline commands");
  add_mission_commands(app, ctx);
  add_change_commands(app, ctx);
  add_query_commands(app, ctx);
  add_improve_command(app, ctx);
  add_watch_command(app, ctx);
  add_replay_command(app, ctx);
  add_export_command(app, ctx);
  name_command_groups(app, "Commands against a running uavrouted (--server)");
  // Set last: subcommands inherit the footer of their parent when created.
  app.footer(kFooter);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return report_parse_error(app, e);
  }
  if (app.get_subcommands().empty()) return report_no_command(app);
  return ctx.status;
}
