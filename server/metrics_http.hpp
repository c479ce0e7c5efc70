// `uavrouted --metrics HOST:PORT`: GET /metrics over HTTP/1.1 (Boost.Beast)
// answers the registry in the Prometheus text format. With a token set,
// the request must carry "Authorization: Bearer TOKEN" (else 401). At most
// 16 connections at once, 8 KiB of headers, no body, 10 s per request.
#pragma once

#include <utility>  // before Boost 1.74 asio: it needs std::exchange

#include <atomic>
#include <boost/asio.hpp>
#include <list>
#include <memory>
#include <mutex>

#include "server/metrics.hpp"
#include "server/tokens.hpp"

namespace uavroute::server {

class MetricsHttpConnection;

class MetricsHttp {
 public:
  static constexpr std::size_t kMaxConnections = 16;

  /// `tokens` null: no token asked. Both outlive this object.
  MetricsHttp(boost::asio::io_context& io, boost::asio::ip::tcp::acceptor acceptor,
              const TokenSet* tokens, const metrics::Registry& registry);
  void start();
  /// Stops accepting and closes the open connections.
  void stop();
  boost::asio::ip::tcp::endpoint local_endpoint() const { return acceptor_.local_endpoint(); }

 private:
  void accept_next();

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  const TokenSet* tokens_;
  const metrics::Registry& registry_;
  boost::asio::steady_timer retry_;
  std::mutex lock_;
  std::list<std::weak_ptr<MetricsHttpConnection>> open_;
  std::atomic<bool> stopped_{false};
};

}  // namespace uavroute::server
