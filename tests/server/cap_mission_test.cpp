// Capped missions (max_uavs) through JSON-RPC: mission.create with a cap,
// the answers that show it, bad caps named and nothing created, the record
// format (format 4's create tag and snapshot section; format 3 bodies still
// read), and a restart (with and without snapshots) rebuilding the same
// certificate.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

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

json capped_create(json max_uavs) {
  json uavs = json::array(), dests = json::array();
  for (int i = 0; i < 6; ++i)
    uavs.push_back({{"id", "u" + std::to_string(i)},
                    {"x", 400 * (i % 3)},
                    {"y", 600 * (i / 3)},
                    {"heading", 0},
                    {"turn_radius", 25}});
  for (int i = 0; i < 40; ++i)
    dests.push_back(
        {{"id", "d" + std::to_string(i)}, {"x", (i * 97) % 1000}, {"y", (i * 61) % 800}});
  return {{"mission", "c"}, {"uavs", uavs}, {"destinations", dests}, {"max_uavs", max_uavs}};
}

std::size_t flying(const json& routes) {
  std::size_t n = 0;
  for (const json& r : routes["routes"])
    n += r["sequence"].empty() ? 0 : 1;
  return n;
}

std::string temp_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("uavroute-cap-" + tag + "-" + std::to_string(std::random_device{}()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

}  // namespace

TEST_CASE("capped mission over JSON-RPC: the cap is kept and shown", "[server][cap]") {
  Service s(nullptr);
  REQUIRE(call(s, "mission.create", capped_create(2)).contains("result"));
  json r = call(s, "routes.get", {{"mission", "c"}})["result"];
  CHECK(r["max_uavs"] == 2);
  CHECK(r["flying"].get<std::size_t>() == flying(r));
  CHECK(flying(r) <= 2);
  const json listed = call(s, "mission.list", json::object())["result"]["missions"][0];
  CHECK(listed["max_uavs"] == 2);
  CHECK(listed["flying"] == flying(r));  // as docs/protocol.md promises
  call(s, "destinations.add",
       {{"mission", "c"}, {"destinations", {{{"id", "far"}, {"x", 5000}, {"y", 5000}}}}});
  call(s, "uavs.remove", {{"mission", "c"}, {"id", "u0"}});
  call(s, "mission.improve", {{"mission", "c"}, {"budget_ms", 20}});
  r = call(s, "routes.get", {{"mission", "c"}})["result"];
  CHECK(flying(r) <= 2);
  const json v = call(s, "mission.verify", {{"mission", "c"}})["result"];
  CHECK(v["ok"] == true);
  CHECK(v["capped"] == true);
  CHECK(v["within_cap"] == true);
  // Both weight checks, each in its own field: the MVA forest's and CT's.
  CHECK(v["forest_weight_match"] == true);
  CHECK(v["ct_weight_match"] == true);
  CHECK(v["weight_match"] == true);
  CHECK(v["forest_weight"].get<double>() ==
        Approx(v["forest_rebuilt_weight"].get<double>()).epsilon(1e-9));
  CHECK(v["forest_weight"].get<double>() <= v["incremental_weight"].get<double>() + 1e-6);
  CHECK(v["served_cost"].get<double>() <= v["mva_cost"].get<double>() + 1e-6);
  // A mission without a cap shows none.
  REQUIRE(call(s, "mission.create", {{"mission", "plain"}}).contains("result"));
  CHECK_FALSE(call(s, "routes.get", {{"mission", "plain"}})["result"].contains("max_uavs"));
}

TEST_CASE("capped mission over JSON-RPC: bad caps name max_uavs and create nothing",
          "[server][cap][errors]") {
  Service s(nullptr);
  for (const json& bad : {json(0), json(-1), json(1e9), json(10001), json(1.5), json("3"),
                          json(nullptr), json::array()}) {
    const json reply = call(s, "mission.create", capped_create(bad));
    INFO(reply.dump());
    REQUIRE(reply.contains("error"));
    CHECK(reply["error"]["code"] == -32602);
    CHECK(reply["error"]["data"]["field"] == "max_uavs");
  }
  json landing = capped_create(2);
  landing["terminals"] = json::array();
  for (int i = 0; i < 6; ++i)
    landing["terminals"].push_back({{"id", "t" + std::to_string(i)}, {"x", i}, {"y", 900}});
  const json reply = call(s, "mission.create", landing);
  REQUIRE(reply.contains("error"));
  CHECK(reply["error"]["data"]["field"] == "max_uavs");
  CHECK(call(s, "mission.list", json::object())["result"]["missions"].empty());
}

TEST_CASE("capped mission: the record format keeps the cap, and reads format 3",
          "[server][cap][store]") {
  CreateMission c;
  c.uavs = {Uav{"u", {1, 2, 3}, 10.0, 0.0, std::nullopt}};
  c.destinations = {Destination{"d", {4, 5}}};
  c.max_uavs = 7;
  const Bytes body = encode_command(c);
  CHECK(body[0] == 4);
  CHECK(body[1] == 12);  // the capped create's tag
  const auto back = std::get<CreateMission>(decode_command(body));
  CHECK(back.max_uavs == std::size_t{7});
  CHECK(protocol::command_to_json(back) == protocol::command_to_json(c));
  CHECK(protocol::command_to_json(back)["max_uavs"] == 7);
  // Format 3 (before the cap): a plain create reads as before; the capped
  // tag is unknown there.
  CreateMission plain = c;
  plain.max_uavs.reset();
  Bytes old = encode_command(plain);
  old[0] = 3;
  CHECK_FALSE(std::get<CreateMission>(decode_command(old)).max_uavs);
  Bytes old_capped = body;
  old_capped[0] = 3;
  CHECK_THROWS_AS(decode_command(old_capped), DecodeError);
  // A cap out of range is refused when read (a damaged body).
  Bytes zero = body;
  const std::size_t at = zero.size() - 5;  // u32 max_uavs, then the frame byte
  zero[at] = 0;
  CHECK_THROWS_AS(decode_command(zero), DecodeError);
  // Snapshots: the cap's section after the frame; format 3 has none.
  MissionSnapshot snap;
  snap.version = 9;
  snap.max_uavs = 3;
  const Bytes sb = encode_snapshot(snap);
  CHECK(decode_snapshot(sb).max_uavs == std::size_t{3});
  CHECK(encode_snapshot(decode_snapshot(sb)) == sb);
  Bytes sb3 = sb;
  sb3[0] = 3;
  CHECK_THROWS_AS(decode_snapshot(sb3), DecodeError);
  MissionSnapshot none;
  Bytes nb = encode_snapshot(none);
  nb[0] = 3;
  CHECK_FALSE(decode_snapshot(nb).max_uavs);
}

TEST_CASE("capped mission: a restart rebuilds the same certificate and the cap",
          "[server][cap][store]") {
  for (const std::uint64_t snapshot_every : {1000u, 7u}) {
    const std::string dir = temp_dir("restart");
    Service::Options o;
    o.snapshot_every = snapshot_every;
    json before;
    {
      SqliteStore store(dir, false);
      Service s(&store, o);
      REQUIRE(call(s, "mission.create", capped_create(3)).contains("result"));
      std::mt19937_64 rng(3);
      std::uniform_real_distribution<double> xy(0, 1500);
      for (int i = 0; i < 25; ++i) {
        call(s, "destinations.add",
             {{"mission", "c"},
              {"destinations",
               {{{"id", "x" + std::to_string(i)}, {"x", xy(rng)}, {"y", xy(rng)}}}}});
        call(s, "uavs.update",
             {{"mission", "c"},
              {"uav", {{"id", "u1"}, {"x", xy(rng)}, {"y", xy(rng)}, {"heading", 0.3}}},
              {"visited", i % 4 == 0 ? json::array({"d" + std::to_string(i)}) : json::array()}});
      }
      call(s, "uavs.add",
           {{"mission", "c"}, {"uav", {{"id", "late"}, {"x", 700}, {"y", 700}, {"heading", 0}}}});
      before = call(s, "routes.get", {{"mission", "c"}})["result"];
    }
    SqliteStore store(dir, false);
    Service s(&store, o);
    s.open_store();
    const auto reports = s.restore_all();
    REQUIRE(reports.size() == 1);
    CHECK(reports[0].ok);
    const json after = call(s, "routes.get", {{"mission", "c"}})["result"];
    CHECK(after["max_uavs"] == 3);
    CHECK(flying(after) <= 3);
    CHECK(after["lower_bound"].get<double>() ==
          Approx(before["lower_bound"].get<double>()).epsilon(1e-9));
    const json v = call(s, "mission.verify", {{"mission", "c"}})["result"];
    CHECK(v["ok"] == true);
    CHECK(v["within_cap"] == true);
    std::filesystem::remove_all(dir);
  }
}
