add_library(uavroute_client STATIC client/client.cpp client/failover.cpp)
uavroute_layer(uavroute_client clients)
target_link_libraries(uavroute_client PUBLIC nlohmann_json::nlohmann_json Boost::headers
  OpenSSL::SSL OpenSSL::Crypto Threads::Threads PRIVATE uavroute_warnings)
add_subdirectory(cli)
