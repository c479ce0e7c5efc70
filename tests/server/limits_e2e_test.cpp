// End to end, uavrouted's limits and its network failure modes: start-up
// errors, running out of file descriptors, shutdown with clients that stop
// reading, answers larger than the notification backlog, the connection
// limit, timeouts and the output-memory budget.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "clients/client/client.hpp"
#include "tests/server/server_process.hpp"

using nlohmann::json;
using uavroute::client::Client;
using namespace uavroute::test;
using namespace std::chrono_literals;

namespace {

// One UAV and `n` destinations on a grid: every notification and every
// routes.get carries a route with `n` stops (about 100 bytes each).
void create_mission(Client& c, const std::string& name, int n) {
  json dests = json::array();
  for (int i = 0; i < n; ++i)
    dests.push_back({{"id", "d" + std::to_string(i)}, {"x", i % 50 * 40}, {"y", i / 50 * 40}});
  c.call("mission.create", {{"mission", name},
                            {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}, {"turn_radius", 10}}}},
                            {"destinations", dests}});
}

// Adds destination x<i>. While the output budget is spent the server
// answers -32013 and changes nothing; the caller retries, as a client should.
int add_one(Client& c, const std::string& mission, int i) {
  for (int overloaded = 0;; ++overloaded) {
    try {
      c.call("destinations.add",
             {{"mission", mission},
              {"destinations", {{{"id", "x" + std::to_string(i)}, {"x", 5.5 * i}, {"y", -7.0}}}}});
      return overloaded;
    } catch (const uavroute::client::RpcError& e) {
      if (e.code() != -32013 || overloaded > 100) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

const std::string kStats = R"({"jsonrpc":"2.0","id":1,"method":"server.stats"})"
                           "\n";

long connections(Client& c) {
  return c.call("server.stats")["connections"].get<long>();
}

// Waits until server.stats counts `n` connections (the caller's included).
bool wait_connections(Client& c, long n, std::chrono::milliseconds timeout = 10s) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (connections(c) == n) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

}  // namespace

TEST_CASE("uavrouted: start-up errors name the address and the reason", "[e2e][startup]") {
  const std::string dir = temp_dir("startup");
  {
    // "localhost" is a name, not an address: it is resolved.
    ServerProcess s(dir, {.args = {}, .listen = "localhost:0"});
    CHECK(s.address().rfind("127.0.0.1:", 0) == 0);
    Client c(s.address());
    CHECK(c.call("mission.list")["missions"].empty());
    // The same port again: busy, and the message says which address.
    const Exited busy = run_uavrouted({"--listen", s.address(), "--data", dir + "/other"});
    CHECK(busy.code == 1);
    CHECK_THAT(busy.stderr_text,
               Catch::Contains("--listen " + s.address()) && Catch::Contains("in use"));
  }
  const Exited open = run_uavrouted({"--listen", "0.0.0.0:0", "--data", dir});
  CHECK(open.code == 1);
  CHECK_THAT(open.stderr_text, Catch::Contains("0.0.0.0:0") && Catch::Contains("--token-file"));
  const Exited metrics = run_uavrouted({"--metrics", "0.0.0.0:0", "--data", dir});
  CHECK(metrics.code == 1);
  CHECK_THAT(metrics.stderr_text, Catch::Contains("--metrics 0.0.0.0:0"));
  const Exited port = run_uavrouted({"--listen", "localhost:99999", "--data", dir});
  CHECK(port.code == 1);
  CHECK_THAT(port.stderr_text, Catch::Contains("localhost:99999") && Catch::Contains("port"));
  const Exited unknown = run_uavrouted({"--no-such-option"});
  CHECK(unknown.code == 2);
  CHECK_THAT(unknown.stderr_text, Catch::Contains("--no-such-option"));
  const Exited token = run_uavrouted({"--token-file", dir + "/missing", "--data", dir});
  CHECK(token.code == 1);
  CHECK_THAT(token.stderr_text, Catch::Contains(dir + "/missing"));
  write_private_file(dir + "/short", "abc\n");
  const Exited short_token = run_uavrouted({"--token-file", dir + "/short", "--data", dir});
  CHECK(short_token.code == 1);
  CHECK_THAT(short_token.stderr_text, Catch::Contains("short:1") && Catch::Contains("16"));
}

TEST_CASE("uavrouted: out of file descriptors, it keeps accepting (finding 10)", "[e2e][limits]") {
  const std::string dir = temp_dir("emfile");
  // 40 descriptors: about 25 connections fit; the rest meet EMFILE.
  ServerProcess server(dir, {.args = {}, .max_open_files = 40});
  std::vector<std::unique_ptr<RawConnection>> many;
  int answered = 0;
  int refused = 0;
  for (int i = 0; i < 60; ++i) {
    many.push_back(std::make_unique<RawConnection>(server.address()));
    many.back()->send(kStats);
  }
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  for (auto& c : many) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    const auto line = c->read_line(std::max(left, std::chrono::milliseconds(1)));
    if (!line) continue;
    const json r = json::parse(*line);
    if (r.contains("result")) ++answered;
    if (r.contains("error") && r["error"]["code"] == -32013) ++refused;
  }
  INFO("answered " << answered << ", refused " << refused);
  CHECK(answered > 5);
  CHECK(answered < 60);  // the limit was reached
  CHECK(refused > 0);    // and the clients past it were told, not left hanging
  many.clear();
  // Once descriptors are free again, new clients are served.
  std::this_thread::sleep_for(1500ms);  // longer than the longest back-off
  RawConnection again(server.address());
  again.send(kStats);
  const auto line = again.read_line(5s);
  REQUIRE(line);
  CHECK(json::parse(*line).contains("result"));
}

TEST_CASE("uavrouted: SIGTERM finishes while subscribers stop reading (finding 11)",
          "[e2e][shutdown]") {
  const std::string dir = temp_dir("sigterm");
  long version = 0;
  {
    ServerProcess server(dir);
    Client c(server.address());
    create_mission(c, "m", 2000);
    std::vector<std::unique_ptr<RawConnection>> subscribers;
    for (int i = 0; i < 20; ++i) {
      subscribers.push_back(std::make_unique<RawConnection>(server.address(), 4096));
      subscribers.back()->send(
          R"({"jsonrpc":"2.0","id":1,"method":"mission.subscribe","params":{"mission":"m"}})"
          "\n");
      REQUIRE(subscribers.back()->read_line(5s));
    }
    // Notifications of ~200 KB each: the subscribers' buffers fill, and
    // the server's writes to them stay pending.
    for (int i = 0; i < 30; ++i)
      add_one(c, "m", i);
    version = c.call("routes.get", {{"mission", "m"}})["version"].get<long>();
    const auto t0 = std::chrono::steady_clock::now();
    const auto status = server.stop(SIGTERM, 20s);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    REQUIRE(status);  // it exited by itself
    INFO("SIGTERM took " << seconds << " s");
    CHECK(WIFEXITED(*status));
    CHECK(WEXITSTATUS(*status) == 0);
  }
  // Everything acknowledged is there after the restart.
  ServerProcess server(dir);
  Client c(server.address());
  // Every destination added is served, under a version above every one
  // before (a restart publishes its restored routes as a new version).
  const json after = call_when_restored(c, "routes.get", {{"mission", "m"}});
  CHECK(after["version"].get<long>() > version);
  std::size_t served = 0;
  for (const json& r : after["routes"])
    served += r["sequence"].size();
  CHECK(served == 2030);
}

TEST_CASE("uavrouted: an answer larger than the backlog limit is delivered (finding 13)",
          "[e2e][limits]") {
  const std::string dir = temp_dir("big");
  ServerProcess server(dir, {.args = {"--max-backlog", "64KiB"}});
  Client c(server.address());
  create_mission(c, "m", 3000);  // routes.get: ~300 KB, over the 64 KiB backlog limit
  const json r = c.call("routes.get", {{"mission", "m"}});
  CHECK(r["routes"][0]["sequence"].size() == 3000);
  // Requests sent without reading the answers: each is answered in turn,
  // none is dropped, and the connection stays.
  RawConnection pipelined(server.address());
  std::string burst;
  for (int i = 0; i < 20; ++i) {
    burst += R"({"jsonrpc":"2.0","id":)" + std::to_string(i) +
             R"(,"method":"routes.get","params":{"mission":"m"}})"
             "\n";
  }
  pipelined.send(burst);
  for (int i = 0; i < 20; ++i) {
    const auto line = pipelined.read_line(20s);
    REQUIRE(line);
    const json a = json::parse(*line);
    CHECK(a["id"] == i);
    CHECK(a["result"]["routes"][0]["sequence"].size() == 3000);
  }
  // A subscriber that reads gets a notification larger than the backlog
  // limit (the whole route of 3,000 stops).
  {
    RawConnection reader(server.address());
    reader.send(R"({"jsonrpc":"2.0","id":1,"method":"mission.subscribe","params":{"mission":"m"}})"
                "\n");
    REQUIRE(reader.read_line(5s));
    add_one(c, "m", 100);
    const auto note = reader.read_line(20s);
    REQUIRE(note);
    CHECK(note->size() > 64 * 1024);
    CHECK(json::parse(*note).contains("method"));
  }
  // Notifications still count against the backlog: a subscriber that
  // stops reading is let go.
  RawConnection slow(server.address(), 4096);
  slow.send(R"({"jsonrpc":"2.0","id":1,"method":"mission.subscribe","params":{"mission":"m"}})"
            "\n");
  REQUIRE(slow.read_line(5s));
  for (int i = 0; i < 10; ++i)
    add_one(c, "m", i);
  CHECK(slow.closed_within(10s));
  CHECK(wait_connections(c, 2));  // c and the pipelined connection remain
}

TEST_CASE("uavrouted: connections past the limit are refused politely (finding 14)",
          "[e2e][limits]") {
  const std::string dir = temp_dir("maxconn");
  ServerProcess server(dir, {.args = {"--max-connections", "3"}});
  auto first = std::make_unique<Client>(server.address());
  Client second(server.address());
  Client third(server.address());
  RawConnection fourth(server.address());
  const auto line = fourth.read_line(5s);
  REQUIRE(line);
  const json refusal = json::parse(*line);
  CHECK(refusal["error"]["code"] == -32013);
  CHECK_THAT(refusal["error"]["message"].get<std::string>(), Catch::Contains("--max-connections"));
  CHECK(fourth.closed_within(5s));
  CHECK(connections(second) == 3);
  first.reset();  // one leaves: there is room again
  REQUIRE(wait_connections(second, 2));
  Client fifth(server.address());
  CHECK(fifth.call("mission.list")["missions"].empty());
}

TEST_CASE("uavrouted: idle and unfinished-line timeouts (finding 14)", "[e2e][limits]") {
  const std::string dir = temp_dir("timeouts");
  ServerProcess server(dir, {.args = {"--idle-timeout", "1s", "--line-timeout", "1s"}});
  Client subscriber(server.address());
  subscriber.call("mission.create",
                  {{"mission", "m"}, {"uavs", {{{"id", "u"}, {"x", 0}, {"y", 0}}}}});
  subscriber.call("mission.subscribe", {{"mission", "m"}});
  RawConnection silent(server.address());
  RawConnection half(server.address());
  half.send(R"({"jsonrpc":"2.0","id":7,"method":)");
  std::vector<std::string> last;
  CHECK(silent.closed_within(10s, &last));
  REQUIRE(last.size() == 1);
  CHECK(json::parse(last[0])["method"] == "session.closing");
  last.clear();
  CHECK(half.closed_within(10s, &last));
  REQUIRE(last.size() == 1);
  CHECK(json::parse(last[0])["error"]["code"] == -32600);
  // A client that keeps sending stays, and so does the subscriber, silent
  // all along.
  Client busy(server.address());
  for (int i = 0; i < 6; ++i) {
    std::this_thread::sleep_for(400ms);
    busy.call("mission.list");
  }
  CHECK(subscriber.call("mission.list")["missions"].size() == 1);
}

TEST_CASE("uavrouted: output that makes no progress closes the connection", "[e2e][limits]") {
  const std::string dir = temp_dir("stall");
  ServerProcess server(dir, {.args = {"--write-timeout", "1s"}, .metrics = true});
  Client c(server.address());
  create_mission(c, "m", 2000);
  RawConnection stalled(server.address(), 4096);
  stalled.send(R"({"jsonrpc":"2.0","id":1,"method":"mission.subscribe","params":{"mission":"m"}})"
               "\n");
  REQUIRE(stalled.read_line(5s));
  // Several MB of notifications: more than the kernel's socket buffers
  // hold, so the server's writes block.
  for (int i = 0; i < 40; ++i)
    add_one(c, "m", i);
  REQUIRE(wait_connections(c, 1));
  const HttpResponse m = http_get(server.metrics_address(), "/metrics");
  CHECK_THAT(m.body,
             Catch::Contains("uavroute_connections_closed_total{reason=\"write_timeout\"} 1"));
}

TEST_CASE("uavrouted: the output budget is shared by all connections (finding 14)",
          "[e2e][limits]") {
  const std::string dir = temp_dir("budget");
  // Each subscriber alone stays under its 16 MiB backlog; together they
  // pass the 2 MiB budget.
  ServerProcess server(dir, {.args = {"--max-output-memory", "2MiB"}, .metrics = true});
  Client c(server.address());
  create_mission(c, "m", 2000);
  std::vector<std::unique_ptr<RawConnection>> subscribers;
  for (int i = 0; i < 5; ++i) {
    subscribers.push_back(std::make_unique<RawConnection>(server.address(), 4096));
    subscribers.back()->send(
        R"({"jsonrpc":"2.0","id":1,"method":"mission.subscribe","params":{"mission":"m"}})"
        "\n");
    REQUIRE(subscribers.back()->read_line(5s));
  }
  for (int i = 0; i < 60; ++i)
    add_one(c, "m", i);
  CHECK(wait_connections(c, 1));
  const HttpResponse m = http_get(server.metrics_address(), "/metrics");
  CHECK_THAT(m.body,
             Catch::Contains("uavroute_connections_closed_total{reason=\"output_budget\"}"));
  // The writer was never refused: its answers always fit.
  CHECK(c.call("routes.get", {{"mission", "m"}})["routes"][0]["sequence"].size() == 2060);
}
