# The uavroute command-line tool: offline commands (dubins, solve, bench).
add_executable(uavroute
  main.cpp
  dubins_command.cpp
)
target_link_libraries(uavroute PRIVATE uavroute_core uavroute_warnings)
target_compile_definitions(uavroute PRIVATE UAVROUTE_VERSION="${PROJECT_VERSION}")
