// Routes written straight to text (server/protocol/routes_text.hpp) read
// back as exactly the value routes_to_json builds: random routes with every
// kind of number, ids that need escaping, range-short routes, both frames.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "core/geo_frame.hpp"
#include "server/protocol/line.hpp"
#include "server/protocol/routes_text.hpp"

using namespace uavroute;
using nlohmann::json;

namespace {

std::string random_id(std::mt19937_64& rng) {
  static const std::vector<std::string> pieces = {
      "d", "7", "\"", "\\", "/", " ", "é", "\xe2\x82\xac", "\xf0\x9f\x9b\xa9", "home", "\t"};
  std::string id;
  const int n = 1 + static_cast<int>(rng() % 4);
  for (int i = 0; i < n; ++i)
    id += pieces[rng() % pieces.size()];
  return id;
}

double random_number(std::mt19937_64& rng) {
  switch (rng() % 6) {
    case 0:
      return 0.0;
    case 1:
      return static_cast<double>(rng() % 100000);  // reads like an integer
    case 2:
      return std::ldexp(static_cast<double>(rng() % 1000000), -static_cast<int>(rng() % 60));
    case 3:
      return std::uniform_real_distribution<double>(-7.0, 7.0)(rng);
    case 4:
      return 1e7 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    default:
      return std::numeric_limits<double>::denorm_min() * static_cast<double>(rng() % 9 + 1);
  }
}

std::vector<MissionRoute> random_routes(std::mt19937_64& rng) {
  std::vector<MissionRoute> routes(rng() % 4);
  for (MissionRoute& r : routes) {
    r.uav = random_id(rng);
    r.length = random_number(rng);
    r.time = random_number(rng);
    r.range_short = rng() % 5 == 0;
    r.end = rng() % 2 ? "home" : random_id(rng);
    const std::size_t legs = rng() % 12;
    for (std::size_t i = 0; i < legs; ++i) {
      MissionLeg l;
      l.to = i + 1 == legs ? "home" : random_id(rng);
      l.word = static_cast<DubinsWord>(rng() % 11);
      l.length = random_number(rng);
      l.arrival_heading = random_number(rng);
      if (l.to != "home") r.sequence.push_back(l.to);
      r.legs.push_back(l);
    }
  }
  return routes;
}

}  // namespace

TEST_CASE("routes_text reads back as exactly routes_to_json's value", "[protocol]") {
  std::mt19937_64 rng(20261215);
  const protocol::Frame plane;
  const protocol::Frame geo(GeoFrame(LatLon{47.3769, 8.5417}));
  const protocol::LegEnd end = [](const std::string&, const std::string& to) {
    return Point{static_cast<double>(to.size()) * 37.0, -11.0};
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const auto routes = random_routes(rng);
    const protocol::Frame& frame = trial % 2 ? geo : plane;
    const json expected = protocol::routes_to_json(routes, frame, end);
    const std::string text = protocol::routes_text(routes, frame, end);
    const json read = protocol::parse_line(text);
    REQUIRE(read == expected);
  }
}

TEST_CASE("routes_text keeps a number's fraction and writes non-finite numbers as null",
          "[protocol]") {
  MissionRoute r;
  r.uav = "a";
  r.length = 100.0;
  r.time = std::numeric_limits<double>::infinity();
  r.legs.push_back({"home", DubinsWord::S, 1e-300, 3.0});
  const std::string text = protocol::routes_text({r});
  CHECK(text.find("\"length\":100.0") != std::string::npos);
  CHECK(text.find("\"time\":null") != std::string::npos);
  CHECK(text.find("\"arrival_heading\":3.0") != std::string::npos);
  CHECK(protocol::parse_line(text)[0]["legs"][0]["length"].get<double>() == 1e-300);
}

TEST_CASE("dump_with_raw adds one member to an object", "[protocol]") {
  CHECK(protocol::dump_with_raw(json::object(), "routes", "[1,2]") == R"({"routes":[1,2]})");
  const std::string two = protocol::dump_with_raw(json{{"a", 1}, {"b", "x"}}, "routes", "[]");
  CHECK(protocol::parse_line(two) == json{{"a", 1}, {"b", "x"}, {"routes", json::array()}});
}
