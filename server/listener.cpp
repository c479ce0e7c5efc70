#include "server/listener.hpp"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "server/net_metrics.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"

namespace uavroute::server {

namespace asio = boost::asio;
using asio::ip::tcp;

namespace {

constexpr std::chrono::milliseconds kFirstBackoff{10};
constexpr std::chrono::milliseconds kMaxBackoff{1000};
constexpr int kMaxShedAtOnce = 256;

std::string overloaded(const std::string& why) {
  return protocol::dump({{"jsonrpc", "2.0"},
                         {"id", nullptr},
                         {"error", protocol::error_to_json(protocol::ProtocolError(
                                       protocol::kOverloaded, "", "server overloaded: " + why))}});
}

int open_reserve() {
  return ::open("/dev/null", O_RDONLY | O_CLOEXEC);
}

}  // namespace

Listener::Listener(asio::io_context& io, tcp::acceptor acceptor, SessionContext& ctx,
                   asio::ssl::context* tls)
    : io_(io),
      acceptor_(std::move(acceptor)),
      ctx_(ctx),
      tls_(tls),
      backoff_timer_(io),
      reserve_fd_(open_reserve()),
      fd_refusal_(overloaded("out of file descriptors; retry later") + "\n") {}

Listener::~Listener() {
  if (reserve_fd_ >= 0) ::close(reserve_fd_);
}

void Listener::start() {
  accept_next();
}

void Listener::accept_next() {
  if (stopped_) return;
  acceptor_.async_accept(asio::make_strand(io_),
                         [this](const boost::system::error_code& ec, tcp::socket socket) {
                           on_accept(ec, std::move(socket));
                         });
}

std::unique_ptr<Transport> Listener::transport(tcp::socket socket) {
  if (tls_) return make_tls_transport(std::move(socket), *tls_);
  return make_plain_transport(std::move(socket));
}

void Listener::on_accept(const boost::system::error_code& ec, tcp::socket socket) {
  if (stopped_ || ec == asio::error::operation_aborted) return;
  if (ec) {
    on_error(ec);
    return;
  }
  if (errors_in_row_ > 0) {
    spdlog::info("accepting again after {} accept error(s)", errors_in_row_);
    errors_in_row_ = 0;
    backoff_ = std::chrono::milliseconds{0};
  }
  boost::system::error_code ignored;
  socket.set_option(tcp::no_delay(true), ignored);
  ctx_.metrics.accepted.inc();
  auto session = std::make_shared<Session>(transport(std::move(socket)), ctx_);
  // A refused connection is registered too, so that shutdown reaches it
  // while its refusal is being written.
  const bool full = ctx_.registry.size() >= ctx_.limits.max_connections;
  ctx_.registry.add(session);
  if (full) {
    ctx_.metrics.refused.with("max_connections").inc();
    spdlog::warn("{}: refused: {} connections open (--max-connections)", session->peer(),
                 ctx_.limits.max_connections);
    session->start(overloaded(std::to_string(ctx_.limits.max_connections) +
                              " connections open (--max-connections); retry later"));
  } else {
    session->start();
  }
  accept_next();
}

void Listener::on_error(const boost::system::error_code& ec) {
  ctx_.metrics.accept_errors.inc();
  if (ec.value() == EMFILE || ec.value() == ENFILE) shed_waiting();
  backoff_ = backoff_.count() == 0 ? kFirstBackoff : std::min(backoff_ * 2, kMaxBackoff);
  if (errors_in_row_++ % 100 == 0) {
    spdlog::warn("accept: {} ({} in a row); retrying in {} ms", ec.message(), errors_in_row_,
                 backoff_.count());
  }
  backoff_timer_.expires_after(backoff_);
  backoff_timer_.async_wait([this](const boost::system::error_code& e) {
    if (!e) accept_next();
  });
}

void Listener::shed_waiting() {
  // Out of descriptors: free the reserve, take one waiting client, tell it
  // why (plain TCP only: a TLS client could not read a plain line), close
  // it, take the reserve back; and so on for every client waiting, so that
  // none is left hanging in the backlog.
  for (int shed = 0; shed < kMaxShedAtOnce; ++shed) {
    if (reserve_fd_ < 0) reserve_fd_ = open_reserve();
    if (reserve_fd_ < 0) return;
    ::close(reserve_fd_);
    reserve_fd_ = -1;
    const int fd =
        ::accept4(acceptor_.native_handle(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd >= 0) {
      if (!tls_) {
        [[maybe_unused]] const auto sent =
            ::send(fd, fd_refusal_.data(), fd_refusal_.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      }
      ::close(fd);
      ctx_.metrics.refused.with("fd_exhausted").inc();
    }
    reserve_fd_ = open_reserve();
    if (fd < 0) return;  // nobody else waiting (or the reserve did not suffice)
  }
}

void Listener::stop() {
  stopped_ = true;
  boost::system::error_code ignored;
  acceptor_.close(ignored);
  backoff_timer_.cancel();
  ctx_.registry.for_each([](Session& s) { s.shutdown(); });
}

void Listener::force_close_all() {
  ctx_.registry.for_each([](Session& s) { s.force_close(); });
}

}  // namespace uavroute::server
