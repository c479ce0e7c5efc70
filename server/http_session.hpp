// What uavrouted's two HTTP endpoints (`--metrics`, `--http`) share: a
// connection that reads one GET at a time (8 KiB of headers, no body, 10 s
// to send it), answers, and reads the next while the client keeps the
// connection alive; the bearer token of a request; and an accept loop that
// never gives up (an accept error, e.g. out of descriptors, re-arms after
// 200 ms).
//
// Usage: class C : public HttpSession<C> { ...  void respond(Request req)
// { begin(req); ...set res_...; send(); } };  and
// accept_forever(io, acceptor, retry, stopped, "metrics", on_socket).
#pragma once

#include <utility>  // before Boost 1.74 asio: it needs std::exchange

#include <spdlog/spdlog.h>

#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>

namespace uavroute::server {

namespace http_session {
namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;
using Request = http::request<http::empty_body>;
}  // namespace http_session

template <typename Derived>
class HttpSession : public std::enable_shared_from_this<Derived> {
 public:
  using Request = http_session::Request;

  explicit HttpSession(http_session::tcp::socket socket) : stream_(std::move(socket)) {}
  void start() { read(); }
  /// From any thread: shuts the connection down on its own executor.
  void close() {
    http_session::asio::post(stream_.get_executor(), [self = this->shared_from_this()] {
      boost::system::error_code ignored;
      self->stream_.socket().shutdown(http_session::tcp::socket::shutdown_both, ignored);
      self->stream_.close();
    });
  }

 protected:
  void read() {
    namespace http = http_session::http;
    parser_.emplace();
    parser_->header_limit(8 * 1024);
    parser_->body_limit(0);
    stream_.expires_after(std::chrono::seconds(10));
    http::async_read(stream_, buffer_, *parser_,
                     [self = this->shared_from_this()](boost::beast::error_code ec, std::size_t) {
                       if (ec) {
                         self->stream_.close();
                         return;
                       }
                       self->respond(self->parser_->release());
                     });
  }

  /// A fresh response in the request's HTTP version and keep-alive.
  void begin(const Request& req) {
    res_ = {};
    res_.version(req.version());
    res_.keep_alive(req.keep_alive());
    res_.set(http_session::http::field::server, "uavrouted");
  }

  /// Writes res_, then reads the next request (or ends a closing one).
  void send() {
    res_.prepare_payload();
    http_session::http::async_write(
        stream_, res_, [self = this->shared_from_this()](boost::beast::error_code ec, std::size_t) {
          if (ec || !self->res_.keep_alive()) {
            boost::system::error_code ignored;
            self->stream_.socket().shutdown(http_session::tcp::socket::shutdown_send, ignored);
            return;
          }
          self->read();
        });
  }

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_{8 * 1024};
  std::optional<http_session::http::request_parser<http_session::http::empty_body>> parser_;
  http_session::http::response<http_session::http::string_body> res_;
};

/// The token of "Authorization: Bearer TOKEN", if the request has one.
inline std::optional<std::string_view> bearer_token(const http_session::Request& req) {
  const auto it = req.find(http_session::http::field::authorization);
  if (it == req.end()) return std::nullopt;
  const std::string_view v(it->value().data(), it->value().size());
  constexpr std::string_view kBearer = "Bearer ";
  if (v.size() <= kBearer.size() || v.substr(0, kBearer.size()) != kBearer) return std::nullopt;
  return v.substr(kBearer.size());
}

/// Accepts on `acceptor` (each socket on a strand of its own) until
/// `stopped`, handing every socket to `on_socket`; an accept error is
/// logged under `what` and retried 200 ms later on `retry`.
inline void accept_forever(http_session::asio::io_context& io,
                           http_session::tcp::acceptor& acceptor,
                           http_session::asio::steady_timer& retry,
                           const std::atomic<bool>& stopped, const char* what,
                           std::function<void(http_session::tcp::socket)> on_socket) {
  namespace asio = http_session::asio;
  if (stopped) return;
  acceptor.async_accept(
      asio::make_strand(io), [&io, &acceptor, &retry, &stopped, what, on_socket](
                                 boost::beast::error_code ec, http_session::tcp::socket socket) {
        if (stopped || ec == asio::error::operation_aborted) return;
        if (ec) {
          spdlog::warn("{}: accept: {}", what, ec.message());
          retry.expires_after(std::chrono::milliseconds(200));
          retry.async_wait(
              [&io, &acceptor, &retry, &stopped, what, on_socket](boost::beast::error_code e) {
                if (!e) accept_forever(io, acceptor, retry, stopped, what, on_socket);
              });
          return;
        }
        on_socket(std::move(socket));
        accept_forever(io, acceptor, retry, stopped, what, on_socket);
      });
}

}  // namespace uavroute::server
