// Geographic problems and the map formats: lat/lon in, the plane inside,
// GeoJSON and QGroundControl plans out, and back in again within a
// millimetre; every file written is checked against its format's rules.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "core/best.hpp"
#include "core/geometry.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/geojson.hpp"
#include "server/protocol/qgc_plan.hpp"
#include "server/protocol/values_json.hpp"

using namespace uavroute;
using namespace uavroute::protocol;

namespace {

json read_json(const std::string& name) {
  std::ifstream in(std::string(UAVROUTE_TEST_DATA) + "/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return json::parse(s.str());
}

std::string field_of(const json& problem) {
  try {
    framed_problem_from_json(problem);
  } catch (const ProtocolError& e) {
    return e.field();
  }
  return "no error";
}

struct Solved {
  json input;
  FramedProblem fp;
  Solution solution;
  MapView view;
};

Solved solve_geo(const json& input) {
  Solved s{input, framed_problem_from_json(input), {}, {}};
  s.solution =
      solve_best(s.fp.problem, BestOptions{.headings = 8, .time_limit = 0.0, .iterations = 200});
  s.view = map_from_solution(s.fp.problem, s.solution, s.fp.frame, "test");
  return s;
}

double gap_mm(const LatLon& a, const LatLon& b) {
  return GeoFrame::geodesic_distance(a, b) * 1000.0;
}

LatLon input_position(const json& j) {
  return {j.at("lat").get<double>(), j.at("lon").get<double>()};
}

}  // namespace

TEST_CASE("wgs84 problems: projected around the origin, headings from north", "[formats]") {
  const FramedProblem fp = framed_problem_from_json(read_json("problem_geo.json"));
  REQUIRE(fp.frame.geographic());
  const Uav& alpha = fp.problem.uavs[0];
  CHECK(alpha.pose.x == Approx(0.0).margin(1e-6));       // at the origin
  CHECK(std::fabs(wrap_pi(alpha.pose.heading)) < 1e-9);  // 90° = east = +x
  const Uav& bravo = fp.problem.uavs[1];
  CHECK(bravo.pose.y == Approx(8122).margin(20));                  // 0.0731° of latitude north
  CHECK(std::fabs(wrap_pi(bravo.pose.heading + kPi / 2)) < 0.01);  // south
  REQUIRE(bravo.home);
  // Without an origin, the first UAV's position is the origin.
  json j = read_json("problem_geo.json");
  j.erase("origin");
  j["uavs"][0]["lat"] = 47.0;
  const FramedProblem moved = framed_problem_from_json(j);
  CHECK(moved.frame.geo().origin() == LatLon{47.0, 8.5417});
  CHECK(moved.problem.uavs[0].pose.x == Approx(0.0).margin(1e-6));
}

TEST_CASE("wgs84 problems: bad frames and positions name their field", "[formats]") {
  json j = read_json("problem_geo.json");
  json bad = j;
  bad["frame"] = "utm";
  CHECK(field_of(bad) == "frame");
  bad = j;
  bad["uavs"][1]["x"] = 100;
  CHECK(field_of(bad) == "uavs[1].x");  // x/y have no place in a wgs84 problem
  bad = j;
  bad["destinations"][3]["lat"] = 91;
  CHECK(field_of(bad) == "destinations[3].lat");
  bad = j;
  bad["destinations"][0]["lon"] = -58.4;  // 5,000 km away
  CHECK(field_of(bad) == "destinations[0]");
  bad = j;
  bad["uavs"][0]["heading"] = 400;
  CHECK(field_of(bad) == "uavs[0].heading");
  bad = j;
  bad["origin"] = {{"lat", 47.0}};
  CHECK(field_of(bad) == "origin.lon");
  // A planar problem given lat/lon: said in words, not "unknown field".
  json planar = {{"uavs", {{{"id", "u"}, {"lat", 47.0}, {"lon", 8.0}}}}};
  try {
    framed_problem_from_json(planar);
    FAIL("accepted lat/lon without a frame");
  } catch (const ProtocolError& e) {
    CHECK(e.field() == "uavs[0].lat");
    CHECK(e.reason().find("wgs84") != std::string::npos);
  }
}

TEST_CASE("solution in wgs84: arrival headings in degrees, the frame described", "[formats]") {
  const Solved s = solve_geo(read_json("problem_geo.json"));
  const json out = solution_to_json(s.fp.problem, s.solution, s.fp.frame);
  CHECK(out.at("frame") == "wgs84");
  CHECK(out.at("origin").at("lat") == 47.3769);
  for (const json& r : out.at("routes")) {
    for (const json& l : r.at("legs")) {
      CHECK(l.at("arrival_heading").get<double>() >= 0.0);
      CHECK(l.at("arrival_heading").get<double>() < 360.0);
    }
  }
}

TEST_CASE("GeoJSON: valid RFC 7946, destinations back within 1 mm, lines through the stops",
          "[formats]") {
  const Solved s = solve_geo(read_json("problem_geo.json"));
  const json doc = json::parse(geojson_from_map(s.view).dump());
  CHECK(geojson_problems(doc).empty());
  // Destinations read back from the file, to a millimetre.
  const std::vector<GeoPoint> back = destinations_from_geojson(doc);
  REQUIRE(back.size() == s.input.at("destinations").size());
  for (const json& d : s.input.at("destinations")) {
    const auto it = std::find_if(back.begin(), back.end(),
                                 [&](const GeoPoint& p) { return p.id == d.at("id"); });
    REQUIRE(it != back.end());
    CHECK(gap_mm(it->at, input_position(d)) < 1.0);
  }
  // One LineString per flying UAV, from its position through its stops.
  std::size_t lines = 0;
  for (const json& f : doc.at("features")) {
    if (f.at("properties").at("kind") != "route") continue;
    ++lines;
    CHECK(f.at("geometry").at("type") == "LineString");
    const json& coords = f.at("geometry").at("coordinates");
    const std::string uav = f.at("properties").at("uav");
    const auto u = std::find_if(s.input.at("uavs").begin(), s.input.at("uavs").end(),
                                [&](const json& x) { return x.at("id") == uav; });
    const LatLon first{coords[0][1].get<double>(), coords[0][0].get<double>()};
    CHECK(gap_mm(first, input_position(*u)) < 1.0);
    std::size_t next = 0;
    const json& order = f.at("properties").at("order");
    for (const json& c : coords) {
      if (next == order.size()) break;
      const auto d =
          std::find_if(s.input.at("destinations").begin(), s.input.at("destinations").end(),
                       [&](const json& x) { return x.at("id") == order[next]; });
      if (gap_mm({c[1].get<double>(), c[0].get<double>()}, input_position(*d)) < 1.0) ++next;
    }
    CHECK(next == order.size());
    // Consecutive points on arcs are at most r/4 apart: every step is at
    // most r/4 or lies on a straight (then at most 1 km).
    const double r = u->value("turn_radius", 0.0);
    for (std::size_t i = 1; i < coords.size(); ++i) {
      const auto plane = [&](const json& c) {
        return s.fp.frame.geo().to_plane({c[1].get<double>(), c[0].get<double>()});
      };
      const Point a = plane(coords[i - 1]), b = plane(coords[i]);
      CHECK(distance(a, b) <= std::max(r / 4, 1000.0) * (1 + 1e-6));
    }
  }
  CHECK(lines == s.solution.routes.size());
}

TEST_CASE("GeoJSON: a route across the antimeridian is cut in two, as RFC 7946 asks", "[formats]") {
  json fiji = {{"frame", "wgs84"},
               {"uavs", {{{"id", "u"}, {"lat", -17.0}, {"lon", 179.95}, {"turn_radius", 50}}}},
               {"destinations",
                {{{"id", "w"}, {"lat", -17.02}, {"lon", -179.95}},
                 {{"id", "e"}, {"lat", -16.98}, {"lon", 179.9}}}}};
  const Solved s = solve_geo(fiji);
  const json doc = geojson_from_map(s.view);
  CHECK(geojson_problems(doc).empty());
  const json& route = doc.at("features")[0];
  REQUIRE(route.at("properties").at("kind") == "route");
  CHECK(route.at("geometry").at("type") == "MultiLineString");
  const std::vector<GeoPoint> back = destinations_from_geojson(doc);
  CHECK(gap_mm(back[0].at, input_position(fiji["destinations"][0])) < 1.0);
}

TEST_CASE("GeoJSON: planar views need an origin; placed on the Earth they are valid", "[formats]") {
  Problem p;
  p.uavs.push_back({"u", {0, 0, 0}, 30.0, 0.0, {}});
  p.destinations = {{"a", {400, 300}}, {"b", {-200, 500}}};
  const Solution sol = solve_best(p);
  const MapView plane = map_from_solution(p, sol, Frame{}, "plane");
  CHECK_THROWS_AS(geojson_from_map(plane), ProtocolError);
  const MapView earth = place_on_earth(plane, {46.0, 7.0});
  const json doc = geojson_from_map(earth);
  CHECK(geojson_problems(doc).empty());
  const GeoFrame f({46.0, 7.0});
  const std::vector<GeoPoint> back = destinations_from_geojson(doc);
  CHECK(distance(f.to_plane(back[0].at), {400, 300}) < 1e-3);
}

TEST_CASE("GeoJSON import: points of any shape, ids, and hostile documents named", "[formats]") {
  const json doc = json::parse(R"({"type":"FeatureCollection","features":[
    {"type":"Feature","id":7,"properties":null,"geometry":{"type":"Point","coordinates":[8.5,47.4]}},
    {"type":"Feature","properties":{"id":"tower"},"geometry":{"type":"MultiPoint","coordinates":[[8.6,47.3],[8.7,47.2,400]]}},
    {"type":"Feature","properties":{},"geometry":{"type":"LineString","coordinates":[[8,47],[9,47]]}},
    {"type":"Feature","properties":{"kind":"uav","uav":"x"},"geometry":{"type":"Point","coordinates":[1,2]}},
    {"type":"Feature","properties":{},"geometry":{"type":"GeometryCollection","geometries":[{"type":"Point","coordinates":[8.1,47.1]}]}}]})");
  CHECK(geojson_problems(doc).empty());
  const std::vector<GeoPoint> pts = destinations_from_geojson(doc);
  REQUIRE(pts.size() == 4);
  CHECK(pts[0].id == "7");
  CHECK(pts[1].id == "tower-1");
  CHECK(pts[2].at == LatLon{47.2, 8.7});
  CHECK(pts[3].id == "p4");
  auto field = [](const char* text) {
    try {
      destinations_from_geojson(json::parse(text));
    } catch (const ProtocolError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  CHECK(field(R"({"type":"Point","coordinates":[200,10]})") == "coordinates.lon");
  CHECK(field(R"({"type":"Point","coordinates":[10]})") == "coordinates");
  CHECK(field(R"({"type":"Feature","properties":{}})") == "geometry");
  CHECK(field(R"({"type":"FeatureCollection","features":[{"type":"Point"}]})") ==
        "features[0].type");
  CHECK(field(R"({"type":"Circle"})") == "type");
  CHECK(field(R"([1,2])") == "GeoJSON");
  // The checker finds what the RFC forbids.
  CHECK_FALSE(
      geojson_problems(json::parse(R"({"type":"LineString","coordinates":[[1,2]]})")).empty());
  CHECK_FALSE(geojson_problems(
                  json::parse(R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1],[0,1]]]})"))
                  .empty());
  CHECK_FALSE(geojson_problems(json::parse(R"({"type":"Point","coordinates":[10,95]})")).empty());
}

TEST_CASE("QGroundControl plans: valid, destinations back in order within 1 mm", "[formats]") {
  const Solved s = solve_geo(read_json("problem_geo.json"));
  for (const Route& r : s.solution.routes) {
    const std::string uav = s.fp.problem.uavs[r.uav].id;
    INFO("uav " << uav);
    // Without intermediate waypoints: exactly the destinations, in order.
    const json bare = json::parse(plan_from_map(s.view, uav, {.arc_step_degrees = 0}).dump());
    CHECK(plan_problems(bare).empty());
    const std::vector<GeoPoint> wps = waypoints_from_plan(bare);
    REQUIRE(wps.size() == r.sequence.size());
    for (std::size_t i = 0; i < wps.size(); ++i) {
      const json& d = s.input.at("destinations")[r.sequence[i]];
      CHECK(gap_mm(wps[i].at, input_position(d)) < 1.0);
    }
    const json& items = bare.at("mission").at("items");
    CHECK(items.back().at("command") == 20);  // return to launch
    const bool at_home = !s.fp.problem.uavs[r.uav].home;
    CHECK((items.front().at("command") == 22) == at_home);  // take-off only from home
    // With waypoints along the arcs: more of them, the destinations still in order.
    const json arcs = plan_from_map(s.view, uav, {.arc_step_degrees = 30});
    CHECK(plan_problems(arcs).empty());
    const std::vector<GeoPoint> all = waypoints_from_plan(arcs);
    std::size_t next = 0;
    for (const GeoPoint& w : all) {
      if (next < wps.size() && gap_mm(w.at, wps[next].at) < 1e-3) ++next;
    }
    CHECK(next == wps.size());
    if (s.fp.problem.uavs[r.uav].turn_radius > 0) CHECK(all.size() > wps.size());
  }
  CHECK_THROWS_AS(plan_from_map(s.view, "nobody"), ProtocolError);
  CHECK_FALSE(plan_problems(json::parse(R"({"fileType":"Plan","version":1})")).empty());
}

TEST_CASE("plan and GeoJSON checkers report members of the wrong type and never throw",
          "[formats]") {
  // Inputs the fuzzers found: json::value throws on a non-object or on a
  // member of another type, which ended the checker (and the CLI) with a
  // type_error instead of a report.
  const json mission_a_number = json::parse(
      R"({"fileType":"Plan","version":1,"mission":1,"groundStation":"QGroundControl"})");
  std::vector<std::string> problems;
  REQUIRE_NOTHROW(problems = plan_problems(mission_a_number));
  CHECK_FALSE(problems.empty());
  const json odd_members = json::parse(R"({"fileType":7,"version":"1","mission":{"version":[2],
    "items":[{"type":{"a":1},"doJumpId":"one","frame":"x","autoContinue":true,"command":16,
              "params":[0,0,0,0,47.3,8.5,50]},
             {"type":"SimpleItem","doJumpId":1e300,"frame":3.5,"autoContinue":true,"command":16,
              "params":[0,0,0,0,47.3,8.5,50]}]}})");
  REQUIRE_NOTHROW(problems = plan_problems(odd_members));
  CHECK_FALSE(problems.empty());
  try {
    (void)waypoints_from_plan(odd_members);
  } catch (const ProtocolError& e) {
    CHECK_FALSE(e.field().empty());  // refused by name, or read: never a type_error
  }
  const json feature_type_object = json::parse(R"({"type":"FeatureCollection","features":[
    {"type":{"name":"masts"},"geometry":{"type":"Point","coordinates":[7.5,47.3]}}]})");
  REQUIRE_NOTHROW(problems = geojson_problems(feature_type_object));
  CHECK_FALSE(problems.empty());
}
