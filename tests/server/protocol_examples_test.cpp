// Replays the examples of docs/protocol.md, in order, on one service: each
// `-->` line is sent, and the fields of the following `<--` line must match
// ("..." matches anything).
#include <catch2/catch.hpp>

#include <fstream>

#include "server/request_handler.hpp"
#include "server/service.hpp"

using namespace uavroute::server;
using nlohmann::json;

namespace {

// Every field of `want` is in `got` with the same value ("..." = any).
bool matches(const json& want, const json& got, std::string& where) {
  if (want.is_string() && want == "...") return true;
  if (want.is_object()) {
    if (!got.is_object()) return false;
    for (const auto& [k, v] : want.items()) {
      if (!got.contains(k) || !matches(v, got[k], where)) {
        where = k + (where.empty() ? "" : "." + where);
        return false;
      }
    }
    return true;
  }
  if (want.is_array()) {
    if (!got.is_array() || got.size() != want.size()) return false;
    for (std::size_t i = 0; i < want.size(); ++i) {
      if (!matches(want[i], got[i], where)) {
        where = "[" + std::to_string(i) + "]" + where;
        return false;
      }
    }
    return true;
  }
  return want == got;
}

}  // namespace

TEST_CASE("protocol: the examples in docs/protocol.md", "[server][protocol]") {
  std::ifstream in(std::string(UAVROUTE_DOCS) + "/protocol.md");
  REQUIRE(in.good());
  Service service(nullptr);
  std::string line, last_response;
  int examples = 0;
  while (std::getline(in, line)) {
    if (line.rfind("--> ", 0) == 0) {
      last_response = handle_line(service, line.substr(4), nullptr);
    } else if (line.rfind("<-- ", 0) == 0) {
      INFO("example: " << line);
      INFO("response: " << last_response);
      REQUIRE_FALSE(last_response.empty());
      std::string where;
      CHECK(matches(json::parse(line.substr(4)), json::parse(last_response), where));
      ++examples;
    }
  }
  CHECK(examples >= 18);
}
