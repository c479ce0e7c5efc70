// The network side of uavrouted: the listener, TLS, tokens, the metrics
// endpoint, memory trimming, signals and the bounded shutdown. Built from
// the options before the store opens, so that a bad address, a busy port,
// a missing token or a bad certificate stop the start at once, named.
//
// Shutdown (SIGINT/SIGTERM): stop accepting; each connection finishes its
// request in flight, gets its answer and server.shutdown, and is closed;
// after --shutdown-grace every connection still open is cut; serve() then
// waits at most one more grace for requests still running on the workers.
// A second signal cuts the connections at once.
#pragma once

#include <utility>  // before Boost 1.74 asio: it needs std::exchange

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "server/http/map_http.hpp"
#include "server/listener.hpp"
#include "server/memory_trim.hpp"
#include "server/metrics_http.hpp"
#include "server/options.hpp"
#include "server/tokens.hpp"

namespace uavroute::server {

class NetServer {
 public:
  /// Resolves and binds the addresses, reads the token file and the TLS
  /// files. Throws std::runtime_error naming the option, the address or
  /// file, and the reason.
  NetServer(const NetworkOptions& options, std::size_t threads);
  ~NetServer();

  boost::asio::io_context& io() { return io_; }
  boost::asio::thread_pool& workers() { return workers_; }
  /// "HOST:PORT" clients connect to (the port chosen when 0 was asked).
  std::string address() const;
  std::optional<std::string> metrics_address() const;
  std::optional<std::string> http_address() const;

  /// Called once when shutdown begins (to stop background jobs).
  void on_stop(std::function<void()> f) { on_stop_.push_back(std::move(f)); }
  /// Counts work the shutdown must wait for (background jobs on workers).
  std::atomic<int>& in_flight();

  /// Serves `service` until a signal, then shuts down (see above). Returns
  /// false when requests were still running after the grace.
  bool serve(Service& service);

 private:
  void begin_stop(int signal);
  void drain(std::chrono::steady_clock::time_point deadline);

  NetworkOptions options_;
  boost::asio::io_context io_;
  boost::asio::thread_pool workers_;
  std::optional<TokenSet> tokens_;
  std::unique_ptr<boost::asio::ssl::context> tls_;
  std::optional<boost::asio::ip::tcp::acceptor> acceptor_;
  std::optional<boost::asio::ip::tcp::acceptor> metrics_acceptor_;
  std::optional<boost::asio::ip::tcp::acceptor> http_acceptor_;
  std::optional<MapFiles> map_files_;
  std::unique_ptr<MapHttp> map_;
  OutputBudget budget_;
  SessionRegistry registry_;
  std::unique_ptr<SessionContext> ctx_;
  std::unique_ptr<Listener> listener_;
  std::unique_ptr<MetricsHttp> metrics_;
  MemoryTrimmer trimmer_;
  boost::asio::signal_set signals_;
  boost::asio::steady_timer grace_;
  std::vector<std::function<void()>> on_stop_;
  std::atomic<int> background_{0};
  bool stopping_ = false;
};

}  // namespace uavroute::server
