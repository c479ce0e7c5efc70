find_package(CLI11 REQUIRED)

# What the uavroute CLI and uavroute-bench share: TSPLIB problem files,
# route tables, command-line validators and error reporting.
add_library(uavroute_cli_support STATIC
  cli_support.cpp
  online_support.cpp
  route_table.cpp
  tsplib.cpp
  map_output.cpp
  svg_render.cpp
)
uavroute_layer(uavroute_cli_support clients)
target_link_libraries(uavroute_cli_support
  PUBLIC uavroute_core uavroute_client uavroute_protocol nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE uavroute_warnings)

# The uavroute command-line tool: offline commands (dubins, solve) and the
# commands against a running uavrouted.
add_executable(uavroute
  main.cpp
  dubins_command.cpp
  solve_command.cpp
  mission_commands.cpp
  change_commands.cpp
  query_commands.cpp
  watch_command.cpp
  replay_command.cpp
  map_commands.cpp
  export_command.cpp
)
target_link_libraries(uavroute PRIVATE uavroute_cli_support uavroute_core uavroute_warnings)
target_compile_definitions(uavroute PRIVATE UAVROUTE_VERSION="${PROJECT_VERSION}")
