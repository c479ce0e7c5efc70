// End to end: uavrouted started on a free port, driven through the C++
// client and raw lines; crash with kill -9 and restart; concurrent clients.
#include <catch2/catch.hpp>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include "clients/client/client.hpp"

extern char** environ;

using nlohmann::json;
using uavroute::client::Client;
using uavroute::client::RpcError;

namespace {

// A uavrouted child process on 127.0.0.1 with a port of its own choosing.
class ServerProcess {
 public:
  explicit ServerProcess(const std::string& data) {
    int out[2];
    REQUIRE(pipe(out) == 0);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    const std::string bin = UAVROUTED_BIN;
    std::vector<std::string> args = {bin,  "--listen",    "127.0.0.1:0", "--data",
                                     data, "--log-level", "warn",        "--no-fsync"};
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    REQUIRE(posix_spawn(&pid_, bin.c_str(), &actions, nullptr, argv.data(), environ) == 0);
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    std::string line;
    char c;
    while (read(out[0], &c, 1) == 1 && c != '\n')
      line.push_back(c);
    close(out[0]);
    REQUIRE(line.rfind("listening on ", 0) == 0);
    address_ = line.substr(13);
  }
  ~ServerProcess() { stop(SIGTERM); }
  void stop(int sig) {
    if (pid_ <= 0) return;
    kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  const std::string& address() const { return address_; }

 private:
  pid_t pid_ = -1;
  std::string address_;
};

std::string temp_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("uavroute-e2e-" + tag + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

// After a restart a stored mission answers "restoring" (-32011) until its
// log is replayed; this waits until it answers.
json call_when_restored(Client& c, const std::string& method, const json& params) {
  // A bound against a restore that never ends, not a measure of its speed.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  for (;;) {
    try {
      return c.call(method, params);
    } catch (const RpcError& e) {
      if (e.code() != -32011 || std::chrono::steady_clock::now() > deadline) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
}

std::set<std::string> destinations_in_routes(const json& routes) {
  std::set<std::string> out;
  for (const auto& r : routes) {
    for (const auto& d : r["sequence"])
      out.insert(d.get<std::string>());
  }
  return out;
}

}  // namespace

TEST_CASE("e2e: the demo scenario, then verify", "[e2e]") {
  const std::string dir = temp_dir("demo");
  ServerProcess server(dir);
  Client c(server.address());
  Client watcher(server.address());
  std::ifstream in(std::string(UAVROUTE_SOURCE_DIR) + "/scenarios/demo.jsonl");
  REQUIRE(in.good());
  std::string line;
  int applied = 0;
  std::set<std::string> expected;
  bool subscribed = false;
  while (std::getline(in, line)) {
    json step = json::parse(line);
    json params = step["params"];
    params["mission"] = "demo";
    c.call(step["method"], params);
    ++applied;
    if (!subscribed) {
      watcher.call("mission.subscribe", {{"mission", "demo"}});
      subscribed = true;
    }
    if (step["method"] == "destinations.add") {
      for (const auto& d : params["destinations"])
        expected.insert(d["id"].get<std::string>());
    } else if (step["method"] == "destinations.remove") {
      for (const auto& id : params["ids"])
        expected.erase(id.get<std::string>());
    } else if (step["method"] == "uavs.update") {
      for (const auto& id : params["visited"])
        expected.erase(id.get<std::string>());
    }
  }
  CHECK(applied > 150);
  const json routes = c.call("routes.get", {{"mission", "demo"}});
  CHECK(destinations_in_routes(routes["routes"]) == expected);
  CHECK(routes["cost"].get<double>() >= routes["lower_bound"].get<double>());
  const json report = c.call("mission.verify", {{"mission", "demo"}});
  CHECK(report["ok"] == true);
  // The watcher saw routes.changed notifications, versions increasing.
  long last = 0;
  int seen = 0;
  while (auto n = watcher.next_notification(std::chrono::milliseconds(200))) {
    REQUIRE((*n)["method"] == "routes.changed");
    const long v = (*n)["params"]["version"];
    CHECK(v > last);
    last = v;
    ++seen;
  }
  CHECK(seen > 100);
  std::filesystem::remove_all(dir);
}

TEST_CASE("e2e: bad input over a raw connection", "[e2e][errors]") {
  const std::string dir = temp_dir("bad");
  ServerProcess server(dir);
  Client c(server.address());
  c.call("mission.create", {{"mission", "m"}, {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}}}}});
  auto code = [&](const std::string& line) {
    return json::parse(c.raw(line))["error"]["code"].get<int>();
  };
  CHECK(code("{oops") == -32700);
  CHECK(
      code(R"({"jsonrpc":"2.0","id":1,"method":"routes.get","params":{"mission":"m","x":NaN}})") ==
      -32700);
  CHECK(code(R"({"id":1,"method":"routes.get"})") == -32600);
  CHECK(code(R"({"jsonrpc":"2.0","id":1,"method":"nope"})") == -32601);
  CHECK(
      code(
          R"({"jsonrpc":"2.0","id":1,"method":"destinations.add","params":{"mission":"m","destinations":[{"id":"d","x":true,"y":0}]}})") ==
      -32602);
  CHECK(code(R"({"jsonrpc":"2.0","id":1,"method":"routes.get","params":{"mission":"other"}})") ==
        -32001);
  CHECK(
      code(
          R"({"jsonrpc":"2.0","id":1,"method":"uavs.add","params":{"mission":"m","uav":{"id":"u","x":1,"y":1}}})") ==
      -32003);
  CHECK(code(std::string(1500000, 'x')) == -32600);  // over the 1 MiB line limit
  // The connection keeps working, and nothing changed.
  const json r = c.call("routes.get", {{"mission", "m"}});
  CHECK(r["version"] == 1);
  CHECK(r["routes"].size() == 1);
  std::filesystem::remove_all(dir);
}

TEST_CASE("e2e: kill -9 during a stream loses nothing acknowledged", "[e2e][durability]") {
  const std::string dir = temp_dir("kill");
  std::set<std::string> acked;
  std::string in_flight;
  {
    ServerProcess server(dir);
    Client c(server.address());
    c.call("mission.create",
           {{"mission", "m"}, {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}, {"turn_radius", 20}}}}});
    std::atomic<bool> stop{false};
    std::atomic<int> acked_count{0};
    std::atomic<bool> client_done{false};
    // The kill comes after some acknowledged adds, however slow the server
    // is (a loaded machine, the sanitizer build), and 300 ms into the stream.
    std::thread killer([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      while (acked_count < 20 && !client_done)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      server.stop(SIGKILL);
      stop = true;
    });
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 5000);
    for (int i = 0; i < 100000 && !stop; ++i) {
      const std::string id = "d" + std::to_string(i);
      in_flight = id;
      try {
        c.call("destinations.add",
               {{"mission", "m"}, {"destinations", {{{"id", id}, {"x", u(rng)}, {"y", u(rng)}}}}});
        acked.insert(id);
        ++acked_count;
      } catch (const std::exception&) {
        break;  // the server died under us
      }
    }
    client_done = true;
    killer.join();
  }
  REQUIRE(acked.size() > 10);
  ServerProcess server(dir);
  Client c(server.address());
  const json r = call_when_restored(c, "routes.get", {{"mission", "m"}});
  std::set<std::string> restored = destinations_in_routes(r["routes"]);
  // Every acknowledged change is there; at most the one in flight besides.
  for (const auto& id : acked)
    REQUIRE(restored.count(id) == 1);
  restored.erase(in_flight);
  std::vector<std::string> extra;
  for (const auto& id : restored) {
    if (!acked.count(id)) extra.push_back(id);
  }
  INFO("in flight " << in_flight << "; restored but never acknowledged: " << extra.size()
                    << (extra.empty() ? "" : " e.g. " + extra.front()));
  CHECK(extra.empty());
  CHECK(c.call("mission.verify", {{"mission", "m"}})["ok"] == true);
  std::filesystem::remove_all(dir);
}

TEST_CASE("e2e: 16 concurrent clients on 4 missions", "[e2e][concurrency]") {
  const std::string dir = temp_dir("conc");
  ServerProcess server(dir);
  {
    Client c(server.address());
    for (int m = 0; m < 4; ++m) {
      c.call("mission.create", {{"mission", "m" + std::to_string(m)},
                                {"uavs",
                                 {{{"id", "a"}, {"x", 0}, {"y", 0}, {"turn_radius", 30}},
                                  {{"id", "b"}, {"x", 900}, {"y", 900}, {"turn_radius", 70}}}}});
    }
  }
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 16; ++t) {
    threads.emplace_back([&, t] {
      try {
        Client c(server.address());
        const std::string mission = "m" + std::to_string(t % 4);
        std::mt19937_64 rng(100 + t);
        std::uniform_real_distribution<double> u(0, 1000);
        std::vector<std::string> mine;
        for (int i = 0; i < 150; ++i) {
          if (mine.empty() || rng() % 3 != 0) {
            const std::string id = "t" + std::to_string(t) + "-" + std::to_string(i);
            c.call("destinations.add",
                   {{"mission", mission},
                    {"destinations", {{{"id", id}, {"x", u(rng)}, {"y", u(rng)}}}}});
            mine.push_back(id);
          } else {
            c.call("destinations.remove", {{"mission", mission}, {"ids", {mine.back()}}});
            mine.pop_back();
          }
          if (i % 25 == 0)
            c.call("uavs.update",
                   {{"mission", mission},
                    {"uav", {{"id", "a"}, {"x", u(rng)}, {"y", u(rng)}, {"heading", 1.0}}}});
        }
      } catch (const std::exception&) {
        failures++;
      }
    });
  }
  for (auto& th : threads)
    th.join();
  CHECK(failures == 0);
  Client c(server.address());
  for (int m = 0; m < 4; ++m) {
    CHECK(c.call("mission.verify", {{"mission", "m" + std::to_string(m)}})["ok"] == true);
  }
  const json stats = c.call("server.stats");
  CHECK(stats["missions"] == 4);
  CHECK(stats["requests"].get<long>() > 16 * 150);
  std::filesystem::remove_all(dir);
}

TEST_CASE("e2e: a subscriber that stops reading cannot stall the server", "[e2e][backpressure]") {
  const std::string dir = temp_dir("slow");
  ServerProcess server(dir);
  Client c(server.address());
  // One UAV with many destinations: every notification carries its route.
  json dests = json::array();
  for (int i = 0; i < 2000; ++i)
    dests.push_back({{"id", "d" + std::to_string(i)}, {"x", i % 50 * 40}, {"y", i / 50 * 40}});
  c.call("mission.create", {{"mission", "m"},
                            {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}, {"turn_radius", 10}}}},
                            {"destinations", dests}});
  // The slow subscriber: subscribes, then never reads again.
  Client slow(server.address());
  slow.call("mission.subscribe", {{"mission", "m"}});
  // The writer is never blocked by the reader: each call is answered within
  // the client's request timeout (5 s), or it throws and the test fails. (Not
  // a bound on the whole stream: that measures the machine, and the
  // sanitizer build is several times slower.)
  for (int i = 0; i < 400; ++i) {
    const std::string id = "x" + std::to_string(i);
    REQUIRE_NOTHROW(
        c.call("destinations.add",
               {{"mission", "m"}, {"destinations", {{{"id", id}, {"x", 5.5 * i}, {"y", -7.0}}}}}));
  }
  // The server dropped the slow connection: its stats say one connection.
  for (int i = 0; i < 50 && c.call("server.stats")["connections"] != 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  CHECK(c.call("server.stats")["connections"] == 1);
  std::filesystem::remove_all(dir);
}
