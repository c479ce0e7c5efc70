#include "tests/server/store_contract.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <random>
#include <set>
#include <thread>

#include "tests/server/service_call.hpp"

namespace uavroute::test {

using server::RestoreReport;
using server::Service;
using server::Store;

json call(Service& s, const std::string& method, const json& params) {
  return server::test::call(s, method, params);
}

void fill(Service& s) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 3000);
  for (const char* name : {"alpha", "bravo", "charlie"}) {
    REQUIRE(call(s, "mission.create",
                 {{"mission", name},
                  {"uavs",
                   {{{"id", "u1"}, {"x", 0}, {"y", 0}, {"turn_radius", 30}},
                    {{"id", "u2"}, {"x", 3000}, {"y", 0}, {"turn_radius", 50}}}}})
                .contains("result"));
    for (int i = 0; i < 100; ++i) {
      call(s, "destinations.add",
           {{"mission", name},
            {"destinations", {{{"id", "d" + std::to_string(i)}, {"x", u(rng)}, {"y", u(rng)}}}}});
      if (i % 7 == 3)
        call(s, "destinations.remove", {{"mission", name}, {"ids", {"d" + std::to_string(i - 2)}}});
      if (i % 13 == 0)
        call(s, "uavs.update",
             {{"mission", name},
              {"uav", {{"id", "u1"}, {"x", u(rng)}, {"y", u(rng)}, {"heading", 1}}}});
    }
  }
}

json restarted(json e) {
  e["version"] = e["version"].get<std::uint64_t>() + 1;
  return e;
}

std::map<std::string, json> restarted(std::map<std::string, json> m) {
  for (auto& [name, e] : m)
    e = restarted(e);
  return m;
}

json essence(Service& s, const std::string& name) {
  const json r = call(s, "routes.get", {{"mission", name}})["result"];
  std::set<std::string> dests;
  for (const auto& route : r["routes"])
    for (const auto& d : route["sequence"])
      dests.insert(d.get<std::string>());
  const json v = call(s, "mission.verify", {{"mission", name}})["result"];
  return {{"version", r["version"]},
          {"destinations", dests},
          {"weight", v["rebuilt_weight"]},
          {"ok", v["ok"]}};
}

std::map<std::string, json> restart(const StoreOpener& open, std::vector<RestoreReport>* reports) {
  const std::unique_ptr<Store> store = open();
  Service s(store.get());
  s.open_store();
  auto r = s.restore_all();
  if (reports) *reports = r;
  std::map<std::string, json> out;
  const json list = call(s, "mission.list", json::object());
  for (const auto& m : list["result"]["missions"])
    out[m["mission"]] = essence(s, m["mission"]);
  return out;
}

void check_restored_mission_is_stored(const StoreOpener& open) {
  std::map<std::string, json> before;
  {
    const std::unique_ptr<Store> store = open();
    Service::Options o;
    o.snapshot_every = 40;
    Service s(store.get(), o);
    fill(s);
    for (const char* name : {"alpha", "bravo", "charlie"})
      before[name] = essence(s, name);
  }
  std::vector<RestoreReport> reports;
  CHECK(restart(open, &reports) == restarted(before));
  REQUIRE(reports.size() == 3);
  for (const auto& r : reports) {
    CHECK(r.ok);
    CHECK(r.replayed <= 40);  // the rest came from the snapshot
  }
}

void check_versions_grow_across_restart(const StoreOpener& open) {
  std::uint64_t served = 0;
  {
    const std::unique_ptr<Store> store = open();
    Service s(store.get());
    fill(s);
    // Improvements publish versions that are not logged.
    for (int i = 0; i < 5; ++i)
      call(s, "mission.improve", {{"mission", "alpha"}, {"budget_ms", 5}});
    served = call(s, "routes.get", {{"mission", "alpha"}})["result"]["version"];
  }
  const std::unique_ptr<Store> store = open();
  Service s(store.get());
  s.open_store();
  s.restore_all();
  CHECK(call(s, "routes.get", {{"mission", "alpha"}})["result"]["version"].get<std::uint64_t>() >
        served);
  const json r =
      call(s, "destinations.add",
           {{"mission", "alpha"}, {"destinations", {{{"id", "new"}, {"x", 1}, {"y", 1}}}}});
  CHECK(r["result"]["version"].get<std::uint64_t>() > served);
}

void check_deleted_mission_stays_deleted(const StoreOpener& open) {
  std::map<std::string, json> live;
  {
    const std::unique_ptr<Store> store = open();
    Service s(store.get());
    std::atomic<bool> stop{false};
    std::vector<std::thread> adders;
    for (int t = 0; t < 3; ++t) {
      adders.emplace_back([&, t] {
        for (int i = 0; !stop; ++i) {
          call(s, "destinations.add",
               {{"mission", "victim"},
                {"destinations",
                 {{{"id", "t" + std::to_string(t) + "-" + std::to_string(i)},
                   {"x", i % 50},
                   {"y", t}}}}});
        }
      });
    }
    for (int round = 0; round < 30; ++round) {
      call(s, "mission.create",
           {{"mission", "victim"}, {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}}}}});
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      call(s, "mission.delete", {{"mission", "victim"}});
    }
    call(s, "mission.create",
         {{"mission", "victim"}, {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}}}}});
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    stop = true;
    for (auto& a : adders)
      a.join();
    live["victim"] = essence(s, "victim");
  }
  // After the restart, exactly what was live: nothing of an earlier
  // incarnation comes back.
  CHECK(restart(open) == restarted(live));
}

}  // namespace uavroute::test
