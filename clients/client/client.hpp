// A blocking C++ client for uavrouted: connect, call, batch, and read
// notifications (after mission.subscribe). One connection, one thread.
#pragma once

#include <chrono>
#include <deque>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility>.
#include <boost/asio.hpp>

namespace uavroute::client {

using nlohmann::json;

/// A JSON-RPC error returned by the server.
class RpcError : public std::runtime_error {
 public:
  RpcError(int code, const std::string& message, json data)
      : std::runtime_error(message), code_(code), data_(std::move(data)) {}
  int code() const { return code_; }
  const json& data() const { return data_; }

 private:
  int code_;
  json data_;
};

class Client {
 public:
  /// Connects to "HOST:PORT"; throws std::runtime_error when it cannot.
  explicit Client(const std::string& address);

  /// One call: the result, or RpcError.
  json call(const std::string& method, const json& params = json::object());
  /// A batch: one response object per call, in order (each has "result" or
  /// "error").
  std::vector<json> batch(const std::vector<std::pair<std::string, json>>& calls);
  /// The next notification (waiting up to `timeout`), or nullopt.
  std::optional<json> next_notification(std::chrono::milliseconds timeout);
  /// Sends a raw line and returns the next raw line (for tests).
  std::string raw(const std::string& line);

 private:
  void send(const std::string& line);
  std::string read_line();  // blocking
  json wait_response(const json& id);

  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;
  boost::asio::streambuf buffer_;
  std::deque<json> notifications_;
  long next_id_ = 1;
};

}  // namespace uavroute::client
