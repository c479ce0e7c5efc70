// The client's side of several servers on one store (docs/deployment.md):
// it follows "moved" errors to a mission's server, and with failover sends
// a call whose server died or went silent to the next one, renewing its
// subscriptions there.
#include <algorithm>
#include <thread>

#include "clients/client/client.hpp"

namespace uavroute::client {

namespace {

constexpr int kMissionMoved = -32014;
constexpr int kMissionRestoring = -32011;
constexpr int kMaxMoves = 8;  // moved answers followed by one call without failover

using Clock = std::chrono::steady_clock;

// Between rounds over every server (all of them down, or all pointing at a
// holder whose lease has not yet run out): a short pause, never a spin.
constexpr std::chrono::milliseconds kRetryPause{50};

}  // namespace

void Client::close_connection() {
  if (!connected_) return;
  connected_ = false;
  boost::system::error_code ignored;
  tls_.reset();
  socket_.close(ignored);
  socket_ = boost::asio::ip::tcp::socket(io_);
  buffer_.consume(buffer_.size());
}

void Client::open_any(std::size_t first) {
  std::string errors;
  for (std::size_t i = 0; i < servers_.size(); ++i) {
    const std::size_t at = (first + i) % servers_.size();
    try {
      open(at);
      return;
    } catch (const RpcError&) {
      throw;  // the server answered and refused (a wrong token)
    } catch (const std::exception& e) {
      close_connection();
      if (servers_.size() == 1) throw;
      errors += std::string(errors.empty() ? "" : "; ") + e.what();
    }
  }
  throw std::runtime_error("no server answered: " + errors);
}

std::size_t Client::index_of(const std::string& address) {
  const auto it = std::find(servers_.begin(), servers_.end(), address);
  if (it != servers_.end()) return static_cast<std::size_t>(it - servers_.begin());
  servers_.push_back(address);  // a server the list did not name: remembered
  return servers_.size() - 1;
}

json Client::wait_response_within(const json& id, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    const auto line = read_line_within(std::max(left, std::chrono::milliseconds(1)));
    if (!line) throw boost::system::system_error(boost::asio::error::timed_out);
    json msg = json::parse(*line);
    if (msg.is_array()) return msg;
    if (!msg.contains("id")) {
      notifications_.push_back(std::move(msg));
      continue;
    }
    if (msg["id"] == id || msg["id"].is_null()) return msg;
  }
}

void Client::note_subscription(const std::string& method, const json& params) {
  if (!params.is_object() || !params.contains("mission") || !params["mission"].is_string()) return;
  const std::string m = params["mission"].get<std::string>();
  const auto it = std::find(subscribed_.begin(), subscribed_.end(), m);
  if (method == "mission.subscribe" && it == subscribed_.end()) subscribed_.push_back(m);
  if (method == "mission.unsubscribe" && it != subscribed_.end()) subscribed_.erase(it);
}

void Client::resubscribe() {
  for (const std::string& m : subscribed_) {
    const json r = call_once("mission.subscribe", {{"mission", m}}, true);
    notifications_.push_back(
        {{"jsonrpc", "2.0"},
         {"method", "session.resumed"},
         {"params",
          {{"mission", m}, {"version", r.value("version", json(nullptr))}, {"server", server()}}}});
  }
}

json Client::call(const std::string& method, const json& params) {
  const bool failover = failover_enabled();
  const auto deadline = Clock::now() + options_.failover;
  int moves = 0;
  std::size_t next = current_;
  for (;;) {
    try {
      if (!connected_) {
        open(next);
        resubscribe();
      }
      json r = call_once(method, params, failover);
      note_subscription(method, params);
      return r;
    } catch (const RpcError& e) {
      const bool moved = e.code() == kMissionMoved && e.data().is_object() &&
                         e.data().contains("owner") && e.data()["owner"].is_string() &&
                         !e.data()["owner"].get<std::string>().empty();
      const bool restoring = e.code() == kMissionRestoring && failover;
      if (!(moved || restoring) || (failover ? Clock::now() >= deadline : ++moves > kMaxMoves))
        throw;
      if (moved) {
        next = index_of(e.data()["owner"].get<std::string>());
        if (next != current_) close_connection();
      }
      if (restoring || next == current_) std::this_thread::sleep_for(kRetryPause);
    } catch (const std::exception&) {
      // The server is gone or silent: whether it did the call is unknown.
      if (!failover || Clock::now() >= deadline) throw;
      close_connection();
      ++failovers_;
      next = (current_ + 1) % servers_.size();
      if (next == 0) std::this_thread::sleep_for(kRetryPause);
    }
  }
}

std::optional<json> Client::next_notification_failover(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    try {
      if (!connected_) {
        // The next server that answers, with the subscriptions renewed.
        call("server.stats", json::object());
      }
      auto n = next_notification_here(std::max(left, std::chrono::milliseconds(0)));
      if (n && n->value("method", "") == "mission.moved" && n->contains("params")) {
        const json& p = (*n)["params"];
        if (p.value("owner", "") != "") {
          close_connection();
          const std::size_t owner = index_of(p["owner"].get<std::string>());
          current_ = owner;
        }
      }
      return n;
    } catch (const RpcError&) {
      throw;
    } catch (const std::exception&) {
      close_connection();
      ++failovers_;
      current_ = (current_ + 1) % servers_.size();
      if (Clock::now() >= deadline) return std::nullopt;
    }
  }
}

}  // namespace uavroute::client
