// uavrouted: the long-running re-planning server. `uavrouted --help` lists
// the options; docs/operations.md says how to run it for real.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <thread>

#include "server/net_server.hpp"
#include "server/options.hpp"
#include "server/plan_optimiser.hpp"
#include "server/service.hpp"
#include "server/store/open_store.hpp"
#include "server/store/salvage.hpp"

namespace asio = boost::asio;
using namespace uavroute::server;

namespace {

// uavrouted --salvage: the report on stdout; 0 when the store was rewritten.
int salvage(const std::string& dir) {
  try {
    const SalvageReport r = salvage_store(dir);
    std::printf("salvaged %s: kept %zu missions, lost %zu\n", dir.c_str(), r.kept.size(),
                r.lost.size());
    for (const auto& name : r.kept)
      std::printf("  kept  %s\n", name.c_str());
    for (const auto& lost : r.lost)
      std::printf("  lost  %s: %s\n", lost.mission.c_str(), lost.reason.c_str());
    std::printf("the old database is kept as %s\n", r.damaged_copy.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uavrouted: salvage of %s failed: %s\n", dir.c_str(), e.what());
    return 1;
  }
}

// Replays the stored missions while the server already listens (each
// answers "restoring" until its log is replayed). Counted as work the
// shutdown waits for.
std::thread start_restore(NetServer& net, Service& service) {
  net.in_flight()++;
  return std::thread([&net, &service] {
    const auto t0 = std::chrono::steady_clock::now();
    const auto reports = service.restore_all();
    for (const auto& r : reports) {
      if (r.ok) {
        spdlog::info("mission '{}' restored and verified ({} changes replayed, {:.1f} ms)",
                     r.mission, r.replayed, r.ms);
      } else {
        spdlog::error("mission '{}': {}", r.mission, r.problem);
      }
    }
    if (!reports.empty()) {
      spdlog::info(
          "{} missions restored in {:.0f} ms", reports.size(),
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    net.in_flight()--;
  });
}

int run(const Options& opt) {
  // The network first: a bad address, a busy port, a missing token or a bad
  // certificate stop the start before the store is touched.
  NetServer net(opt.net, opt.threads);
  StoreConfig sc;
  sc.url = opt.storage.url();
  sc.fsync = opt.storage.fsync;
  sc.address = opt.storage.advertise.empty() ? net.address() : opt.storage.advertise;
  sc.id = sc.address;  // two live servers never share an address
  if (is_postgresql(sc.url) &&
      (sc.address.rfind("0.0.0.0:", 0) == 0 || sc.address.rfind("[::]:", 0) == 0)) {
    throw std::runtime_error(
        "with a shared store, --advertise HOST:PORT must say where clients "
        "reach this server (it listens on " +
        sc.address + ")");
  }
  sc.lease = opt.storage.lease;
  sc.connections = opt.storage.store_connections;
  const std::unique_ptr<Store> store = open_store(sc);
  Service service(store.get());
  service.open_store();
  service.follow_ownership();
  std::printf("listening on %s\n", net.address().c_str());
  if (const auto m = net.metrics_address())
    std::printf("metrics on http://%s/metrics\n", m->c_str());
  if (const auto h = net.http_address()) std::printf("map on http://%s/\n", h->c_str());
  std::fflush(stdout);
  std::thread restorer = start_restore(net, service);
  struct Join {
    std::thread& t;
    ~Join() {
      if (t.joinable()) t.join();
    }
  } join_restorer{restorer};
  // The served plans keep improving beside the request path.
  PlanOptimiser optimiser(service, {opt.plan.threads, opt.plan.share, opt.plan.slice_ms,
                                    opt.plan.nice, opt.plan.headings});
  optimiser.start();
  net.on_stop([&optimiser] { optimiser.stop(); });
  if (!net.serve(service)) {
    // Work still running would use the service and the store while they
    // are destroyed; every committed change is durable, so leave now.
    spdlog::warn("exiting without waiting for it");
    spdlog::default_logger()->flush();
    std::fflush(stdout);
    ::_exit(0);
  }
  net.workers().join();
  store->on_lost({});
  spdlog::info("store closed; bye");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parse_options(argc, argv);
  auto logger = spdlog::stderr_color_mt("uavrouted");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(opt.log_level));
  if (opt.storage.salvage) {
    const auto dir = sqlite_dir(opt.storage.url());
    if (!dir) {
      spdlog::critical(
          "--salvage recovers a SQLite store; a PostgreSQL one is restored from "
          "its backups (docs/deployment.md)");
      return 2;
    }
    return salvage(*dir);
  }
  try {
    return run(opt);
  } catch (const StoreDamaged& e) {
    spdlog::critical("the store is damaged: {}", e.what());
    if (const auto dir = sqlite_dir(opt.storage.url())) {
      spdlog::critical(
          "nothing was loaded; 'uavrouted --salvage --data {}' keeps every intact "
          "mission (docs/operations.md)",
          *dir);
    }
    return 1;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}
