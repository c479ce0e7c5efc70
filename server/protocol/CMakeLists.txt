# uavroute_protocol: the wire's values, shared by the server, the C++ client
# and the CLI — error codes and structured errors, safe line parsing, JSON ⇄
# typed commands, problems, routes and reports, and the method table.
add_library(uavroute_protocol STATIC
  errors.cpp
  line.cpp
  read.cpp
  values_json.cpp
  routes_text.cpp
  mission_json.cpp
  methods.cpp
  frame_json.cpp
  map_view.cpp
  geojson.cpp
  geojson_read.cpp
  qgc_plan.cpp
)
uavroute_layer(uavroute_protocol server/protocol)
target_link_libraries(uavroute_protocol
  PUBLIC uavroute_incremental nlohmann_json::nlohmann_json
  PRIVATE uavroute_warnings)
