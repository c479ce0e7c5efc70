// One JSON-RPC request to a Service through the server's own line handler
// (the path a connection takes), its answer parsed: what the in-process
// server tests send their requests through.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "server/protocol/line.hpp"
#include "server/request_handler.hpp"
#include "server/service.hpp"

namespace uavroute::server::test {

inline nlohmann::json call(Service& s, const std::string& method, const nlohmann::json& params) {
  const std::string out = handle_line(
      s, protocol::dump({{"jsonrpc", "2.0"}, {"id", 1}, {"method", method}, {"params", params}}),
      nullptr);
  return nlohmann::json::parse(out);
}

}  // namespace uavroute::server::test
