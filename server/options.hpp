// uavrouted's command line (CLI11): network and limits, storage, and the
// process. `uavrouted --help` prints every option with its default.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "server/limits.hpp"

namespace CLI {
class App;
}

namespace uavroute::server {

struct NetworkOptions {
  std::string listen = "127.0.0.1:7878";
  std::string metrics;  // empty: no metrics endpoint
  std::string http;     // empty: no live map
  std::string http_tiles;
  std::string http_leaflet = "/usr/share/javascript/leaflet";
  std::string token_file;
  std::string tls_cert;
  std::string tls_key;
  Limits limits;
};

/// The durable store's options.
struct StorageOptions {
  std::string data = "./uavroute-data";
  bool fsync = true;
  bool salvage = false;  // recover a damaged store, report, exit
  // --store URL: sqlite:DIR (empty: sqlite:--data) or postgresql://...
  std::string store;
  // With a shared store (docs/deployment.md): the address clients reach this
  // server at (empty: the listening address), the lease, connections.
  std::string advertise;
  std::chrono::milliseconds lease{2000};
  std::size_t store_connections = 4;

  /// The store's URL: --store, else sqlite:--data.
  std::string url() const { return store.empty() ? "sqlite:" + data : store; }
};

/// The continuous optimiser of the served plans (server/plan_optimiser.hpp).
struct PlanOptions {
  int threads = 1;
  double share = 0.5;      // of one core per thread
  double slice_ms = 25.0;  // search time of one round
  int nice = 10;           // the threads' scheduling niceness (requests keep 0)
  int headings = 16;       // the heading DP's evenly spaced candidates per stop
};

struct Options {
  NetworkOptions net;
  StorageOptions storage;
  PlanOptions plan;
  std::size_t threads = 4;
  std::string log_level = "info";
};

void add_network_options(CLI::App& app, NetworkOptions& o);
/// Options of the store (its directory, durability; recovery and other
/// back-ends belong here too).
void add_storage_options(CLI::App& app, StorageOptions& o);

void add_plan_options(CLI::App& app, PlanOptions& o);

/// Parses the command line. --help prints the usage and exits 0; an error
/// prints what is wrong and exits 2.
Options parse_options(int argc, char** argv);

}  // namespace uavroute::server
