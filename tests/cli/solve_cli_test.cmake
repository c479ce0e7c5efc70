cmake_policy(SET CMP0007 NEW)
# `uavroute solve` as a user runs it: every algorithm on a small problem,
# TSPLIB input, the table and the JSON views, the default algorithm, and bad
# input named with exit status 2.
function(solve algorithm input)
  execute_process(COMMAND ${CLI} solve --algorithm ${algorithm} --in ${DATA}/${input} --json
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${algorithm}: exit ${rc}: ${err}")
  endif()
  string(JSON cost GET "${out}" cost)
  string(JSON lb GET "${out}" lower_bound)
  string(JSON name GET "${out}" algorithm)
  if(NOT name STREQUAL algorithm)
    message(FATAL_ERROR "${algorithm}: algorithm field '${name}'")
  endif()
  if(lb GREATER cost)
    message(FATAL_ERROR "${algorithm}: lower bound ${lb} above cost ${cost}")
  endif()
  string(JSON nroutes LENGTH "${out}" routes)
  if(nroutes LESS 1)
    message(FATAL_ERROR "${algorithm}: no routes")
  endif()
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

foreach(a mva ct cf sdtsp)
  solve(${a} problem_small.json)
endforeach()
foreach(a double-tree christofides alternating mva)
  solve(${a} problem_one_uav.json)
endforeach()
# ct with max_uavs = 1 flies one UAV.
solve(ct problem_small.json)
string(JSON n LENGTH "${last_out}" routes)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "ct: ${n} routes with max_uavs 1")
endif()
# cf ends every route at a terminal.
solve(cf problem_small.json)
string(JSON end0 GET "${last_out}" routes 0 end)
if(NOT end0 MATCHES "^t[12]$")
  message(FATAL_ERROR "cf: route ends at '${end0}'")
endif()

# TSPLIB: eil51's optimum is 426; Christofides is within 1.5x.
execute_process(COMMAND ${CLI} solve --algorithm christofides --tsplib ${DATA}/eil51.tsp --json
  OUTPUT_VARIABLE out RESULT_VARIABLE rc)
string(JSON tl GET "${out}" tsplib_length)
if(NOT rc EQUAL 0 OR tl LESS 426 OR tl GREATER 639)
  message(FATAL_ERROR "eil51: rc=${rc} tsplib_length=${tl}")
endif()

# Bad input: each names its field and exits 2.
function(expect_error json want)
  file(WRITE ${WORK}/bad.json "${json}")
  execute_process(COMMAND ${CLI} solve -a mva -i ${WORK}/bad.json
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  string(FIND "${err}" "${want}" pos)
  if(NOT rc EQUAL 2 OR pos EQUAL -1)
    message(FATAL_ERROR "input ${json}: rc=${rc}, stderr '${err}', wanted '${want}'")
  endif()
endfunction()
expect_error("{\"uavs\":[{\"id\":\"u\",\"y\":0}]}" "uavs[0].x: missing")
expect_error("{\"uavs\":[{\"id\":\"u\",\"x\":\"0\",\"y\":0}]}" "uavs[0].x: expected a number")
expect_error("{\"uavs\":[{\"id\":\"u\",\"x\":0,\"y\":0,\"turn_radus\":5}]}" "uavs[0].turn_radus: unknown field")
expect_error("{\"uavs\":[{\"id\":\"u\",\"x\":0,\"y\":0}],\"destinations\":[{\"id\":\"u\",\"x\":1,\"y\":1}]}" "destinations[0].id: 'u' is already used by uavs[0]")
expect_error("{\"uavs\":[{\"id\":\"u\",\"x\":0,\"y\":0,\"turn_radius\":-3}]}" "uavs[0].turn_radius")
expect_error("{\"uavs\":[{\"id\":\"u\",\"x\":1e999,\"y\":0}]}" "bad number")
expect_error("{\"uavs\": [" "not valid JSON")
expect_error("{\"uavs\":[]}" "at least one UAV")
execute_process(COMMAND ${CLI} solve --algorithm cf --in ${DATA}/problem_one_uav.json
  ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 2 OR NOT err MATCHES "terminals")
  message(FATAL_ERROR "cf without terminals: rc=${rc} '${err}'")
endif()
execute_process(COMMAND ${CLI} solve --algorithm nope ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 2 OR NOT err MATCHES "error: --algorithm: unknown algorithm 'nope'")
  message(FATAL_ERROR "unknown algorithm: rc=${rc} '${err}'")
endif()
expect_error("" "--in: empty")

# Without -a the algorithm is best. Its runs below compare their costs, so
# they search a fixed number of iterations (the same routes in every run;
# a time limit alone could end two runs at different points).
set(fixed --time-limit 0 --iterations 300)
execute_process(COMMAND ${CLI} solve -i ${DATA}/problem_small.json --json ${fixed}
  OUTPUT_VARIABLE out RESULT_VARIABLE rc)
string(JSON name GET "${out}" algorithm)
if(NOT rc EQUAL 0 OR NOT name STREQUAL "best")
  message(FATAL_ERROR "default algorithm: rc=${rc} '${name}'")
endif()
set(best_json "${out}")

# The table (the default view) shows what the JSON holds: the summary with
# the cost's whole metres, one row per route with its UAV, its stops, length and time,
# and the UAVs that stay idle.
execute_process(COMMAND ${CLI} solve -i ${DATA}/problem_small.json ${fixed}
  OUTPUT_VARIABLE table RESULT_VARIABLE rc)
string(JSON cost GET "${best_json}" cost)
string(REGEX MATCH "^[0-9]+" whole "${cost}")
if(NOT rc EQUAL 0 OR NOT table MATCHES "^algorithm best  cost ${whole}\\.[0-9] m  lower bound [0-9]+\\.[0-9] m  gap [0-9]+\\.[0-9]%\n")
  message(FATAL_ERROR "table summary: rc=${rc}\n${table}")
endif()
string(JSON nroutes LENGTH "${best_json}" routes)
math(EXPR last "${nroutes} - 1")
foreach(i RANGE ${last})
  string(JSON uav GET "${best_json}" routes ${i} uav)
  string(JSON stops LENGTH "${best_json}" routes ${i} sequence)
  string(JSON first GET "${best_json}" routes ${i} sequence 0)
  # length (m), then time (s): the length over the UAV's speed (1 m/s here).
  if(NOT table MATCHES "\n${uav} +${stops} +([0-9]+\\.[0-9]) +([0-9]+\\.[0-9])  ${first}[ \n]"
     OR NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_2)
    message(FATAL_ERROR "table lacks the row of ${uav} (${stops} stops from ${first}):\n${table}")
  endif()
endforeach()
if(nroutes EQUAL 1 AND NOT table MATCHES "\nidle: u2\n")
  message(FATAL_ERROR "table does not name the idle UAV:\n${table}")
endif()
# cf ends each route at a terminal: the table gets an end column.
execute_process(COMMAND ${CLI} solve -a cf -i ${DATA}/problem_small.json OUTPUT_VARIABLE table)
if(NOT table MATCHES "time \\(s\\)  end " OR NOT table MATCHES " t[12] ")
  message(FATAL_ERROR "cf table without ends:\n${table}")
endif()

# best's budget: a time limit of 0 needs an iteration count; bad values named.
foreach(args "--time-limit;0" "--time-limit;-1" "--time-limit;nan" "--iterations;0")
  execute_process(COMMAND ${CLI} solve -i ${DATA}/problem_small.json ${args}
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  list(GET args 0 option)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${option}")
    message(FATAL_ERROR "${args}: rc=${rc} '${err}'")
  endif()
endforeach()

# -o writes the JSON to a file and keeps the table on stdout.
execute_process(COMMAND ${CLI} solve -i ${DATA}/problem_small.json -o ${WORK}/solution.json ${fixed}
  OUTPUT_VARIABLE table RESULT_VARIABLE rc)
file(READ ${WORK}/solution.json written)
string(JSON written_cost GET "${written}" cost)
if(NOT rc EQUAL 0 OR NOT written_cost STREQUAL cost OR NOT table MATCHES "^algorithm best")
  message(FATAL_ERROR "-o: rc=${rc}, cost ${written_cost} vs ${cost}, stdout '${table}'")
endif()

# On a terminal, solve says which algorithm it runs and what it waits for.
find_program(SCRIPT script)
if(SCRIPT)
  execute_process(COMMAND ${SCRIPT} -qec "${CLI} solve" /dev/null
    INPUT_FILE /dev/null OUTPUT_VARIABLE shown RESULT_VARIABLE rc TIMEOUT 20)
  if(NOT shown MATCHES "algorithm best \\(the default" OR NOT shown MATCHES "Ctrl-D")
    message(FATAL_ERROR "no note on a terminal: rc=${rc} '${shown}'")
  endif()
endif()
