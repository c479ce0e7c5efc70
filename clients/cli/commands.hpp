// The uavroute CLI's commands. Each takes the arguments after its name and
// returns the process exit status: 0 success, 1 some input failed, 2 usage.
#pragma once

#include <span>
#include <string_view>

namespace uavroute::cli {

using Args = std::span<const std::string_view>;

int dubins_command(Args args);
int solve_command(Args args);
int bench_command(Args args);
/// mission, add, remove, uav, routes, watch, verify, replay.
int online_command(std::string_view cmd, Args args);
const char* online_help();

}  // namespace uavroute::cli
