# Test oracles: independent, slow, plain implementations used only here.
add_library(uavroute_oracles STATIC
  oracle/dubins_geometric.cpp
  oracle/exact.cpp
  oracle/fleet_exact.cpp
  oracle/fleet_objective.cpp
  oracle/fleet.cpp
)
target_link_libraries(uavroute_oracles PUBLIC uavroute_source_root)
target_link_libraries(uavroute_oracles PUBLIC uavroute_core PRIVATE uavroute_warnings)

add_executable(uavroute_tests
  test_main.cpp
  core/dubins_test.cpp
  core/mst_test.cpp
  core/cf_local_certificate_test.cpp
  core/cf_local_index_test.cpp
  core/cf_local_splits_test.cpp
  core/fixtures.cpp
  core/tour_test.cpp
  core/perfect_matching_test.cpp
  core/problem_test.cpp
  core/route_build_test.cpp
  core/headings_test.cpp
  core/tsp_test.cpp
  core/rap_test.cpp
  core/gmtsp_test.cpp
  core/mdmtsp_test.cpp
  core/sdtsp_test.cpp
  core/best_test.cpp
  core/matroid_intersection_test.cpp
  core/common_basis_test.cpp
  core/constrained_forest_test.cpp
  core/degree_constrained_mst_test.cpp
  core/local_search_test.cpp
  core/tour_search_test.cpp
  core/bounds_test.cpp
  core/fleet_search_test.cpp
  core/ruin_recreate_test.cpp
  core/optimiser_test.cpp
  core/best_search_test.cpp
  core/fleet_objective_test.cpp
  core/dubins_moves_test.cpp
  core/geo_frame_test.cpp
  core/leg_geometry_test.cpp
  incremental/forest_test.cpp
  incremental/landing_fleet_test.cpp
  incremental/landing_test.cpp
  incremental/landing_local_test.cpp
  incremental/landing_stream_test.cpp
  incremental/mission_cap_test.cpp
  incremental/ct_cap_test.cpp
  incremental/mission_test.cpp
  incremental/mission_replace_test.cpp
  incremental/mission_fleet_test.cpp
  incremental/plan_test.cpp
  incremental/plan_priority_test.cpp
  server/service_test.cpp
  server/protocol_examples_test.cpp
  server/fleet_protocol_test.cpp
  server/routes_text_test.cpp
  server/cap_mission_test.cpp
  server/fleet_mission_test.cpp
  server/hardening_test.cpp
  server/store_test.cpp
  server/store_contract.cpp
  server/metrics_test.cpp
  server/net_units_test.cpp
  server/formats_test.cpp
  server/geo_mission_test.cpp
  server/mission_map_test.cpp
  server/version_log_test.cpp
)
target_link_libraries(uavroute_tests PRIVATE uavroute_core uavroute_incremental uavroute_server
  uavroute_net uavroute_oracles uavroute_source_root PkgConfig::GeographicLib
  Catch2::Catch2
  uavroute_warnings)
# The absolute paths the tests need are defined only for the files that use
# them, so that every other file compiles to the same command in every clone
# of the tree (and ccache shares it between clones). A new file that uses
# one of them is added to its list here.
set_source_files_properties(core/bounds_test.cpp core/dubins_test.cpp core/fixtures.cpp
  server/formats_test.cpp PROPERTIES COMPILE_DEFINITIONS
  UAVROUTE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
set_source_files_properties(server/protocol_examples_test.cpp PROPERTIES COMPILE_DEFINITIONS
  UAVROUTE_DOCS="${PROJECT_SOURCE_DIR}/docs")
catch_discover_tests(uavroute_tests)

# A self-signed certificate for the Python client's TLS test.
add_executable(make_test_certificate tools/make_test_certificate.cpp server/test_certificate.cpp)
target_link_libraries(make_test_certificate PRIVATE uavroute_source_root)
target_link_libraries(make_test_certificate PRIVATE OpenSSL::Crypto uavroute_warnings)

# Regenerates tests/data/dubins_reference.tsv from the geometric oracle.
add_executable(make_dubins_reference tools/make_dubins_reference.cpp)
target_link_libraries(make_dubins_reference PRIVATE uavroute_oracles uavroute_warnings)

# The CLI's own behaviour, run as a user runs it.
add_test(NAME cli.dubins COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:uavroute> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/dubins_cli_test.cmake)
add_test(NAME cli.solve COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:uavroute> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
  -DWORK=${CMAKE_CURRENT_BINARY_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/solve_cli_test.cmake)

# End-to-end tests: a real uavrouted process, the C++ client, raw sockets.
add_executable(uavroute_e2e_tests test_main.cpp server/e2e_test.cpp server/e2e_store_test.cpp
  server/e2e_cap_test.cpp
  server/limits_e2e_test.cpp server/auth_e2e_test.cpp
  server/server_process.cpp server/test_certificate.cpp)
target_link_libraries(uavroute_e2e_tests PRIVATE uavroute_client uavroute_source_root SQLiteCpp OpenSSL::Crypto
  Catch2::Catch2
  uavroute_warnings)
set_source_files_properties(server/e2e_test.cpp server/e2e_store_test.cpp server/e2e_cap_test.cpp
  server/server_process.cpp
  PROPERTIES COMPILE_DEFINITIONS
  "UAVROUTED_BIN=\"$<TARGET_FILE:uavrouted>\";UAVROUTE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
add_dependencies(uavroute_e2e_tests uavrouted)
catch_discover_tests(uavroute_e2e_tests TEST_PREFIX "e2e/")
if(TARGET uavroute-bench)
  add_test(NAME cli.help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/help_cli_test.sh
    $<TARGET_FILE:uavroute> $<TARGET_FILE:uavroute-bench> ${PROJECT_SOURCE_DIR}/docs/protocol.md)
endif()
add_test(NAME cli.online COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/online_cli_test.sh
  $<TARGET_FILE:uavrouted> $<TARGET_FILE:uavroute> ${PROJECT_SOURCE_DIR}/scenarios/demo.jsonl)
add_test(NAME cli.import COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/import_cli_test.sh
  $<TARGET_FILE:uavroute> ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.map_http COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/map_http_test.sh
  $<TARGET_FILE:uavrouted>)
add_test(NAME cli.fleet COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fleet_cli_test.sh
  $<TARGET_FILE:uavrouted> $<TARGET_FILE:uavroute>)
add_test(NAME cli.cap COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cap_cli_test.sh
  $<TARGET_FILE:uavrouted> $<TARGET_FILE:uavroute>)
add_test(NAME cli.geo_demo COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/geo_demo_test.sh
  $<TARGET_FILE:uavrouted> $<TARGET_FILE:uavroute> ${PROJECT_SOURCE_DIR}/scenarios/zurich.jsonl)
add_test(NAME cli.landing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/landing_cli_test.sh
  $<TARGET_FILE:uavrouted> $<TARGET_FILE:uavroute> ${PROJECT_SOURCE_DIR}/scenarios/landing.jsonl)
add_test(NAME cli.auth COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/auth_cli_test.sh
  $<TARGET_FILE:uavrouted> $<TARGET_FILE:uavroute> $<TARGET_FILE:make_test_certificate>)
find_program(UAVROUTE_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT UAVROUTE_PYTHON)
  find_program(UAVROUTE_PYTHON python3 REQUIRED)
endif()
add_test(NAME cli.python_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/python_install_test.sh
  $<TARGET_FILE:uavrouted> ${UAVROUTE_PYTHON} ${PROJECT_SOURCE_DIR}/clients/python
  ${PROJECT_SOURCE_DIR}/README.md)
add_test(NAME python.scenarios COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/scenarios_test.sh
  ${UAVROUTE_PYTHON} ${PROJECT_SOURCE_DIR})
add_test(NAME python.client COMMAND ${UAVROUTE_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/server/python_client_test.py $<TARGET_FILE:uavrouted>
  ${PROJECT_SOURCE_DIR}/clients/python $<TARGET_FILE:make_test_certificate>)

add_test(NAME schema.problem COMMAND ${UAVROUTE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema/schema_test.py
  ${PROJECT_SOURCE_DIR} $<TARGET_FILE:uavroute>)

add_subdirectory(layers)

# The live map in headless Chromium (tests/browser/run.sh installs its driver).
add_test(NAME browser.map COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh
  $<TARGET_FILE:uavrouted> ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(browser.map PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)

if(UAVROUTE_FUZZ)
  add_subdirectory(fuzz)
endif()

# The PostgreSQL store and several servers on one database: a real
# PostgreSQL started for the run in a temporary directory (the `pg` fixture).
add_executable(uavroute_pg_tests test_main.cpp server/pg_store_test.cpp server/pg_lease_test.cpp
  server/pg_failover_test.cpp server/store_contract.cpp server/pg_cluster.cpp)
target_include_directories(uavroute_pg_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(uavroute_pg_tests PRIVATE uavroute_server uavroute_client
  PkgConfig::libpqxx Catch2::Catch2 uavroute_warnings)
set_source_files_properties(server/pg_cluster.cpp server/pg_failover_test.cpp
  PROPERTIES COMPILE_DEFINITIONS
  "UAVROUTED_BIN=\"$<TARGET_FILE:uavrouted>\";UAVROUTE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
add_dependencies(uavroute_pg_tests uavrouted)
set(UAVROUTE_PG_STATE ${CMAKE_CURRENT_BINARY_DIR}/pg-cluster.state)
add_test(NAME pg.start COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/server/pg_fixture.sh start
  ${UAVROUTE_PG_STATE})
add_test(NAME pg.stop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/server/pg_fixture.sh stop
  ${UAVROUTE_PG_STATE})
set_tests_properties(pg.start PROPERTIES FIXTURES_SETUP pg)
set_tests_properties(pg.stop PROPERTIES FIXTURES_CLEANUP pg)
catch_discover_tests(uavroute_pg_tests TEST_PREFIX "pg/" PROPERTIES FIXTURES_REQUIRED pg
  ENVIRONMENT "UAVROUTE_TEST_PG_STATE=${UAVROUTE_PG_STATE}")
add_test(NAME pg.python_failover COMMAND ${UAVROUTE_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/server/python_failover_test.py $<TARGET_FILE:uavrouted>
  ${PROJECT_SOURCE_DIR}/clients/python)
set_tests_properties(pg.python_failover PROPERTIES FIXTURES_REQUIRED pg
  ENVIRONMENT "UAVROUTE_TEST_PG_STATE=${UAVROUTE_PG_STATE}")
add_test(NAME pg.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/pg_cli_test.sh
  $<TARGET_FILE:uavrouted> $<TARGET_FILE:uavroute> ${UAVROUTE_PG_STATE})
set_tests_properties(pg.cli PROPERTIES FIXTURES_REQUIRED pg)
