// The fleet's fields in `solve` problems: speed, max_length, priority and
// objective read and written back, bad values errors naming the field, and
// solutions with route times, range-short routes and unassigned
// destinations with their reasons.
#include <catch2/catch.hpp>

#include "core/best.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/values_json.hpp"

using namespace uavroute;
using nlohmann::json;

namespace {

json problem_json() {
  return json::parse(R"({
    "objective": "makespan",
    "uavs": [{"id": "a", "x": 0, "y": 0, "speed": 2, "max_length": 250},
             {"id": "b", "x": 0, "y": 0, "home": {"x": 500, "y": 0}, "max_length": 100}],
    "destinations": [{"id": "near", "x": 100, "y": 0, "priority": 3},
                     {"id": "far", "x": 0, "y": 400}]})");
}

std::string error_field(const json& j) {
  try {
    protocol::problem_from_json(j);
  } catch (const protocol::ProtocolError& e) {
    return e.field();
  }
  return "none";
}

}  // namespace

TEST_CASE("solve problems: fleet fields read, written back and solved", "[fleet][protocol]") {
  const Problem p = protocol::problem_from_json(problem_json());
  REQUIRE(p.objective == ObjectiveKind::makespan);
  REQUIRE(p.uavs[0].speed == 2.0);
  REQUIRE(p.uavs[0].max_length == 250.0);
  REQUIRE(p.destinations[0].priority == 3);
  REQUIRE(p.destinations[1].priority == 1);
  REQUIRE(protocol::problem_from_json(protocol::problem_to_json(p)).uavs[1].max_length == 100.0);
  const Solution s = solve_best(p, BestOptions{.time_limit = 0.0, .iterations = 50});
  const json out = protocol::solution_to_json(p, s);
  REQUIRE(out.at("objective") == "makespan");
  REQUIRE(out.at("unassigned") == json::parse(R"([{"id": "far", "reason": "range"}])"));
  bool short_seen = false;
  for (const json& r : out.at("routes")) {
    const double speed = r.at("uav") == "a" ? 2.0 : 1.0;
    REQUIRE(r.at("time").get<double>() == Approx(r.at("length").get<double>() / speed));
    if (r.at("uav") == "b") short_seen = r.value("range_short", false);
  }
  REQUIRE(short_seen);
  REQUIRE(out.at("makespan").get<double>() == Approx(500.0));  // b flies home at 1 m/s
  REQUIRE(out.at("cost").get<double>() == Approx(500.0));
}

TEST_CASE("solve problems: bad fleet fields are errors naming the field", "[fleet][protocol]") {
  const auto with = [](const char* path, json value) {
    json j = problem_json();
    j[json::json_pointer(path)] = value;
    return j;
  };
  for (const json& bad : {json(0), json(-1), json(1e9), json("fast")})
    REQUIRE(error_field(with("/uavs/0/speed", bad)) == "uavs[0].speed");
  for (const json& bad : {json(-1), json(1e300), json(nullptr)})
    REQUIRE(error_field(with("/uavs/0/max_length", bad)) == "uavs[0].max_length");
  for (const json& bad : {json(-1), json(1.5), json(2e6), json("high")})
    REQUIRE(error_field(with("/destinations/0/priority", bad)) == "destinations[0].priority");
  for (const json& bad : {json("fastest"), json(1), json(nullptr)})
    REQUIRE(error_field(with("/objective", bad)) == "objective");
  REQUIRE(error_field(with("/uavs/0/endurance", 3)) == "uavs[0].endurance");
  REQUIRE(error_field(problem_json()) == "none");
}
