# libFuzzer harnesses (clang only; built when UAVROUTE_FUZZ is on, in the
# sanitizer build of scripts/test). Seeds: every request example of
# docs/protocol.md, one file each, the shipped problems and instances, and
# the shipped GeoJSON and plan files.
set(UAVROUTE_FUZZ_FLAGS -fsanitize=fuzzer)
add_executable(request_fuzzer request_fuzzer.cpp)
target_link_libraries(request_fuzzer PRIVATE uavroute_server uavroute_source_root uavroute_warnings)
add_executable(record_fuzzer record_fuzzer.cpp)
target_link_libraries(record_fuzzer PRIVATE uavroute_server uavroute_source_root uavroute_warnings)
add_executable(problem_fuzzer problem_fuzzer.cpp ${PROJECT_SOURCE_DIR}/clients/cli/tsplib.cpp)
target_link_libraries(problem_fuzzer PRIVATE uavroute_protocol uavroute_core uavroute_source_root uavroute_warnings)
# The map importers (uavroute import): GeoJSON Points and QGroundControl plans.
add_executable(geojson_fuzzer geojson_fuzzer.cpp)
target_link_libraries(geojson_fuzzer PRIVATE uavroute_protocol uavroute_core uavroute_source_root
  uavroute_warnings)
add_executable(plan_fuzzer plan_fuzzer.cpp)
target_link_libraries(plan_fuzzer PRIVATE uavroute_protocol uavroute_core uavroute_source_root
  uavroute_warnings)
foreach(t request_fuzzer record_fuzzer problem_fuzzer geojson_fuzzer plan_fuzzer)
  target_compile_options(${t} PRIVATE ${UAVROUTE_FUZZ_FLAGS})
  target_link_options(${t} PRIVATE ${UAVROUTE_FUZZ_FLAGS})
endforeach()
