// Hostile input through the request path (no sockets): each finding of the
// hardening review, with the request that used to crash, brick or corrupt
// the server, and what must happen instead.
#include <catch2/catch.hpp>

#include <cfloat>

#include "server/metrics.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/request_handler.hpp"
#include "server/service.hpp"

using namespace uavroute;
using namespace uavroute::server;
using namespace uavroute::protocol;
using nlohmann::json;

namespace {

json send(Service& s, std::string_view line) {
  const std::string out = handle_line(s, line, nullptr);
  REQUIRE_FALSE(out.empty());
  return json::parse(out);  // every answer is valid JSON, whatever came in
}

json call(Service& s, const std::string& method, const json& params) {
  return send(s, dump({{"jsonrpc", "2.0"}, {"id", 1}, {"method", method}, {"params", params}}));
}

const json kUav = {{"id", "u"}, {"x", 0}, {"y", 0}, {"heading", 0}, {"turn_radius", 20}};

Service& with_mission(Service& s) {
  REQUIRE(call(s, "mission.create",
               {{"mission", "m"},
                {"uavs", {kUav}},
                {"destinations", {{{"id", "a"}, {"x", 100}, {"y", 50}}}}})
              .contains("result"));
  return s;
}

json state(Service& s) {
  return call(s, "routes.get", {{"mission", "m"}})["result"];
}

}  // namespace

TEST_CASE("hardening: invalid UTF-8 and raw bytes get a parse error, never a crash",
          "[server][hardening]") {
  Service s(nullptr);
  with_mission(s);
  const json before = state(s);
  for (const std::string& line :
       {std::string("\xff"), std::string("{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"\xff\"}"),
        std::string("{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"mission.list\",\"params\":{\"x\":"
                    "\"\xc0\xaf\"}}"),             // overlong '/'
        std::string("{\"a\":\"\xed\xa0\x80\"}"),   // a surrogate
        std::string("[\"\xf4\x90\x80\x80\"]")}) {  // beyond U+10FFFF
    const json r = send(s, line);
    CHECK(r["error"]["code"] == kParseError);
    CHECK(r["id"].is_null());
    // The message repeats none of the client's bytes.
    for (char c : r["error"]["message"].get<std::string>())
      CHECK(static_cast<unsigned char>(c) < 0x80);
  }
  // Nor the printable ones before the bad byte, nor a bad literal's.
  for (const std::string& line :
       {std::string("{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"ECHOMARK\xff\"}"),
        std::string("{\"jsonrpc\":\"2.0\",\"id\":ECHOMARK}"), std::string("[1,2,ECHOMARK"),
        std::string("{\"ECHOMARK\":tru}")}) {
    const json r = send(s, line);
    CHECK(r["error"]["code"] == kParseError);
    CHECK(r["error"]["message"].get<std::string>().find("ECHO") == std::string::npos);
  }
  CHECK(state(s) == before);
}

TEST_CASE("hardening: a raw NUL byte is an error, not the end of the input",
          "[server][hardening]") {
  Service s(nullptr);
  const std::string line =
      std::string(R"({"jsonrpc":"2.0","id":1,"method":"mission.list"})") + '\0' + "garbage";
  CHECK(send(s, line)["error"]["code"] == kParseError);
  // An escaped NUL inside a name is JSON, but not a valid name.
  const json r = send(
      s,
      R"({"jsonrpc":"2.0","id":1,"method":"mission.create","params":{"mission":"alpha\u0000one"}})");
  CHECK(r["error"]["code"] == kInvalidParams);
  CHECK(r["error"]["data"]["field"] == "mission");
  CHECK(call(s, "mission.list", json::object())["result"]["missions"].empty());
}

TEST_CASE("hardening: tiny, huge and subnormal radii are refused by name", "[server][hardening]") {
  Service s(nullptr);
  for (double r : {1e-308, 5e-324, 1e-3, -1.0, 1e300, 2e5}) {
    json u = kUav;
    u["turn_radius"] = r;
    const json e = call(s, "mission.create", {{"mission", "m"}, {"uavs", {u}}})["error"];
    INFO("radius " << r);
    CHECK(e["code"] == kInvalidParams);
    CHECK(e["data"]["field"] == "uavs[0].turn_radius");
  }
  CHECK(call(s, "mission.list", json::object())["result"]["missions"].empty());
}

TEST_CASE("hardening: coordinates beyond the documented range are refused everywhere",
          "[server][hardening]") {
  Service s(nullptr);
  with_mission(s);
  const json before = state(s);
  json e =
      call(s, "destinations.add",
           {{"mission", "m"}, {"destinations", {{{"id", "q"}, {"x", 1e308}, {"y", 0}}}}})["error"];
  CHECK(e["data"]["field"] == "destinations[0].x");
  e = call(
      s, "uavs.update",
      {{"mission", "m"}, {"uav", {{"id", "u"}, {"x", 0}, {"y", -1e200}, {"heading", 0}}}})["error"];
  CHECK(e["data"]["field"] == "uav.y");
  e = call(
      s, "uavs.update",
      {{"mission", "m"}, {"uav", {{"id", "u"}, {"x", 0}, {"y", 0}, {"heading", 1e300}}}})["error"];
  CHECK(e["data"]["field"] == "uav.heading");
  e = call(s, "uavs.set_home",
           {{"mission", "m"}, {"id", "u"}, {"home", {{"x", 1.0000001e7}, {"y", 0}}}})["error"];
  CHECK(e["data"]["field"] == "home.x");
  // Points 1e-4 m apart far away: outside the plane a mission may use.
  e = call(s, "destinations.add",
           {{"mission", "m"},
            {"destinations",
             {{{"id", "p"}, {"x", 1e12}, {"y", 0}},
              {{"id", "q"}, {"x", 1e12 + 1e-4}, {"y", 0}}}}})["error"];
  CHECK(e["data"]["field"] == "destinations[0].x");
  CHECK(state(s) == before);
}

TEST_CASE("hardening: numbers beyond a double are out of range, not a parse error",
          "[server][hardening]") {
  Service s(nullptr);
  with_mission(s);
  const json before = state(s);
  json r = send(
      s,
      R"({"jsonrpc":"2.0","id":1,"method":"destinations.add","params":{"mission":"m","destinations":[{"id":"q","x":1e309,"y":2}]}})");
  CHECK(r["error"]["code"] == kInvalidParams);
  CHECK(r["error"]["data"]["field"] == "destinations[0].x");
  r = send(
      s,
      R"({"jsonrpc":"2.0","id":1,"method":"destinations.add","params":{"mission":"m","destinations":[{"id":"q","x":1,"y":-1e999}]}})");
  CHECK(r["error"]["data"]["field"] == "destinations[0].y");
  CHECK(parse_line("[1e400,-2e500,3]") == json::array({DBL_MAX, -DBL_MAX, 3}));
  CHECK(state(s) == before);
}

TEST_CASE("hardening: deep nesting and oversized batches are refused", "[server][hardening]") {
  Service s(nullptr);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  CHECK(send(s, deep)["error"]["code"] == kParseError);
  json batch = json::array();
  for (std::size_t i = 0; i <= kMaxBatch; ++i)
    batch.push_back({{"jsonrpc", "2.0"}, {"id", i}, {"method", "mission.list"}});
  const json r = send(s, dump(batch));
  CHECK(r["error"]["code"] == kLimitExceeded);
  CHECK(r["error"]["data"]["field"] == "batch");
}

TEST_CASE("hardening: an invalid request without an id still gets an error",
          "[server][hardening]") {
  Service s(nullptr);
  json r = send(s, R"({"jsonrpc":"1.0","method":"mission.list"})");
  CHECK(r["error"]["code"] == kInvalidRequest);
  CHECK(r["id"].is_null());
  r = send(s, R"({"method":"mission.list"})");
  CHECK(r["error"]["code"] == kInvalidRequest);
  // A valid notification (no id) is still answered with nothing.
  CHECK(handle_line(s, R"({"jsonrpc":"2.0","method":"mission.list"})", nullptr).empty());
}

TEST_CASE("hardening: ids and names must be short, valid UTF-8 without control characters",
          "[server][hardening]") {
  Service s(nullptr);
  with_mission(s);
  const json before = state(s);
  for (const std::string& id : {std::string(""), std::string(129, 'x'), std::string("a\tb"),
                                std::string("a\u0085b"), std::string("home")}) {
    const json e =
        call(s, "destinations.add",
             {{"mission", "m"}, {"destinations", {{{"id", id}, {"x", 1}, {"y", 1}}}}})["error"];
    INFO("id '" << printable(id) << "'");
    CHECK(e["data"]["field"] == "destinations[0].id");
  }
  CHECK(call(s, "mission.create", {{"mission", std::string(201, 'n')}})["error"]["data"]["field"] ==
        "mission");
  // Unicode letters are fine.
  CHECK(call(s, "destinations.add",
             {{"mission", "m"}, {"destinations", {{{"id", "Zürich-α"}, {"x", 1}, {"y", 1}}}}})
            .contains("result"));
  CHECK(state(s)["version"] == before["version"].get<int>() + 1);
}

TEST_CASE("hardening: server.stats is cheap and bounded however often it is asked",
          "[server][hardening]") {
  Service s(nullptr);
  for (int i = 0; i < 20000; ++i)
    s.record_latency(0.001 * (i % 1000));
  const json st = call(s, "server.stats", json::object())["result"];
  // Quantiles come from fixed buckets: within a bucket's width (19%) of the
  // true ones (0.5 ms and 0.99 ms here).
  CHECK(st["latency_ms"]["p50"].get<double>() == Approx(0.5).epsilon(0.2));
  CHECK(st["latency_ms"]["p99"].get<double>() == Approx(0.99).epsilon(0.2));
  CHECK(st["latency_ms"]["max"].get<double>() == Approx(0.999));
}

TEST_CASE("metrics: requests, errors by code and latency by method are counted",
          "[server][metrics]") {
  auto value_of = [](const std::string& text, const std::string& series) {
    const auto at = text.find("\n" + series + " ");
    if (at == std::string::npos) return -1.0;
    return std::stod(text.substr(at + series.size() + 2));
  };
  auto& registry = metrics::default_registry();
  Service s(nullptr);
  const std::string before = registry.render();
  with_mission(s);
  call(s, "destinations.add",
       {{"mission", "m"}, {"destinations", {{{"id", "q"}, {"x", "1"}, {"y", 2}}}}});
  send(s, "not json");
  const std::string after = registry.render();
  const std::string bad = "uavroute_request_errors_total{code=\"-32602\"}";
  const std::string parse = "uavroute_request_errors_total{code=\"-32700\"}";
  CHECK(value_of(after, bad) == std::max(0.0, value_of(before, bad)) + 1);
  CHECK(value_of(after, parse) == std::max(0.0, value_of(before, parse)) + 1);
  CHECK(value_of(after, "uavroute_requests_total") ==
        std::max(0.0, value_of(before, "uavroute_requests_total")) + 3);
  CHECK(after.find("uavroute_request_seconds_count{method=\"mission.create\"}") !=
        std::string::npos);
  CHECK(value_of(after, "uavroute_destinations") >= 1);
}
