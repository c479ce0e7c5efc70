# The protocol library (shared with the clients), then the server's layers:
# the store, the service (missions and methods) and JSON-RPC framing form a
# library testable without sockets; uavrouted adds Asio sessions, the
# acceptor and signals.
add_subdirectory(protocol)


# The metrics registry stands alone: every server component may count into it.
add_library(uavroute_metrics STATIC metrics.cpp)
uavroute_layer(uavroute_metrics server)
target_link_libraries(uavroute_metrics PUBLIC Threads::Threads PRIVATE uavroute_warnings)

add_library(uavroute_server STATIC
  store/record_codec.cpp
  store/sqlite_store.cpp
  store/json_log_migration.cpp
  store/salvage.cpp
  store/pg_schema.cpp
  store/pg_store.cpp
  store/pg_leases.cpp
  store/open_store.cpp
  service.cpp
  service_queries.cpp
  service_changes.cpp
  service_restore.cpp
  service_ownership.cpp
  service_optimiser.cpp
  plan_optimiser.cpp
  request_handler.cpp
  mission_map.cpp
  mission_frame.cpp
)
uavroute_layer(uavroute_server server)
target_link_libraries(uavroute_server
  PUBLIC uavroute_protocol uavroute_incremental uavroute_metrics nlohmann_json::nlohmann_json
    SQLiteCpp spdlog::spdlog
  PRIVATE PkgConfig::libpqxx uavroute_warnings)

# The network side: sessions, the listener and its limits, tokens, TLS, the
# metrics endpoint, the command line; testable piece by piece.
add_library(uavroute_net STATIC
  address.cpp
  auth_gate.cpp
  line_framer.cpp
  listener.cpp
  memory_trim.cpp
  metrics_http.cpp
  net_metrics.cpp
  net_server.cpp
  options.cpp
  session.cpp
  session_registry.cpp
  session_timeouts.cpp
  tokens.cpp
  transport.cpp
)
uavroute_layer(uavroute_net server)
target_link_libraries(uavroute_net
  PUBLIC uavroute_server uavroute_metrics Boost::headers OpenSSL::SSL OpenSSL::Crypto
    spdlog::spdlog Threads::Threads
  PRIVATE CLI11::CLI11 uavroute_warnings)

add_executable(uavrouted uavrouted.cpp)
target_link_libraries(uavrouted PRIVATE uavroute_net uavroute_server spdlog::spdlog
  uavroute_warnings)

# The live map (uavrouted --http): its page is embedded from http/page/ at
# configure time (edits there reconfigure), Leaflet is read at start from
# Debian's libjs-leaflet.
set(UAVROUTE_PAGE_ENTRIES "")
foreach(page index.html map.js map.css)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/http/page/${page} content)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/http/page/${page})
  string(APPEND UAVROUTE_PAGE_ENTRIES
    "    {\"/${page}\", R\"uavroute_page(${content})uavroute_page\"},\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/map_page.cpp.tmp
  "// Generated from server/http/page/ by server/CMakeLists.txt.\n"
  "#include \"server/http/map_page.hpp\"\n\n"
  "namespace uavroute::server {\n\n"
  "std::span<const PageFile> page_files() {\n"
  "  static const PageFile files[] = {\n${UAVROUTE_PAGE_ENTRIES}  };\n"
  "  return files;\n}\n\n}  // namespace uavroute::server\n")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/map_page.cpp.tmp
  ${CMAKE_CURRENT_BINARY_DIR}/map_page.cpp COPYONLY)
target_sources(uavroute_net PRIVATE http/map_feed.cpp http/map_http.cpp http/map_files.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/map_page.cpp)
