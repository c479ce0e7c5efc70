# Layers the build enforces (docs/architecture.md): each probe is one file
# that includes one header, compiled with exactly what a library of a layer
# sees. Forbidden includes must fail with the header not found; the allowed
# ones must build, so a failure is the layer's doing and nothing else.
function(uavroute_layer_probe name library header expect)
  add_library(layer_probe_${name} OBJECT EXCLUDE_FROM_ALL probe.cpp)
  target_link_libraries(layer_probe_${name} PRIVATE ${library})
  target_compile_definitions(layer_probe_${name} PRIVATE "UAVROUTE_PROBE_HEADER=\"${header}\"")
  add_test(NAME "layers: ${library} ${expect} ${header}"
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_probe_${name})
  if(expect STREQUAL "cannot include")
    # Both compilers' words for a header not on the include path.
    set_tests_properties("layers: ${library} ${expect} ${header}" PROPERTIES
      PASS_REGULAR_EXPRESSION "No such file or directory|file not found")
  endif()
  set_tests_properties("layers: ${library} ${expect} ${header}" PROPERTIES
    RESOURCE_LOCK layer_probes)
endfunction()

uavroute_layer_probe(core_core uavroute_core core/geometry.hpp "can include")
uavroute_layer_probe(core_incremental uavroute_core incremental/forest.hpp "cannot include")
uavroute_layer_probe(core_server uavroute_core server/service.hpp "cannot include")
uavroute_layer_probe(incremental_core uavroute_incremental core/geometry.hpp "can include")
uavroute_layer_probe(incremental_protocol uavroute_incremental server/protocol/errors.hpp
  "cannot include")
uavroute_layer_probe(protocol_incremental uavroute_protocol incremental/commands.hpp "can include")
uavroute_layer_probe(protocol_server uavroute_protocol server/service.hpp "cannot include")
uavroute_layer_probe(server_protocol uavroute_server server/protocol/errors.hpp "can include")
uavroute_layer_probe(server_clients uavroute_net clients/client/client.hpp "cannot include")
uavroute_layer_probe(client_protocol uavroute_cli_support server/protocol/errors.hpp "can include")
uavroute_layer_probe(client_server uavroute_cli_support server/service.hpp "cannot include")
uavroute_layer_probe(client_store uavroute_cli_support server/store/store.hpp "cannot include")
