#include "server/options.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <map>

#include "server/store/open_store.hpp"

namespace uavroute::server {

namespace {

// "300", "300s", "1.5s", "500ms", "5min", "1h": seconds unless a unit says otherwise.
void add_duration(CLI::App& app, const std::string& name, std::chrono::milliseconds& target,
                  const std::string& help, const std::string& group) {
  const std::map<std::string, double> units = {
      {"ms", 0.001}, {"s", 1.0}, {"min", 60.0}, {"h", 3600.0}};
  const long long ms = target.count();
  app.add_option_function<double>(
         name,
         [&target](const double& seconds) {
           target = std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0 + 0.5));
         },
         help)
      ->transform(CLI::AsNumberWithUnit(units, CLI::AsNumberWithUnit::CASE_SENSITIVE, "UNIT"))
      ->check(CLI::Range(0.001, 86400.0 * 7))
      ->type_name("DURATION")
      ->default_str(ms % 1000 == 0 ? std::to_string(ms / 1000) + "s" : std::to_string(ms) + "ms")
      ->group(group);
}

void add_size(CLI::App& app, const std::string& name, std::size_t& target, const std::string& help,
              std::size_t min, std::size_t max, const std::string& group) {
  auto text = [](std::size_t v) {
    if (v % (std::size_t{1} << 20) == 0) return std::to_string(v >> 20) + "MiB";
    if (v % 1024 == 0) return std::to_string(v >> 10) + "KiB";
    return std::to_string(v);
  };
  app.add_option(name, target, help)
      ->transform(CLI::AsSizeValue(false))
      ->check(CLI::Range(min, max))
      ->type_name("BYTES")
      ->default_str(text(target))
      ->group(group);
}

}  // namespace

void add_network_options(CLI::App& app, NetworkOptions& o) {
  const std::string net = "Network";
  app.add_option("--listen", o.listen,
                 "Address for clients, HOST:PORT or [IPV6]:PORT (port 0 picks a free one). "
                 "Not a loopback address: --token-file is required")
      ->capture_default_str()
      ->group(net);
  app.add_option("--metrics", o.metrics,
                 "Serve Prometheus metrics at http://HOST:PORT/metrics (PORT alone: 127.0.0.1). "
                 "Not a loopback address: --token-file is required (Authorization: Bearer)")
      ->type_name("HOST:PORT")
      ->group(net);
  app.add_option("--http", o.http,
                 "Serve the live map at http://HOST:PORT/ (PORT alone: 127.0.0.1; docs/maps.md). "
                 "Not a loopback address: --token-file is required (?token= or Bearer)")
      ->type_name("HOST:PORT")
      ->group(net);
  app.add_option("--http-tiles", o.http_tiles,
                 "The live map's base map for geographic missions, a tile URL such as "
                 "https://tile.example/{z}/{x}/{y}.png (default: none, works offline)")
      ->type_name("URL")
      ->group(net);
  app.add_option("--http-leaflet", o.http_leaflet,
                 "Where Leaflet is installed (Debian package libjs-leaflet)")
      ->type_name("DIR")
      ->capture_default_str()
      ->group(net);
  app.add_option("--token-file", o.token_file,
                 "Clients must present one of the tokens in FILE (one a line) with session.auth")
      ->type_name("FILE")
      ->group(net);
  auto* cert = app.add_option("--tls-cert", o.tls_cert,
                              "Serve TLS with this PEM certificate chain (needs --tls-key)")
                   ->type_name("FILE")
                   ->group(net);
  auto* key = app.add_option("--tls-key", o.tls_key, "The PEM private key of --tls-cert")
                  ->type_name("FILE")
                  ->group(net);
  cert->needs(key);
  key->needs(cert);

  const std::string lim = "Limits";
  Limits& l = o.limits;
  app.add_option("--max-connections", l.max_connections,
                 "Client connections at once; one more is answered -32013 and closed")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}))
      ->capture_default_str()
      ->group(lim);
  add_size(app, "--max-line", l.max_line, "Bytes in one request line", 1024, std::size_t{1} << 30,
           lim);
  add_size(app, "--max-backlog", l.max_backlog,
           "Unsent notification bytes of one connection before it is closed", 1024,
           std::size_t{1} << 34, lim);
  add_size(app, "--max-output-memory", l.max_output_memory,
           "Unsent output of all connections before subscribers that are behind are closed and "
           "new requests get -32013",
           std::size_t{1} << 20, std::size_t{1} << 40, lim);
  add_duration(app, "--idle-timeout", l.idle_timeout,
               "Close a connection that neither sends nor has subscribed after this long", lim);
  add_duration(app, "--line-timeout", l.line_timeout,
               "A request line must be complete this long after its first byte", lim);
  add_duration(app, "--auth-timeout", l.auth_timeout,
               "With --token-file: session.auth (and any TLS handshake) within this time", lim);
  add_duration(app, "--write-timeout", l.write_timeout,
               "Close a connection whose output makes no progress this long", lim);
  add_duration(app, "--shutdown-grace", l.shutdown_grace,
               "On SIGTERM: time for the last answers to go out before connections are cut", lim);
}

void add_storage_options(CLI::App& app, StorageOptions& o) {
  const std::string group = "Storage";
  auto* data = app.add_option("--data", o.data, "Directory of the durable store")
                   ->type_name("DIR")
                   ->capture_default_str()
                   ->group(group);
  app.add_option("--store", o.store,
                 "The store: sqlite:DIR (the same as --data DIR, the default) or a PostgreSQL "
                 "URI postgresql://USER@HOST:PORT/DB shared by several servers "
                 "(docs/deployment.md)")
      ->type_name("URL")
      ->check([](const std::string& url) { return check_store_url(url); })
      ->excludes(data)
      ->group(group);
  app.add_option("--advertise", o.advertise,
                 "With a shared store: the HOST:PORT clients reach this server at, given to "
                 "them when a mission they ask for is held here (default: the --listen address)")
      ->type_name("HOST:PORT")
      ->group(group);
  add_duration(app, "--lease", o.lease,
               "With a shared store: how long a mission stays this server's without renewal "
               "(failover time against false takeovers, docs/deployment.md)",
               group);
  app.add_option("--store-connections", o.store_connections,
                 "With a shared store: database connections for requests")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str()
      ->group(group);
  app.add_flag_callback(
         "--no-fsync", [&o] { o.fsync = false; },
         "Commit without waiting for the disk (safe if the process dies, not if power fails)")
      ->group(group);
  app.add_flag("--salvage", o.salvage,
               "Recover a damaged store: keep every intact mission, report the rest, keep the "
               "old file beside it; then exit")
      ->group(group);
}

void add_plan_options(CLI::App& app, PlanOptions& o) {
  const std::string group = "Plan";
  app.add_option("--optimiser-threads", o.threads,
                 "Threads that keep improving the served plans (0: none)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str()
      ->group(group);
  app.add_option("--optimiser-share", o.share,
                 "Share of a core each optimiser thread may use, in (0, 1]")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str()
      ->group(group);
  app.add_option("--optimiser-slice", o.slice_ms,
                 "Milliseconds one round searches a mission's plan")
      ->check(CLI::Range(1.0, 10000.0))
      ->capture_default_str()
      ->group(group);
  app.add_option("--optimiser-nice", o.nice,
                 "Scheduling niceness of the optimiser threads (0-19; request threads keep 0, "
                 "so a change waiting for a core goes first)")
      ->check(CLI::Range(0, 19))
      ->capture_default_str()
      ->group(group);
  app.add_option("--optimiser-headings", o.headings,
                 "Evenly spaced arrival headings per stop that the optimiser's heading DP tries "
                 "(besides each stop's current heading)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str()
      ->group(group);
}

Options parse_options(int argc, char** argv) {
  Options o;
  CLI::App app{
      "uavrouted: the route re-planning server. JSON-RPC 2.0 over TCP, one message a line "
      "(docs/protocol.md); running it for real: docs/operations.md. The first line on stdout is "
      "'listening on HOST:PORT'.",
      "uavrouted"};
  add_network_options(app, o.net);
  add_storage_options(app, o.storage);
  add_plan_options(app, o.plan);
  app.add_option("--threads", o.threads, "Worker threads for requests")
      ->check(CLI::Range(std::size_t{1}, std::size_t{256}))
      ->capture_default_str();
  app.add_option("--log-level", o.log_level, "Log level")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::exit(app.exit(e) == 0 ? 0 : 2);
  }
  return o;
}

}  // namespace uavroute::server
