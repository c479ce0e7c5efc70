// Live missions with the fleet's fields through JSON-RPC: mission.create
// with an objective, speeds, ranges and priorities; uavs.update with the
// remaining range; mission.set_objective; bad values named and nothing
// changed; the record format keeping every field (and reading formats 1, 2);
// a restart (with and without a snapshot) serving the same mission.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <random>
#include <set>

#include "server/protocol/errors.hpp"
#include "server/protocol/values_json.hpp"
#include "server/request_handler.hpp"
#include "server/service.hpp"
#include "server/store/record_codec.hpp"
#include "server/store/sqlite_store.hpp"
#include "tests/server/service_call.hpp"

using namespace uavroute;
using namespace uavroute::server;
using namespace uavroute::server::test;
using nlohmann::json;

namespace {

json fleet_create() {
  return json::parse(R"({
    "mission": "f", "objective": "makespan",
    "uavs": [{"id": "a", "x": 0, "y": 0, "heading": 0, "speed": 2, "max_length": 3000},
             {"id": "b", "x": 1000, "y": 0, "heading": 0, "turn_radius": 20, "max_length": 2500},
             {"id": "c", "x": 0, "y": 1000, "heading": 0}],
    "destinations": [{"id": "d1", "x": 100, "y": 100, "priority": 3},
                     {"id": "d2", "x": 900, "y": 200},
                     {"id": "d3", "x": 200, "y": 800, "priority": 0},
                     {"id": "d4", "x": 5000, "y": 5000}]})");
}

std::string field_of(const json& reply) {
  REQUIRE(reply.contains("error"));
  return reply["error"]["data"]["field"].get<std::string>();
}

std::string temp_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("uavroute-fleet-" + tag + "-" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

// Served routes within their ranges, every destination once (served or
// unassigned), the objective's figures consistent.
void check_routes(const json& r, const std::set<std::string>& destinations,
                  const std::map<std::string, double>& ranges) {
  std::multiset<std::string> seen;
  double longest = 0.0;
  for (const json& route : r["routes"]) {
    for (const json& d : route["sequence"])
      seen.insert(d.get<std::string>());
    const auto range = ranges.find(route["uav"]);
    if (range != ranges.end() && !route.value("range_short", false)) {
      CHECK(route["length"].get<double>() <= range->second);
    }
    longest = std::max(longest, route["time"].get<double>());
  }
  for (const json& u : r["unassigned"]) {
    CHECK(u["reason"] == "range");
    seen.insert(u["id"].get<std::string>());
  }
  CHECK(std::set<std::string>(seen.begin(), seen.end()) == destinations);
  CHECK(seen.size() == destinations.size());
  if (r["objective"] == "makespan") CHECK(r["cost"].get<double>() == Approx(longest));
  CHECK(r["lower_bound"].get<double>() <= r["cost"].get<double>() + 1e-9);
}

}  // namespace

TEST_CASE("fleet mission over JSON-RPC: fields, range reports and the objective",
          "[server][fleet]") {
  Service s(nullptr);
  REQUIRE(call(s, "mission.create", fleet_create()).contains("result"));
  json r = call(s, "routes.get", {{"mission", "f"}})["result"];
  CHECK(r["objective"] == "makespan");
  // d4 is beyond every range's round trip, and c (no range) takes it.
  check_routes(r, {"d1", "d2", "d3", "d4"}, {{"a", 3000.0}, {"b", 2500.0}});
  for (const json& route : r["routes"]) {
    if (route["uav"] == "a")
      CHECK(route["time"].get<double>() == Approx(route["length"].get<double>() / 2));
  }
  // b reports a range shorter than its way home: range_short, straight home.
  call(s, "uavs.set_home",
       {{"mission", "f"}, {"id", "b"}, {"home", {{"x", 0}, {"y", 0}, {"heading", 0}}}});
  REQUIRE(call(s, "uavs.update",
               {{"mission", "f"},
                {"uav", {{"id", "b"}, {"x", 1000}, {"y", 0}, {"heading", 0}, {"max_length", 400}}}})
              .contains("result"));
  r = call(s, "routes.get", {{"mission", "f"}, {"uavs", {"b"}}})["result"];
  CHECK(r["routes"][0]["range_short"] == true);
  CHECK(r["routes"][0]["sequence"].empty());
  // The objective changes; the verification holds at every step.
  REQUIRE(call(s, "mission.set_objective", {{"mission", "f"}, {"objective", "total"}})
              .contains("result"));
  CHECK(call(s, "routes.get", {{"mission", "f"}})["result"]["objective"] == "total");
  const json v = call(s, "mission.verify", {{"mission", "f"}})["result"];
  CHECK(v["ok"] == true);
  CHECK(v["within_ranges"] == true);
}

TEST_CASE("fleet mission over JSON-RPC: bad values name the field and change nothing",
          "[server][fleet][errors]") {
  Service s(nullptr);
  const auto with = [](const char* path, json value) {
    json j = fleet_create();
    j[json::json_pointer(path)] = value;
    return j;
  };
  for (const json& bad : {json(0), json(-1), json(1e9), json("fast")})
    CHECK(field_of(call(s, "mission.create", with("/uavs/0/speed", bad))) == "uavs[0].speed");
  for (const json& bad : {json(-1), json(1e300), json(nullptr)})
    CHECK(field_of(call(s, "mission.create", with("/uavs/1/max_length", bad))) ==
          "uavs[1].max_length");
  for (const json& bad : {json(-1), json(1.5), json(2e6)})
    CHECK(field_of(call(s, "mission.create", with("/destinations/0/priority", bad))) ==
          "destinations[0].priority");
  CHECK(field_of(call(s, "mission.create", with("/objective", "fastest"))) == "objective");
  CHECK(field_of(call(s, "mission.create", with("/uavs/0/endurance", 5))) == "uavs[0].endurance");
  CHECK(call(s, "mission.list", json::object())["result"]["missions"].empty());
  REQUIRE(call(s, "mission.create", fleet_create()).contains("result"));
  const json before = call(s, "routes.get", {{"mission", "f"}})["result"];
  const json update = {{"mission", "f"},
                       {"uav", {{"id", "a"}, {"x", 5}, {"y", 5}, {"heading", 0}}}};
  for (const json& bad : {json(-1), json("full"), json(1e300)}) {
    json u = update;
    u["uav"]["max_length"] = bad;
    CHECK(field_of(call(s, "uavs.update", u)) == "uav.max_length");
  }
  CHECK(field_of(call(s, "mission.set_objective", {{"mission", "f"}, {"objective", "fast"}})) ==
        "objective");
  CHECK(field_of(call(s, "mission.set_objective", {{"mission", "f"}})) == "objective");
  CHECK(call(s, "routes.get", {{"mission", "f"}})["result"] == before);
}

TEST_CASE("fleet mission: the record format keeps every field, and reads formats 1 and 2",
          "[server][fleet][store]") {
  Uav u{"u", {1, 2, 3}, 10.0, 0.0, std::nullopt};
  u.speed = 3.5;
  u.max_length = 1234.5;
  Destination d{"d", {4, 5}};
  d.priority = 7;
  const std::vector<Command> commands = {CreateMission{{u}, {d}, ObjectiveKind::makespan},
                                         AddDestinations{{d}},
                                         AddUav{u},
                                         UpdateUav{"u", {1, 2, 3}, {"d"}, 55.5},
                                         UpdateUav{"u", {1, 2, 3}, {}, std::nullopt},
                                         SetObjective{ObjectiveKind::makespan}};
  for (const Command& c : commands) {
    const Bytes body = encode_command(c);
    CHECK(encode_command(decode_command(body)) == body);
    CHECK(protocol::command_to_json(decode_command(body)) == protocol::command_to_json(c));
  }
  // Format 1 (before the fleet's fields): an update without a range, a
  // creation whose UAV and destination read with the defaults.
  const auto str = [](Bytes& b, const std::string& s) {
    for (int i = 0; i < 4; ++i)
      b.push_back(static_cast<std::uint8_t>(s.size() >> (8 * i)));
    b.insert(b.end(), s.begin(), s.end());
  };
  const auto zeros = [](Bytes& b, std::size_t n) { b.insert(b.end(), n, 0); };
  Bytes update = {1, 6};
  str(update, "u");
  zeros(update, 24 + 4);  // the pose, no visited
  const auto old = std::get<UpdateUav>(decode_command(update));
  CHECK_FALSE(old.max_length);
  Bytes create = {1, 1, 1, 0, 0, 0};
  str(create, "u");
  zeros(create, 24 + 8 + 1);  // pose, radius, no home
  create.insert(create.end(), {1, 0, 0, 0});
  str(create, "d");
  zeros(create, 16);
  const auto c = std::get<CreateMission>(decode_command(create));
  CHECK(c.uavs[0].speed == 1.0);
  CHECK_FALSE(c.uavs[0].max_length);
  CHECK(c.destinations[0].priority == 1);
  CHECK(c.objective == ObjectiveKind::total);
  CHECK_FALSE(c.origin);
  CHECK_THROWS_AS(decode_command(Bytes{1, 8, 1}), DecodeError);  // no set_objective in format 1
  // Format 2 (frames, before the fleet's fields): the same body closed by
  // the frame, here a WGS84 origin; the fleet's fields at their defaults.
  Bytes framed = create;
  framed[0] = 2;
  framed.push_back(0x6f);
  for (const double deg : {47.3769, 8.5417}) {
    std::uint8_t raw[8];
    std::memcpy(raw, &deg, 8);
    framed.insert(framed.end(), raw, raw + 8);
  }
  const auto c2 = std::get<CreateMission>(decode_command(framed));
  REQUIRE(c2.origin);
  CHECK(c2.origin->lat == 47.3769);
  CHECK(c2.uavs[0].speed == 1.0);
  CHECK(c2.destinations[0].priority == 1);
  CHECK(c2.objective == ObjectiveKind::total);
  Bytes unframed = create;
  unframed[0] = 2;  // a format 2 create record must end with its frame
  CHECK_THROWS_AS(decode_command(unframed), DecodeError);
  CHECK_THROWS_AS(decode_command(Bytes{2, 8, 1}), DecodeError);  // nor in format 2
  Bytes later = encode_command(SetObjective{ObjectiveKind::total});
  later[0] = kRecordFormat + 1;
  CHECK_THROWS_AS(decode_command(later), DecodeError);
}

TEST_CASE("fleet mission: objective, speeds, ranges and priorities survive a restart",
          "[server][fleet][store]") {
  for (const std::uint64_t snapshot_every : {1000u, 7u}) {
    const std::string dir = temp_dir("restart");
    Service::Options o;
    o.snapshot_every = snapshot_every;
    json before;
    std::set<std::string> destinations{"d1", "d2", "d3", "d4"};
    {
      SqliteStore store(dir, false);
      Service s(&store, o);
      call(s, "mission.create", fleet_create());
      std::mt19937_64 rng(11);
      std::uniform_real_distribution<double> c(0, 1000);
      double range = 3000;
      for (int i = 0; i < 30; ++i) {
        const std::string id = "x" + std::to_string(i);
        destinations.insert(id);
        call(s, "destinations.add",
             {{"mission", "f"},
              {"destinations", {{{"id", id}, {"x", c(rng)}, {"y", c(rng)}, {"priority", i % 3}}}}});
        range -= 60;
        call(s, "uavs.update",
             {{"mission", "f"},
              {"uav",
               {{"id", "a"}, {"x", 2 * i}, {"y", i}, {"heading", 0.3}, {"max_length", range}}}});
      }
      call(s, "mission.set_objective", {{"mission", "f"}, {"objective", "total"}});
      call(s, "mission.set_objective", {{"mission", "f"}, {"objective", "makespan"}});
      before = call(s, "routes.get", {{"mission", "f"}})["result"];
    }
    SqliteStore store(dir, false);
    Service s(&store, o);
    s.open_store();
    const auto reports = s.restore_all();
    REQUIRE(reports.size() == 1);
    CHECK(reports[0].ok);
    const json after = call(s, "routes.get", {{"mission", "f"}})["result"];
    CHECK(after["version"] == before["version"].get<std::uint64_t>() + 1);
    CHECK(after["objective"] == "makespan");
    // The last reported range and the speeds are back: routes keep them.
    check_routes(after, destinations, {{"a", 3000.0 - 30 * 60}, {"b", 2500.0}});
    for (const json& route : after["routes"]) {
      if (route["uav"] == "a")
        CHECK(route["time"].get<double>() == Approx(route["length"].get<double>() / 2));
    }
    CHECK(call(s, "mission.verify", {{"mission", "f"}})["result"]["ok"] == true);
    std::filesystem::remove_all(dir);
  }
}
