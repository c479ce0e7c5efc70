// cluster_bench: several uavrouted on one PostgreSQL (docs/deployment.md),
// in the configuration users get (PostgreSQL with fsync on, the default
// lease), started by the benchmark itself on loopback.
//
//   cluster_bench failover [--kills 20] [--lease 2s]
//     Three servers; one client streams changes into a busy mission through
//     the server list; its holder is killed (SIGKILL) 20 times. Prints, per
//     kill, the time from the kill to the next change acknowledged by
//     another server, their quantiles, and the acknowledged changes missing
//     from the mission at the end (must be 0).
//   cluster_bench throughput [--seconds 5] [--clients 8]
//     100 missions; clients change them as fast as each reply comes. Prints
//     changes/s with one server on SQLite (the default store) and 1, 2, 3
//     servers on one PostgreSQL, and each as a ratio to SQLite.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "clients/client/client.hpp"
#include "tests/server/pg_servers.hpp"

namespace {

using namespace uavroute;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using Servers = std::vector<std::unique_ptr<testing::StoreServer>>;
namespace fs = std::filesystem;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

// A private PostgreSQL server (scripts/pg-setup local: fsync on) in a
// temporary directory, stopped and removed at the end.
class Postgres {
 public:
  Postgres() {
    dir_ = (fs::temp_directory_path() / ("uavroute-bench-pg-" + std::to_string(::getpid())));
    fs::create_directories(dir_);
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    const std::string url_file = (dir_ / "url").string();
    run("local '" + (dir_ / "pg").string() + "' --url-file '" + url_file + "' > /dev/null");
    std::ifstream(url_file) >> url_;
  }
  ~Postgres() {
    run("stop '" + (dir_ / "pg").string() + "'");
    fs::remove_all(dir_);
  }
  /// A new database's URL.
  std::string database(const std::string& name) {
    const std::string bin = "$(ls -d /usr/lib/postgresql/*/bin | sort -V | tail -n 1)";
    const std::string port =
        url_.substr(url_.rfind(':') + 1, url_.rfind('/') - url_.rfind(':') - 1);
    const std::string as = ::getuid() == 0 ? "runuser -u nobody -- " : "";
    if (std::system(
            (as + bin + "/createdb -h 127.0.0.1 -p " + port + " -U uavroute " + name).c_str()) != 0)
      throw std::runtime_error("createdb " + name + " failed");
    return url_.substr(0, url_.rfind('/') + 1) + name;
  }

 private:
  static void run(const std::string& args) {
    const std::string cmd = "bash '" UAVROUTE_SOURCE_DIR "/scripts/pg-setup' " + args;
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
  }
  fs::path dir_;
  std::string url_;
};

json create_params(const std::string& mission, int destinations) {
  json uavs = json::array(), dests = json::array();
  for (int k = 0; k < 2; ++k)
    uavs.push_back(
        {{"id", "u" + std::to_string(k)}, {"x", 500 * k}, {"y", 0}, {"turn_radius", 30}});
  for (int k = 0; k < destinations; ++k)
    dests.push_back(
        {{"id", "s" + std::to_string(k)}, {"x", (k * 53) % 997}, {"y", (k * 71) % 991}});
  return {{"mission", mission}, {"uavs", uavs}, {"destinations", dests}};
}

json add(const std::string& mission, const std::string& id, long k) {
  return {{"mission", mission},
          {"destinations", {{{"id", id}, {"x", (k * 37) % 1000}, {"y", (k * 91) % 700}}}}};
}

Servers start(const std::string& binary, const std::string& url, int n,
              const std::vector<std::string>& extra) {
  Servers s;
  for (int i = 0; i < n; ++i)
    s.push_back(std::make_unique<testing::StoreServer>(binary, url, extra));
  return s;
}

int failover(int kills, const std::string& lease) {
  Postgres pg;
  Servers servers = start(UAVROUTED_BIN, pg.database("failover"), 3, {"--lease", lease});
  const std::string list = testing::server_list(servers);
  client::Client(servers[0]->address()).call("mission.create", create_params("busy", 200));
  client::ClientOptions o;
  o.failover = std::chrono::seconds(60);
  o.request_timeout = std::chrono::seconds(2);
  client::Client stream(list, o);
  std::vector<std::string> acked;
  std::set<std::string> in_doubt;
  long k = 0;
  auto send = [&] {
    const std::string id = "d" + std::to_string(k);
    try {
      stream.call("destinations.add", add("busy", id, k++));
      acked.push_back(id);
    } catch (const client::RpcError& e) {
      if (e.code() != -32003) throw;
      in_doubt.insert(id);  // kept by the server that died before it answered
    }
  };
  std::vector<double> times;
  std::printf("kill  holder           failover_ms\n");
  for (int kill = 0; kill < kills; ++kill) {
    for (int i = 0; i < 20; ++i)
      send();
    const std::string holder = stream.server();
    auto victim = std::find_if(servers.begin(), servers.end(),
                               [&](const auto& s) { return s->address() == holder; });
    const auto t0 = Clock::now();
    (*victim)->signal(SIGKILL);
    send();
    times.push_back(ms_since(t0));
    std::printf("%4d  %-16s %8.0f\n", kill + 1, holder.c_str(), times.back());
    std::fflush(stdout);
    (*victim)->start();  // back on its address, as an operator would
  }
  std::set<std::string> served;
  const json r = stream.call("routes.get", {{"mission", "busy"}, {"max_legs", 10000}});
  for (const auto& route : r["routes"])
    for (const auto& d : route["sequence"])
      served.insert(d.get<std::string>());
  std::size_t lost = 0;
  for (const auto& id : acked)
    lost += served.count(id) == 0;
  std::printf(
      "\n%d kills, lease %s: failover ms min %.0f, median %.0f, p90 %.0f, max %.0f\n"
      "%zu changes acknowledged, %zu in doubt (kept), %zu acknowledged and lost; verify %s\n",
      kills, lease.c_str(), quantile(times, 0), quantile(times, 0.5), quantile(times, 0.9),
      quantile(times, 1.0), acked.size(), in_doubt.size(), lost,
      stream.call("mission.verify", {{"mission", "busy"}})["ok"].get<bool>() ? "ok" : "FAILED");
  return lost == 0 ? 0 : 1;
}

// Changes per second over 100 missions, each created on (and held by)
// server m % n; client c changes missions c, c + clients, ... in turn.
double changes_per_second(const Servers& servers, int seconds, int clients) {
  const int missions = 100;
  const std::string tag = std::to_string(Clock::now().time_since_epoch().count() % 100000);
  for (int m = 0; m < missions; ++m) {
    client::Client c(servers[static_cast<std::size_t>(m) % servers.size()]->address());
    c.call("mission.create", create_params("t" + tag + "-" + std::to_string(m), 50));
  }
  std::atomic<long> done{0};
  std::atomic<bool> failed{false};
  const auto stop_at = Clock::now() + std::chrono::seconds(seconds);
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      try {
        std::vector<std::unique_ptr<client::Client>> conn;
        for (const auto& s : servers)
          conn.push_back(std::make_unique<client::Client>(s->address()));
        for (long i = 0; Clock::now() < stop_at; ++i) {
          const int m = c + clients * static_cast<int>(i % (missions / clients));
          const std::string name = "t" + tag + "-" + std::to_string(m);
          conn[static_cast<std::size_t>(m) % conn.size()]->call(
              "destinations.add", add(name, "c" + std::to_string(c) + "-" + std::to_string(i), i));
          ++done;
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "client %d: %s\n", c, e.what());
        failed = true;
      }
    });
  }
  for (auto& t : threads)
    t.join();
  if (failed) throw std::runtime_error("a client failed");
  return static_cast<double>(done) / seconds;
}

int throughput(int seconds, int clients) {
  Postgres pg;
  const std::string data = (fs::temp_directory_path() / "uavroute-bench-sqlite").string();
  fs::remove_all(data);
  double sqlite = 0;
  {
    const Servers one = start(UAVROUTED_BIN, "sqlite:" + data, 1, {});
    sqlite = changes_per_second(one, seconds, clients);
  }
  fs::remove_all(data);
  std::printf("| store | servers | changes/s | ratio to SQLite |\n|---|---|---|---|\n");
  std::printf("| SQLite (default) | 1 | %.0f | 1.00 |\n", sqlite);
  for (int n = 1; n <= 3; ++n) {
    const Servers s = start(UAVROUTED_BIN, pg.database("tp" + std::to_string(n)), n, {});
    const double r = changes_per_second(s, seconds, clients);
    std::printf("| PostgreSQL | %d | %.0f | %.2f |\n", n, r, r / sqlite);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Several uavrouted on one PostgreSQL: failover and throughput"};
  app.require_subcommand(1);
  int kills = 20, seconds = 5, clients = 8;
  std::string lease = "2s";
  auto* f = app.add_subcommand("failover", "kill the holder of a busy mission, again and again");
  f->add_option("--kills", kills)->check(CLI::Range(1, 1000))->capture_default_str();
  f->add_option("--lease", lease, "the servers' --lease")->capture_default_str();
  auto* t = app.add_subcommand("throughput", "changes/s, SQLite vs 1, 2, 3 servers on PostgreSQL");
  t->add_option("--seconds", seconds)->check(CLI::Range(1, 600))->capture_default_str();
  t->add_option("--clients", clients)->check(CLI::Range(1, 100))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    return f->parsed() ? failover(kills, lease) : throughput(seconds, clients);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cluster_bench: %s\n", e.what());
    return 1;
  }
}
