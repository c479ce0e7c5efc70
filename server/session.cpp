#include "server/session.hpp"

#include <spdlog/spdlog.h>

#include "server/request_handler.hpp"

namespace uavroute::server {

namespace asio = boost::asio;

Session::Session(asio::ip::tcp::socket socket, Service& service, asio::thread_pool& workers,
                 SessionLimits limits)
    : socket_(std::move(socket)),
      strand_(asio::make_strand(socket_.get_executor())),
      service_(service),
      workers_(workers),
      limits_(limits) {
  boost::system::error_code ec;
  const auto ep = socket_.remote_endpoint(ec);
  peer_ = ec ? std::string("?") : ep.address().to_string() + ":" + std::to_string(ep.port());
  service_.stats().connections++;
  service_.stats().connections_total++;
}

Session::~Session() {
  service_.stats().connections--;
}

void Session::start() {
  spdlog::info("connection from {}", peer_);
  asio::dispatch(strand_, [self = shared_from_this()] { self->process_next(); });
}

void Session::read_more() {
  if (reading_ || closed_) return;
  reading_ = true;
  socket_.async_read_some(
      asio::buffer(chunk_),
      asio::bind_executor(strand_,
                          [self = shared_from_this()](boost::system::error_code ec, std::size_t n) {
                            self->reading_ = false;
                            if (ec) {
                              self->close(ec == asio::error::eof ? "closed by peer" : "read error");
                              return;
                            }
                            self->input_.append(self->chunk_.data(), n);
                            self->process_next();
                          }));
}

void Session::process_next() {
  if (closed_ || busy_) return;
  for (;;) {
    const std::size_t nl = input_.find('\n');
    if (discarding_) {
      if (nl == std::string::npos) {
        input_.clear();
        break;
      }
      input_.erase(0, nl + 1);
      discarding_ = false;
      continue;
    }
    if (nl == std::string::npos) {
      if (input_.size() > limits_.max_line) {
        // Over the limit without a newline: answer once, drop the rest of
        // the line, keep the connection.
        spdlog::warn("{}: request line over {} bytes discarded", peer_, limits_.max_line);
        input_.clear();
        discarding_ = true;
        enqueue(oversized_line_error(limits_.max_line));
      }
      break;
    }
    std::string line = input_.substr(0, nl);
    input_.erase(0, nl + 1);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() > limits_.max_line) {
      enqueue(oversized_line_error(limits_.max_line));
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    // Handle it on a worker; the next line waits until the answer is queued.
    busy_ = true;
    asio::post(workers_, [self = shared_from_this(), line = std::move(line)] {
      std::string out = handle_line(self->service_, line, self);
      if (out.find("\"error\"") != std::string::npos) {
        // One log line per failed request (a batch may hold several errors).
        spdlog::info("{}: request failed: {}", self->peer_, out.substr(0, 300));
      }
      asio::post(self->strand_, [self, out = std::move(out)]() mutable {
        self->busy_ = false;
        if (!out.empty()) self->enqueue(std::move(out));
        self->process_next();
      });
    });
    return;
  }
  read_more();
}

void Session::deliver(std::string line) {
  asio::post(strand_, [self = shared_from_this(), line = std::move(line)]() mutable {
    self->enqueue(std::move(line));
  });
}

void Session::enqueue(std::string line) {
  if (closed_) return;
  line.push_back('\n');
  if (queued_bytes_ + line.size() > limits_.max_queue_bytes) {
    spdlog::warn("{}: {} bytes unsent (the client is not reading); disconnecting", peer_,
                 queued_bytes_);
    close("write queue full");
    return;
  }
  queued_bytes_ += line.size();
  queue_.push_back(std::move(line));
  if (!writing_) write_next();
}

void Session::write_next() {
  if (queue_.empty() || closed_) {
    writing_ = false;
    if (close_after_write_) close("server shutting down");
    return;
  }
  writing_ = true;
  asio::async_write(socket_, asio::buffer(queue_.front()),
                    asio::bind_executor(strand_, [self = shared_from_this()](
                                                     boost::system::error_code ec, std::size_t) {
                      if (ec) {
                        self->close("write error");
                        return;
                      }
                      self->queued_bytes_ -= self->queue_.front().size();
                      self->queue_.pop_front();
                      self->write_next();
                    }));
}

void Session::shutdown() {
  asio::post(strand_, [self = shared_from_this()] {
    self->enqueue(R"({"jsonrpc":"2.0","method":"server.shutdown","params":{}})");
    self->close_after_write_ = true;
    if (!self->writing_) self->close("server shutting down");
  });
}

void Session::close(const char* why) {
  if (closed_) return;
  closed_ = true;
  spdlog::info("connection from {} closed: {}", peer_, why);
  boost::system::error_code ec;
  socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  socket_.close(ec);
  service_.forget(this);
}

}  // namespace uavroute::server
