#include "server/net_server.hpp"

#include <spdlog/spdlog.h>
#include <sys/resource.h>

#include <thread>

#include "server/address.hpp"
#include "server/net_metrics.hpp"

namespace uavroute::server {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

// Enough descriptors for the connection limit: raise the soft limit
// toward the hard one, and say so when even that is short.
void raise_fd_limit(std::size_t max_connections) {
  rlimit rl{};
  if (::getrlimit(RLIMIT_NOFILE, &rl) != 0) return;
  const rlim_t want = static_cast<rlim_t>(max_connections) + 64;
  if (rl.rlim_cur < want && rl.rlim_cur < rl.rlim_max) {
    rl.rlim_cur = std::min(want, rl.rlim_max);
    ::setrlimit(RLIMIT_NOFILE, &rl);
    ::getrlimit(RLIMIT_NOFILE, &rl);
  }
  if (rl.rlim_cur < want) {
    spdlog::warn(
        "open files limited to {} (ulimit -n): fewer than --max-connections {} + 64; "
        "clients past it are refused",
        static_cast<unsigned long long>(rl.rlim_cur), max_connections);
  }
}

std::vector<tcp::endpoint> checked_endpoints(const HostPort& hp, const std::string& option,
                                             bool have_token) {
  auto eps = resolve(hp, option);
  if (!have_token && !all_loopback(eps)) {
    throw std::runtime_error(option + " " + hp.text +
                             ": not a loopback address, so clients must authenticate: give "
                             "--token-file FILE (docs/operations.md, \"Tokens\")");
  }
  return eps;
}

}  // namespace

NetServer::NetServer(const NetworkOptions& options, std::size_t threads)
    : options_(options),
      workers_(threads),
      budget_(options.limits.max_output_memory),
      trimmer_(io_, workers_, [this] { return !ctx_ || ctx_->in_flight == 0; }),
      signals_(io_, SIGINT, SIGTERM),
      grace_(io_) {
  const bool have_token = !options.token_file.empty();
  const HostPort listen = parse_host_port(options.listen, "--listen");
  auto eps = checked_endpoints(listen, "--listen", have_token);
  std::optional<HostPort> metrics;
  std::vector<tcp::endpoint> metric_eps;
  if (!options.metrics.empty()) {
    metrics = parse_host_port(options.metrics, "--metrics", "127.0.0.1");
    metric_eps = checked_endpoints(*metrics, "--metrics", have_token);
  }
  std::optional<HostPort> http;
  std::vector<tcp::endpoint> http_eps;
  if (!options.http.empty()) {
    http = parse_host_port(options.http, "--http", "127.0.0.1");
    http_eps = checked_endpoints(*http, "--http", have_token);
    map_files_ = MapFiles::load(options.http_leaflet);
  }
  if (have_token) {
    std::string warning;
    tokens_ = TokenSet::from_file(options.token_file, &warning);
    if (!warning.empty()) spdlog::warn("{}", warning);
  }
  if (!options.tls_cert.empty()) tls_ = make_server_tls_context(options.tls_cert, options.tls_key);
  raise_fd_limit(options.limits.max_connections);
  acceptor_.emplace(listen_on(io_, eps, listen, "--listen"));
  if (metrics) metrics_acceptor_.emplace(listen_on(io_, metric_eps, *metrics, "--metrics"));
  if (http) http_acceptor_.emplace(listen_on(io_, http_eps, *http, "--http"));
  register_process_metrics(budget_);
}

NetServer::~NetServer() = default;

std::string NetServer::address() const {
  return to_string(listener_ ? listener_->local_endpoint() : acceptor_->local_endpoint());
}

std::optional<std::string> NetServer::metrics_address() const {
  if (metrics_) return to_string(metrics_->local_endpoint());
  if (metrics_acceptor_) return to_string(metrics_acceptor_->local_endpoint());
  return std::nullopt;
}

std::optional<std::string> NetServer::http_address() const {
  if (map_) return to_string(map_->local_endpoint());
  if (http_acceptor_) return to_string(http_acceptor_->local_endpoint());
  return std::nullopt;
}

std::atomic<int>& NetServer::in_flight() {
  return background_;
}

bool NetServer::serve(Service& service) {
  ctx_.reset(new SessionContext{service, workers_, options_.limits, tokens_ ? &*tokens_ : nullptr,
                                budget_, registry_, NetMetrics::get()});
  listener_ = std::make_unique<Listener>(io_, std::move(*acceptor_), *ctx_, tls_.get());
  acceptor_.reset();
  listener_->start();
  if (metrics_acceptor_) {
    metrics_ =
        std::make_unique<MetricsHttp>(io_, std::move(*metrics_acceptor_),
                                      tokens_ ? &*tokens_ : nullptr, metrics::default_registry());
    metrics_acceptor_.reset();
    metrics_->start();
  }
  if (http_acceptor_) {
    map_ = std::make_unique<MapHttp>(io_, std::move(*http_acceptor_), tokens_ ? &*tokens_ : nullptr,
                                     service, std::move(*map_files_), options_.http_tiles);
    http_acceptor_.reset();
    map_->start();
    spdlog::info("map on http://{}/", to_string(map_->local_endpoint()));
  }
  trimmer_.start();
  std::function<void()> wait_signal = [&] {
    signals_.async_wait([&](const boost::system::error_code& ec, int sig) {
      if (ec) return;
      wait_signal();  // first: begin_stop may cancel it
      begin_stop(sig);
    });
  };
  wait_signal();
  io_.run();               // returns once the listener, the sessions and the timers are gone
  if (map_) map_->stop();  // its poller reads the service, which goes first
  // Requests still running hold no connection any more; give them one
  // more grace to finish (their changes are durable either way).
  const auto deadline = std::chrono::steady_clock::now() + options_.limits.shutdown_grace;
  while ((ctx_->in_flight > 0 || background_ > 0) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const int left = ctx_->in_flight + background_;
  if (left > 0) spdlog::warn("shutdown: {} request(s) still running after the grace", left);
  return left == 0;
}

void NetServer::begin_stop(int sig) {
  if (stopping_) {
    spdlog::info("signal {} again: closing every connection now", sig);
    listener_->force_close_all();
    return;
  }
  stopping_ = true;
  spdlog::info("signal {}: shutting down ({} connection(s) open)", sig, registry_.size());
  for (auto& f : on_stop_)
    f();
  trimmer_.stop();
  if (metrics_) metrics_->stop();
  if (map_) map_->stop();
  listener_->stop();
  const auto deadline = std::chrono::steady_clock::now() + options_.limits.shutdown_grace;
  // Poll until every connection is gone or the grace is over; then cut
  // what is left and let io_context::run return.
  drain(deadline);
}

void NetServer::drain(std::chrono::steady_clock::time_point deadline) {
  if (registry_.size() == 0) {
    signals_.cancel();
    return;
  }
  if (std::chrono::steady_clock::now() >= deadline) {
    spdlog::info("shutdown grace over: closing {} connection(s)", registry_.size());
    listener_->force_close_all();
    signals_.cancel();
    return;
  }
  grace_.expires_after(std::chrono::milliseconds(20));
  grace_.async_wait([this, deadline](const boost::system::error_code& ec) {
    if (!ec) drain(deadline);
  });
}

}  // namespace uavroute::server
