#include "server/session.hpp"

#include <spdlog/spdlog.h>

#include "server/net_metrics.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/request_handler.hpp"

namespace uavroute::server {

namespace asio = boost::asio;

namespace {

constexpr std::size_t kReadChunk = 16 * 1024;
constexpr std::size_t kWriteChunk = 1 << 20;  // progress is judged chunk by chunk

}  // namespace

std::string session_error_line(int code, const std::string& field, const std::string& reason) {
  return protocol::dump(
      {{"jsonrpc", "2.0"},
       {"id", nullptr},
       {"error", protocol::error_to_json(protocol::ProtocolError(code, field, reason))}});
}

// ---- Session: start and input ----

Session::Session(std::unique_ptr<Transport> transport, SessionContext& ctx)
    : transport_(std::move(transport)),
      strand_(transport_->socket().get_executor()),
      ctx_(ctx),
      framer_(ctx.limits.max_line),
      gate_(ctx.tokens),
      timer_(strand_) {
  boost::system::error_code ec;
  const auto ep = transport_->socket().remote_endpoint(ec);
  peer_ = ec ? std::string("?") : ep.address().to_string() + ":" + std::to_string(ep.port());
  authenticated_ = gate_.authenticated();
}

Session::~Session() {
  ctx_.registry.remove(this);
}

void Session::start(std::string refusal) {
  auto self = shared_from_this();
  asio::dispatch(strand_, [self, refusal = std::move(refusal)]() mutable {
    self->arm(self->opened_ + self->ctx_.limits.auth_timeout);  // the handshake's deadline
    self->transport_->async_handshake([self, refusal](const boost::system::error_code& ec) {
      if (ec) {
        self->ctx_.metrics.tls_handshake_failures.inc();
        self->close("tls_handshake", ("TLS handshake failed: " + ec.message()).c_str());
        return;
      }
      self->started_ = true;
      if (!refusal.empty()) {
        self->push(refusal, Kind::control);
        self->close_after_write_ = true;
        self->close_label_ = "refused";
        return;
      }
      self->serve();
    });
  });
}

void Session::serve() {
  counted_ = true;
  ctx_.metrics.connections.add(1);
  ctx_.service.stats().connections++;  // server.stats
  ctx_.service.stats().connections_total++;
  spdlog::info("connection from {}{}", peer_, transport_->tls() ? " (TLS)" : "");
  last_input_ = Clock::now();
  arm(next_deadline());
  process_next();
}

void Session::read_more() {
  if (reading_ || closed_ || busy_ || answer_unsent_ > 0 || stopping_ || close_after_write_) return;
  reading_ = true;
  char* room = framer_.prepare(kReadChunk);
  transport_->async_read_some(asio::buffer(room, kReadChunk),
                              [self = shared_from_this()](const boost::system::error_code& ec,
                                                          std::size_t n) { self->on_read(ec, n); });
}

void Session::on_read(const boost::system::error_code& ec, std::size_t n) {
  reading_ = false;
  if (closed_) return;
  if (ec) {
    const bool eof = ec == asio::error::eof || ec == asio::ssl::error::stream_truncated;
    close(eof ? "peer" : "read_error", eof ? "closed by peer" : ec.message().c_str());
    return;
  }
  framer_.commit(n);
  ctx_.metrics.received_bytes.inc(n);
  last_input_ = Clock::now();
  process_next();
}

void Session::process_next() {
  if (closed_ || !started_ || reading_ || busy_ || answer_unsent_ > 0 || close_after_write_) return;
  if (stopping_) {
    begin_shutdown();
    return;
  }
  for (;;) {
    LineFramer::Next next = framer_.next();
    if (next.kind == LineFramer::Kind::none) break;
    line_since_ = {};
    if (next.kind == LineFramer::Kind::oversized) {
      spdlog::warn("{}: request line over {} bytes discarded", peer_, ctx_.limits.max_line);
      push(oversized_line_error(ctx_.limits.max_line), Kind::answer);
      return;
    }
    if (next.line.find_first_not_of(" \t") == std::string::npos) continue;
    if (ctx_.budget.exhausted()) {
      // Answers being written already hold the budget: refuse new work
      // until they drain rather than grow past it.
      ctx_.metrics.overloaded.inc();
      push(session_error_line(
               protocol::kOverloaded, "",
               "server overloaded: unsent output is over --max-output-memory; retry later"),
           Kind::answer);
      return;
    }
    dispatch(std::move(next.line));
    return;
  }
  if (!framer_.partial()) {
    line_since_ = {};
    framer_.shrink();
  } else if (line_since_ == Clock::time_point{}) {
    line_since_ = Clock::now();
    arm(line_since_ + ctx_.limits.line_timeout);
  }
  read_more();
}

// ---- Session: requests ----

void Session::dispatch(std::string line) {
  busy_ = true;
  ctx_.in_flight++;
  asio::post(ctx_.workers, [self = shared_from_this(), line = std::move(line)] {
    std::string reply;
    bool close_after = false;
    bool subscribed = false;
    bool failed = false;
    try {
      AuthGate::Outcome o = self->gate_.screen(line);
      if (o.pass) {
        reply = handle_line(self->ctx_.service, line, self);
        // A connection that ever subscribed is a listener, never idle.
        subscribed = line.find("mission.subscribe") != std::string::npos &&
                     reply.find("\"subscribed\":true") != std::string::npos;
      } else {
        reply = std::move(o.reply);
        close_after = o.close;
        failed = o.failed;
      }
    } catch (const std::exception& e) {
      spdlog::error("{}: request failed unexpectedly: {}", self->peer_, e.what());
      reply = session_error_line(protocol::kInternalError, "", "internal error");
    }
    const bool authenticated = self->gate_.authenticated();
    self->ctx_.in_flight--;
    asio::post(self->strand_, [self, reply = std::move(reply), close_after, subscribed, failed,
                               authenticated]() mutable {
      self->authenticated_ = authenticated;
      if (failed) {
        self->ctx_.metrics.auth_failures.inc();
        spdlog::warn("{}: session.auth failed ({} of {})", self->peer_, self->gate_.failures(),
                     AuthGate::kMaxFailures);
      }
      self->finish(std::move(reply), close_after, subscribed);
    });
  });
}

void Session::finish(std::string reply, bool close_after, bool subscribed) {
  busy_ = false;
  last_input_ = Clock::now();
  if (subscribed) subscribed_ = true;
  if (closed_) return;
  if (!reply.empty()) push(std::move(reply), Kind::answer);
  if (close_after) {
    close_after_write_ = true;
    close_label_ = "auth_failed";
    if (!writing_) close("auth_failed", "authentication failed");
    return;
  }
  process_next();
}

// ---- Session: output ----

void Session::deliver(std::string line) {
  if (closed_) return;
  const std::size_t n = line.size() + 1;
  const std::size_t before = backlog_.fetch_add(n);
  const char* refused = nullptr;
  // Over the backlog only with lines still unsent: a subscriber that keeps
  // up gets a notification larger than the limit all the same.
  if (before > 0 && before + n > ctx_.limits.max_backlog) {
    refused = "backlog";
  } else if (!ctx_.budget.try_acquire(n)) {
    // A subscriber that keeps up gets its notification even over the
    // budget; one that is behind is the one to let go.
    if (before > 0) {
      refused = "output_budget";
    } else {
      ctx_.budget.acquire(n);
    }
  }
  if (refused) {
    backlog_ -= n;
    asio::post(strand_, [self = shared_from_this(), refused, before] {
      spdlog::warn("{}: {} bytes of notifications unsent (the client is not reading)", self->peer_,
                   before);
      self->close(refused, std::string(refused) == "backlog"
                               ? "notification backlog over --max-backlog"
                               : "output memory over --max-output-memory");
    });
    return;
  }
  asio::post(strand_, [self = shared_from_this(), line = std::move(line), n]() mutable {
    // Closed, or closing after its last line (server.shutdown, a timeout):
    // nothing more goes out.
    if (self->closed_ || self->close_after_write_) {
      self->ctx_.budget.release(n);
      self->backlog_ -= n;
      return;
    }
    self->push(std::move(line), Kind::notification);
  });
}

void Session::push(std::string line, Kind kind) {
  line.push_back('\n');
  const std::size_t n = line.size();
  if (kind != Kind::notification) ctx_.budget.acquire(n);  // notifications took theirs
  if (kind == Kind::answer) answer_unsent_ += n;
  budget_held_ += n;
  queue_.push_back({std::move(line), kind});
  if (!writing_) write_next();
}

void Session::write_next() {
  if (closed_) return;
  if (queue_.empty()) {
    writing_ = false;
    if (close_after_write_) close(close_label_, "closed after its last message");
    return;
  }
  if (!writing_) {
    writing_ = true;
    last_output_ = Clock::now();
    arm(last_output_ + ctx_.limits.write_timeout);
  }
  const Out& front = queue_.front();
  const std::size_t chunk = std::min(front.data.size() - written_, kWriteChunk);
  transport_->async_write(asio::buffer(front.data.data() + written_, chunk),
                          [self = shared_from_this()](const boost::system::error_code& ec,
                                                      std::size_t n) { self->on_written(ec, n); });
}

void Session::on_written(const boost::system::error_code& ec, std::size_t n) {
  if (closed_) return;
  if (ec) {
    close("write_error", ec.message().c_str());
    return;
  }
  ctx_.metrics.sent_bytes.inc(n);
  last_output_ = Clock::now();
  written_ += n;
  bool answered = false;
  if (written_ == queue_.front().data.size()) {
    const Out& done = queue_.front();
    const std::size_t size = done.data.size();
    ctx_.budget.release(size);
    budget_held_ -= size;
    if (done.kind == Kind::answer) answer_unsent_ -= size, answered = answer_unsent_ == 0;
    if (done.kind == Kind::notification) backlog_ -= size;
    queue_.pop_front();
    written_ = 0;
  }
  write_next();
  if (answered) process_next();
}

// ---- Session: shutdown, timeouts, close ----

void Session::shutdown() {
  asio::post(strand_, [self = shared_from_this()] {
    self->stopping_ = true;
    self->begin_shutdown();
  });
}

void Session::begin_shutdown() {
  if (closed_ || close_after_write_) return;
  if (!started_) {
    close("shutdown", "server shutting down");
    return;
  }
  if (busy_) return;  // finish() comes back here once the answer is queued
  push(R"({"jsonrpc":"2.0","method":"server.shutdown","params":{}})", Kind::control);
  close_after_write_ = true;
  close_label_ = "shutdown";
}

void Session::force_close() {
  asio::post(strand_,
             [self = shared_from_this()] { self->close("shutdown", "shutdown grace over"); });
}

void Session::close(const char* label, const char* why) {
  if (closed_.exchange(true)) return;
  spdlog::info("connection from {} closed: {}", peer_, why);
  ctx_.metrics.closed.with(label).inc();
  timer_.cancel();
  transport_->close();
  // What was never written gives its budget back now; the buffers stay
  // until the cancelled operations have completed.
  ctx_.budget.release(budget_held_);
  budget_held_ = 0;
  answer_unsent_ = 0;
  if (counted_) {
    ctx_.metrics.connections.sub(1);
    ctx_.service.stats().connections--;
  }
  ctx_.registry.remove(this);
  ctx_.service.forget(this);
}

}  // namespace uavroute::server
