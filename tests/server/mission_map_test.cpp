// mission.map: a live mission's view as the live map and `uavroute export`
// get it, checked against routes.get's answer for the same version — every
// route's line starts at its UAV, passes through its stops in order, and is
// as long as the route (chords of arcs sampled at r/4 at most) — and, placed
// on the Earth, written as GeoJSON and QGroundControl plans that keep their
// formats' rules.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "server/mission_map.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/geojson.hpp"
#include "server/protocol/qgc_plan.hpp"
#include "server/request_handler.hpp"
#include "server/service.hpp"
#include "tests/server/service_call.hpp"

using namespace uavroute;
using namespace uavroute::server;
using namespace uavroute::server::test;
using nlohmann::json;

namespace {

const json kMission = {
    {"mission", "field"},
    {"uavs",
     {{{"id", "a"}, {"x", 0}, {"y", 0}, {"heading", 0.0}, {"turn_radius", 50}},
      {{"id", "b"}, {"x", 1500}, {"y", 0}, {"heading", 1.57}, {"turn_radius", 80}},
      {{"id", "c"}, {"x", 700}, {"y", -400}, {"heading", 0.0}, {"turn_radius", 0}}}},
    {"destinations",
     {{{"id", "d1"}, {"x", 300}, {"y", 400}},
      {{"id", "d2"}, {"x", 900}, {"y", 700}},
      {{"id", "d3"}, {"x", 1400}, {"y", 900}},
      {{"id", "d4"}, {"x", 200}, {"y", 1100}},
      {{"id", "d5"}, {"x", 800}, {"y", -900}},
      {{"id", "d6"}, {"x", 1700}, {"y", 400}}}}};

double chords(const std::vector<protocol::Coord>& line) {
  double sum = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i)
    sum += std::hypot(line[i][0] - line[i - 1][0], line[i][1] - line[i - 1][1]);
  return sum;
}

}  // namespace

TEST_CASE("mission.map: the view follows routes.get's routes along their arcs", "[formats]") {
  Service s(nullptr);
  REQUIRE(call(s, "mission.create", kMission).contains("result"));
  const json served = call(s, "routes.get", {{"mission", "field"}}).at("result");
  const json answer = call(s, "mission.map", {{"mission", "field"}});
  REQUIRE(answer.contains("result"));
  const protocol::MapView v = protocol::map_from_json(answer.at("result"));
  CHECK(v.version == served.at("version").get<std::uint64_t>());
  CHECK(v.cost == Approx(served.at("cost").get<double>()));
  CHECK(v.lower_bound == Approx(served.at("lower_bound").get<double>()));
  CHECK_FALSE(v.geographic);
  std::map<std::string, protocol::Coord> at, uav_at;
  for (const json& d : kMission.at("destinations"))
    at[d.at("id")] = {d.at("x"), d.at("y")};
  for (const json& u : kMission.at("uavs"))
    uav_at[u.at("id")] = {u.at("x"), u.at("y")};
  REQUIRE(v.destinations.size() == at.size());
  std::size_t flying = 0;
  for (const json& r : served.at("routes")) {
    const std::string uav = r.at("uav");
    const auto mine = std::find_if(v.routes.begin(), v.routes.end(),
                                   [&](const protocol::MapView::Route& x) { return x.uav == uav; });
    REQUIRE(mine != v.routes.end());
    CHECK(mine->sequence == r.at("sequence").get<std::vector<std::string>>());
    if (mine->sequence.empty()) continue;
    ++flying;
    REQUIRE(mine->line.size() >= 2);
    CHECK(mine->line.front() == uav_at[uav]);
    std::size_t next = 0;  // the stops, exactly, in flying order
    for (const protocol::Coord& c : mine->line)
      if (next < mine->sequence.size() && c == at[mine->sequence[next]]) ++next;
    CHECK(next == mine->sequence.size());
    // Chords of arcs sampled every r/4 at most are within 0.3% of the arcs.
    const double length = r.at("length");
    CHECK(chords(mine->line) <= length * (1 + 1e-9));
    CHECK(chords(mine->line) >= length * 0.997);
    for (const protocol::MapView::Destination& d : v.destinations) {
      if (d.uav != uav) continue;
      CHECK(mine->sequence.at(d.order - 1) == d.id);
    }
  }
  CHECK(flying >= 2);

  const protocol::MapView earth = protocol::place_on_earth(v, {47.3769, 8.5417});
  CHECK(protocol::geojson_problems(protocol::geojson_from_map(earth)).empty());
  for (const protocol::MapView::Uav& u : earth.uavs)
    CHECK(protocol::plan_problems(protocol::plan_from_map(earth, u.id)).empty());
  const auto back = protocol::destinations_from_geojson(protocol::geojson_from_map(earth));
  CHECK(back.size() == at.size());
}

TEST_CASE("mission.map: errors name the field and change nothing", "[formats]") {
  Service s(nullptr);
  REQUIRE(call(s, "mission.create", kMission).contains("result"));
  const json version = call(s, "routes.get", {{"mission", "field"}}).at("result").at("version");
  json r = call(s, "mission.map", {{"mission", "nope"}});
  CHECK(r.at("error").at("code") == protocol::kUnknownMission);
  r = call(s, "mission.map", {{"mission", "field"}, {"spacing", 3}});
  CHECK(r.at("error").at("code") == protocol::kInvalidParams);
  CHECK(r.at("error").at("data").at("field") == "spacing");
  r = call(s, "mission.map", json::object());
  CHECK(r.at("error").at("data").at("field") == "mission");
  CHECK(call(s, "routes.get", {{"mission", "field"}}).at("result").at("version") == version);
}
