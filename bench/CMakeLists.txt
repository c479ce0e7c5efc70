# Google Benchmark targets. Benchmarks measure; tests never time anything.
add_executable(dubins_bench dubins_bench.cpp)
target_link_libraries(dubins_bench PRIVATE uavroute_core benchmark::benchmark uavroute_warnings)
