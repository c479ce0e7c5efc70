// Live missions in WGS84 (docs/maps.md, "Live missions in WGS84"): a
// mission created with "frame": "wgs84" takes lat/lon and headings in
// degrees in every method and answers in them. The oracle is a planar twin
// of the same mission, its positions and headings projected here with
// GeoFrame (core/geo_frame.hpp, itself checked against GeographicLib's
// geodesics): both must serve the same routes at the same cost, the
// geographic one's arrival headings being the twin's turned into degrees
// where each leg ends. Bad values are errors naming the field that change
// nothing; the frame survives a restart, from the log and from a snapshot.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>

#include "core/geo_frame.hpp"
#include "server/protocol/errors.hpp"
#include "server/request_handler.hpp"
#include "server/service.hpp"
#include "server/store/record_codec.hpp"
#include "server/store/sqlite_store.hpp"

using namespace uavroute;
using namespace uavroute::server;
using nlohmann::json;

namespace {

struct Collector : Subscriber {
  std::vector<json> lines;
  void deliver(std::string line) override { lines.push_back(json::parse(line)); }
};

json call(Service& s, const std::string& method, const json& params,
          const std::shared_ptr<Subscriber>& who = nullptr) {
  const json req = {{"jsonrpc", "2.0"}, {"id", 1}, {"method", method}, {"params", params}};
  return json::parse(handle_line(s, req.dump(), who));
}

const LatLon kOrigin{47.3769, 8.5417};

// Positions near Zürich (lat, lon) and headings in degrees.
struct GeoUav {
  const char* id;
  double lat, lon, heading, radius;
};
const GeoUav kUavs[] = {{"heron", 47.3986, 8.6481, 270, 80},
                        {"swallow", 47.4502, 8.5836, 180, 60},
                        {"osprey", 47.2917, 8.5636, 10, 120}};
const LatLon kPoints[] = {{47.3900, 8.5100}, {47.4100, 8.5500}, {47.3600, 8.6000},
                          {47.4300, 8.6200}, {47.3500, 8.5300}, {47.4000, 8.6500},
                          {47.3450, 8.6650}, {47.4420, 8.5200}};

// The same request twice: in WGS84, and in the plane of the origin.
struct Twin {
  json geo, plane;
};

Twin destinations(std::size_t from, std::size_t to) {
  const GeoFrame f(kOrigin);
  Twin t{json::array(), json::array()};
  for (std::size_t i = from; i < to; ++i) {
    const std::string id = "p" + std::to_string(i);
    const Point p = f.to_plane(kPoints[i]);
    t.geo.push_back({{"id", id}, {"lat", kPoints[i].lat}, {"lon", kPoints[i].lon}});
    t.plane.push_back({{"id", id}, {"x", p.x}, {"y", p.y}});
  }
  return t;
}

Twin create_twin() {
  const GeoFrame f(kOrigin);
  json geo_uavs = json::array(), plane_uavs = json::array();
  for (const GeoUav& u : kUavs) {
    const Pose p = f.pose_to_plane({u.lat, u.lon}, u.heading, "uav");
    geo_uavs.push_back({{"id", u.id},
                        {"lat", u.lat},
                        {"lon", u.lon},
                        {"heading", u.heading},
                        {"turn_radius", u.radius}});
    plane_uavs.push_back(
        {{"id", u.id}, {"x", p.x}, {"y", p.y}, {"heading", p.heading}, {"turn_radius", u.radius}});
  }
  const Twin d = destinations(0, 6);
  return {{{"mission", "geo"},
           {"frame", "wgs84"},
           {"origin", {{"lat", kOrigin.lat}, {"lon", kOrigin.lon}}},
           {"uavs", geo_uavs},
           {"destinations", d.geo}},
          {{"mission", "plane"}, {"uavs", plane_uavs}, {"destinations", d.plane}}};
}

// routes.get of both agree: the same sequences and lengths, the same cost
// and bound, arrival headings in degrees at the point each leg ends.
void check_twins(Service& s) {
  const GeoFrame f(kOrigin);
  const json g = call(s, "routes.get", {{"mission", "geo"}}).at("result");
  const json p = call(s, "routes.get", {{"mission", "plane"}}).at("result");
  CHECK(g.at("frame") == "wgs84");
  CHECK(g.at("origin").at("lat") == kOrigin.lat);
  CHECK_FALSE(p.contains("frame"));
  CHECK(g.at("cost").get<double>() == Approx(p.at("cost").get<double>()).epsilon(1e-9));
  CHECK(g.at("lower_bound").get<double>() ==
        Approx(p.at("lower_bound").get<double>()).epsilon(1e-9));
  REQUIRE(g.at("routes").size() == p.at("routes").size());
  for (std::size_t i = 0; i < g.at("routes").size(); ++i) {
    const json& gr = g.at("routes")[i];
    const json& pr = p.at("routes")[i];
    CHECK(gr.at("uav") == pr.at("uav"));
    CHECK(gr.at("sequence") == pr.at("sequence"));
    CHECK(gr.at("length").get<double>() == Approx(pr.at("length").get<double>()).epsilon(1e-9));
    REQUIRE(gr.at("legs").size() == pr.at("legs").size());
    for (std::size_t k = 0; k < gr.at("legs").size(); ++k) {
      const double degrees = gr.at("legs")[k].at("arrival_heading");
      CHECK(degrees >= 0.0);
      CHECK(degrees < 360.0);
      // Back to the plane where the leg ends, the twin's heading.
      const std::string to = gr.at("legs")[k].at("to");
      if (to == "home") continue;
      const std::size_t i_point = std::stoul(to.substr(1));
      const double radians = f.heading_to_plane(kPoints[i_point], degrees);
      const double twin = pr.at("legs")[k].at("arrival_heading");
      CHECK(std::remainder(radians - twin, 2 * std::numbers::pi) == Approx(0.0).margin(1e-9));
    }
  }
}

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("uavroute-test-geo-" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("geo mission: plans as its planar twin and answers in degrees", "[server][geo]") {
  Service s(nullptr);
  const Twin create = create_twin();
  REQUIRE(call(s, "mission.create", create.geo).contains("result"));
  REQUIRE(call(s, "mission.create", create.plane).contains("result"));
  check_twins(s);

  const auto sub = std::make_shared<Collector>();
  REQUIRE(call(s, "mission.subscribe", {{"mission", "geo"}}, sub).contains("result"));
  const Twin more = destinations(6, 8);
  call(s, "destinations.add", {{"mission", "geo"}, {"destinations", more.geo}});
  call(s, "destinations.add", {{"mission", "plane"}, {"destinations", more.plane}});
  check_twins(s);
  // The notification speaks the mission's frame too: the same headings as
  // routes.get's for the routes it carries.
  REQUIRE_FALSE(sub->lines.empty());
  const json note = sub->lines.back().at("params");
  CHECK(note.at("frame") == "wgs84");
  const json served = call(s, "routes.get", {{"mission", "geo"}}).at("result");
  for (const json& r : note.at("routes")) {
    for (const json& mine : served.at("routes"))
      if (mine.at("uav") == r.at("uav")) CHECK(mine.at("legs") == r.at("legs"));
  }

  // mission.map of a wgs84 mission: in lon/lat, the UAVs where they were
  // given (to 1e-9 degrees, 0.1 mm).
  const json view = call(s, "mission.map", {{"mission", "geo"}}).at("result");
  CHECK(view.at("frame") == "wgs84");
  for (const json& u : view.at("uavs")) {
    const auto given = std::find_if(std::begin(kUavs), std::end(kUavs),
                                    [&](const GeoUav& g) { return u.at("id") == g.id; });
    REQUIRE(given != std::end(kUavs));
    CHECK(u.at("at")[0].get<double>() == Approx(given->lon).margin(1e-9));
    CHECK(u.at("at")[1].get<double>() == Approx(given->lat).margin(1e-9));
    CHECK(u.at("heading").get<double>() == Approx(given->heading).margin(1e-9));
  }

  // heron flies to p2 and reports it visited, heading 135° (south-east).
  const GeoFrame f(kOrigin);
  const Pose moved = f.pose_to_plane(kPoints[2], 135.0, "uav");
  call(s, "uavs.update",
       {{"mission", "geo"},
        {"uav",
         {{"id", "heron"}, {"lat", kPoints[2].lat}, {"lon", kPoints[2].lon}, {"heading", 135}}},
        {"visited", {"p2"}}});
  call(s, "uavs.update",
       {{"mission", "plane"},
        {"uav", {{"id", "heron"}, {"x", moved.x}, {"y", moved.y}, {"heading", moved.heading}}},
        {"visited", {"p2"}}});
  check_twins(s);

  const Pose home = f.pose_to_plane({47.40, 8.54}, 90.0, "home");
  call(s, "uavs.set_home",
       {{"mission", "geo"},
        {"id", "osprey"},
        {"home", {{"lat", 47.40}, {"lon", 8.54}, {"heading", 90}}}});
  call(s, "uavs.set_home",
       {{"mission", "plane"},
        {"id", "osprey"},
        {"home", {{"x", home.x}, {"y", home.y}, {"heading", home.heading}}}});
  check_twins(s);

  const json list = call(s, "mission.list", json::object()).at("result").at("missions");
  for (const json& m : list)
    CHECK(m.value("frame", "plane") == (m.at("mission") == "geo" ? "wgs84" : "plane"));
}

TEST_CASE("geo mission: out-of-range values name the field and change nothing", "[server][geo]") {
  Service s(nullptr);
  REQUIRE(call(s, "mission.create", create_twin().geo).contains("result"));
  const json before = call(s, "routes.get", {{"mission", "geo"}}).at("result");
  const auto refused = [&](const std::string& method, const json& params,
                           const std::string& field) {
    const json r = call(s, method, params);
    REQUIRE(r.contains("error"));
    CHECK(r.at("error").at("code") == protocol::kInvalidParams);
    CHECK(r.at("error").at("data").at("field") == field);
  };
  refused("destinations.add",
          {{"mission", "geo"}, {"destinations", {{{"id", "n"}, {"lat", 91}, {"lon", 8.5}}}}},
          "destinations[0].lat");
  refused("destinations.add",
          {{"mission", "geo"}, {"destinations", {{{"id", "n"}, {"lat", 47.4}, {"lon", -181}}}}},
          "destinations[0].lon");
  refused("destinations.add",
          {{"mission", "geo"}, {"destinations", {{{"id", "n"}, {"x", 10}, {"y", 20}}}}},
          "destinations[0].x");
  // 2,000 km from the origin: beyond the projection's limit.
  refused("destinations.add",
          {{"mission", "geo"}, {"destinations", {{{"id", "n"}, {"lat", 30.0}, {"lon", 8.5}}}}},
          "destinations[0]");
  refused("uavs.update",
          {{"mission", "geo"},
           {"uav", {{"id", "heron"}, {"lat", 47.4}, {"lon", 8.6}, {"heading", 400}}}},
          "uav.heading");
  refused("uavs.update",
          {{"mission", "geo"}, {"uav", {{"id", "heron"}, {"lat", 47.4}, {"lon", 8.6}}}},
          "uav.heading");
  refused("uavs.set_home",
          {{"mission", "geo"}, {"id", "heron"}, {"home", {{"lat", -90.5}, {"lon", 8.6}}}},
          "home.lat");
  refused("uavs.add",
          {{"mission", "geo"}, {"uav", {{"id", "new"}, {"lat", 47.4}, {"lon", "east"}}}},
          "uav.lon");
  refused("mission.create", {{"mission", "other"}, {"frame", "wgs84"}, {"uavs", json::array()}},
          "origin");
  refused("mission.create",
          {{"mission", "other"},
           {"frame", "wgs84"},
           {"origin", {{"lat", 47}, {"lon", 200}}},
           {"uavs", json::array()}},
          "origin.lon");
  refused("mission.create", {{"mission", "other"}, {"frame", "mercator"}, {"uavs", json::array()}},
          "frame");
  // A planar mission refuses lat/lon, saying why.
  call(s, "mission.create", {{"mission", "flat"}, {"uavs", json::array()}});
  refused("destinations.add",
          {{"mission", "flat"}, {"destinations", {{{"id", "n"}, {"lat", 47.4}, {"lon", 8.5}}}}},
          "destinations[0].lat");
  CHECK(call(s, "routes.get", {{"mission", "geo"}}).at("result") == before);
  CHECK(call(s, "routes.get", {{"mission", "other"}}).at("error").at("code") ==
        protocol::kUnknownMission);
}

TEST_CASE("geo mission: the frame survives a restart, from the log and from a snapshot",
          "[server][geo][store]") {
  for (const std::uint64_t snapshot_every : {1000u, 2u}) {
    const std::string dir = temp_dir();
    Service::Options options;
    options.snapshot_every = snapshot_every;
    json expected;
    {
      SqliteStore store(dir, false);
      Service s(&store, options);
      const Twin create = create_twin();
      REQUIRE(call(s, "mission.create", create.geo).contains("result"));
      call(s, "destinations.add", {{"mission", "geo"}, {"destinations", destinations(6, 8).geo}});
      call(s, "uavs.update",
           {{"mission", "geo"},
            {"uav", {{"id", "swallow"}, {"lat", 47.43}, {"lon", 8.6}, {"heading", 200}}}});
      call(s, "destinations.remove", {{"mission", "geo"}, {"ids", {"p4"}}});
      expected = call(s, "routes.get", {{"mission", "geo"}}).at("result");
    }
    SqliteStore store(dir, false);
    Service s(&store, options);
    s.open_store();
    REQUIRE(s.restore_all().size() == 1);
    const json got = call(s, "routes.get", {{"mission", "geo"}}).at("result");
    CHECK(got.at("frame") == "wgs84");
    CHECK(got.at("origin") == expected.at("origin"));
    // Still read in degrees: a change in lat/lon is taken after the restart.
    const json added = call(
        s, "destinations.add",
        {{"mission", "geo"}, {"destinations", {{{"id", "late"}, {"lat", 47.38}, {"lon", 8.55}}}}});
    CHECK(added.contains("result"));
    std::filesystem::remove_all(dir);
  }
}

TEST_CASE("geo mission: the store's records keep the origin, checked when read",
          "[server][geo][store]") {
  CreateMission c;
  Uav u;
  u.id = "u";
  u.pose = {1, 2, 0.5};
  u.turn_radius = 30;
  c.uavs.push_back(u);
  c.destinations.push_back({"d", {100, 200}});
  const Bytes planar = encode_command(c);
  c.origin = LatLon{47.3769, 8.5417};
  const Bytes geo = encode_command(c);
  // The frame is the last member: 0 for the plane, the mark and lat/lon.
  REQUIRE(geo.size() == planar.size() + 16);
  CHECK(planar.back() == 0);
  CHECK(std::equal(planar.begin(), planar.end() - 1, geo.begin()));
  const Command back = decode_command(geo);
  REQUIRE(std::get<CreateMission>(back).origin == c.origin);
  CHECK_FALSE(std::get<CreateMission>(decode_command(planar)).origin);
  // An origin out of range, or a stray byte after the destinations, is refused.
  Bytes bad = geo;
  const double lat = 95.0;
  std::memcpy(bad.data() + planar.size(), &lat, 8);
  CHECK_THROWS_AS(decode_command(bad), DecodeError);
  Bytes stray = planar;
  stray.back() = 0x01;  // neither the plane nor the mark
  CHECK_THROWS_AS(decode_command(stray), DecodeError);
  // A geographic record cut before its origin is no planar one.
  CHECK_THROWS_AS(
      decode_command(Bytes(geo.begin(), geo.begin() + static_cast<long>(planar.size()))),
      DecodeError);
  // Bodies of formats 1 (no frame) and 2 (a frame, no fleet fields) are
  // decoded by the fleet's codec test (fleet_mission_test.cpp).

  MissionSnapshot snap;
  snap.version = 4;
  snap.origin = LatLon{-33.86, 151.21};
  CHECK(decode_snapshot(encode_snapshot(snap)).origin == snap.origin);
  snap.origin.reset();
  CHECK_FALSE(decode_snapshot(encode_snapshot(snap)).origin);
}
