// The uavroute CLI's commands. Each add_* function declares its commands on
// the root CLI11 app (options, positionals, --help text) and their actions;
// an action stores its exit status in the Context (see cli_support.hpp).
#pragma once

#include <CLI/CLI.hpp>

#include "clients/cli/cli_support.hpp"

namespace uavroute::cli {

// Offline.
void add_dubins_command(CLI::App& app, Context& ctx);
void add_solve_command(CLI::App& app, Context& ctx);
void add_map_commands(CLI::App& app, Context& ctx);  // render, import

// Against a running uavrouted.
void add_mission_commands(CLI::App& app, Context& ctx);  // mission create|list|delete
void add_change_commands(CLI::App& app, Context& ctx);   // add, remove, uav ...
void add_query_commands(CLI::App& app, Context& ctx);    // routes, verify, stats
void add_improve_command(CLI::App& app, Context& ctx);
void add_watch_command(CLI::App& app, Context& ctx);
void add_replay_command(CLI::App& app, Context& ctx);
void add_export_command(CLI::App& app, Context& ctx);  // export (mission.map)

}  // namespace uavroute::cli
