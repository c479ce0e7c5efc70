# Google Benchmark targets. Benchmarks measure; tests never time anything.
add_executable(dubins_bench dubins_bench.cpp)
target_link_libraries(dubins_bench PRIVATE uavroute_core benchmark::benchmark uavroute_source_root uavroute_warnings)

# uavroute-bench: the benchmarks of docs/benchmarks.md as commands.
add_executable(uavroute-bench
  uavroute_bench.cpp
  incremental_bench.cpp
  server_bench.cpp
  quality_bench.cpp
  restart_bench.cpp
  route_quality.cpp
  route_quality_fleet.cpp
  live_bench.cpp
  projection_bench.cpp
)
target_link_libraries(uavroute-bench PRIVATE uavroute_cli_support uavroute_core
  uavroute_incremental uavroute_server PkgConfig::GeographicLib uavroute_source_root
  uavroute_warnings)

# The constrained forest of algorithm CF at mission scale (docs/benchmarks.md).
add_executable(cf_bench cf_bench.cpp)
target_link_libraries(cf_bench PRIVATE uavroute_core uavroute_source_root uavroute_warnings)

# Several uavrouted on one PostgreSQL: failover and changes/s (docs/benchmarks.md).
add_executable(cluster_bench cluster_bench.cpp)
target_link_libraries(cluster_bench PRIVATE uavroute_client CLI11::CLI11 uavroute_source_root uavroute_warnings)
target_compile_definitions(cluster_bench PRIVATE UAVROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  UAVROUTED_BIN="$<TARGET_FILE:uavrouted>")
add_dependencies(cluster_bench uavrouted)

# Makespan, ranges and priorities against the exact fleet optimum of the
# test oracles (docs/benchmarks.md); built with the tests, which own them.
if(UAVROUTE_BUILD_TESTS)
  add_executable(fleet_objective_bench fleet_objective_bench.cpp)
  target_link_libraries(fleet_objective_bench PRIVATE uavroute_core uavroute_oracles
    uavroute_warnings)
endif()

# A live mission with landing sites: per change against a full CF (docs/benchmarks.md).
add_executable(landing_bench landing_bench.cpp)
target_link_libraries(landing_bench PRIVATE uavroute_incremental uavroute_core uavroute_source_root uavroute_warnings)
