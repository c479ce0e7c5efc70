# Google Benchmark targets. Benchmarks measure; tests never time anything.
add_executable(dubins_bench dubins_bench.cpp)
target_link_libraries(dubins_bench PRIVATE uavroute_core benchmark::benchmark uavroute_warnings)

# uavroute-bench: the benchmarks of docs/benchmarks.md as commands.
add_executable(uavroute-bench
  uavroute_bench.cpp
  incremental_bench.cpp
  server_bench.cpp
  quality_bench.cpp
  restart_bench.cpp
  route_quality.cpp
  route_quality_fleet.cpp
)
target_link_libraries(uavroute-bench PRIVATE uavroute_cli_support uavroute_core
  uavroute_incremental uavroute_server uavroute_warnings)

# The constrained forest of algorithm CF at mission scale (docs/benchmarks.md).
add_executable(cf_bench cf_bench.cpp)
target_link_libraries(cf_bench PRIVATE uavroute_core uavroute_warnings)
