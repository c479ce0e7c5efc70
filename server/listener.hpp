// The acceptor of client connections: enforces the connection limit
// (refusing politely with a -32013 line), and survives accept errors: it
// re-arms with a back-off (10 ms doubling to 1 s) and, when the process is
// out of file descriptors, uses a descriptor kept in reserve to accept and
// refuse (-32013) the clients waiting instead of leaving them hanging.
#pragma once

#include <utility>  // before Boost 1.74 asio: it needs std::exchange

#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>
#include <chrono>
#include <string>

#include "server/session.hpp"

namespace uavroute::server {

class Listener {
 public:
  /// `tls` null: plain TCP. Both `ctx` and `tls` outlive the listener.
  Listener(boost::asio::io_context& io, boost::asio::ip::tcp::acceptor acceptor,
           SessionContext& ctx, boost::asio::ssl::context* tls);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  void start();
  /// Stops accepting and asks every session to finish (Session::shutdown).
  void stop();
  /// Closes every session still open.
  void force_close_all();
  boost::asio::ip::tcp::endpoint local_endpoint() const { return acceptor_.local_endpoint(); }

 private:
  void accept_next();
  void on_accept(const boost::system::error_code& ec, boost::asio::ip::tcp::socket socket);
  void on_error(const boost::system::error_code& ec);
  void shed_waiting();
  std::unique_ptr<Transport> transport(boost::asio::ip::tcp::socket socket);

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  SessionContext& ctx_;
  boost::asio::ssl::context* tls_;
  boost::asio::steady_timer backoff_timer_;
  std::chrono::milliseconds backoff_{0};
  std::size_t errors_in_row_ = 0;
  int reserve_fd_ = -1;
  // The refusal sent when out of descriptors, made once: the shedding path
  // runs with no descriptor free, where nothing but system calls belongs
  // (UBSan's dynamic-type checks, for one, need a descriptor of their own).
  const std::string fd_refusal_;
  bool stopped_ = false;
};

}  // namespace uavroute::server
