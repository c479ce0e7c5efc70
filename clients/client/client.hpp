// A blocking C++ client for uavrouted: connect (plain TCP or TLS, with an
// access token), call, batch, and read notifications (after
// mission.subscribe). One connection, one thread.
#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility>.
#include <boost/asio.hpp>
#include <boost/asio/ssl.hpp>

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

struct TlsOptions {
  /// PEM file of the certificates to trust; empty: the system's.
  std::string ca_file;
  /// The name the certificate must carry (and SNI); empty: the host of
  /// the address. An IP address is checked against the IP names.
  std::string server_name;
  /// Check the server's certificate (turn off only for tests).
  bool verify = true;
};

struct ClientOptions {
  /// Presented with session.auth right after connecting.
  std::optional<std::string> token;
  /// Speak TLS.
  std::optional<TlsOptions> tls;
  /// Failover across the listed servers (docs/deployment.md): how long one
  /// call keeps trying (the servers in turn, the owner a "moved" error
  /// names, a mission being restored) before it gives up; 0: never.
  std::chrono::milliseconds failover{0};
  /// With failover: how long one request waits for its answer before its
  /// server is taken for dead (a paused server accepts and never answers).
  std::chrono::milliseconds request_timeout{5000};
};

/// "a:7878,b:7878" → {"a:7878", "b:7878"}; std::runtime_error for an empty one.
std::vector<std::string> split_servers(const std::string& list);

/// The first token of a token file (one a line, '#' comments and blank
/// lines skipped); throws std::runtime_error naming the file.
std::string read_token_file(const std::string& path);

class Client {
 public:
  /// Connects to "HOST:PORT" (or "[IPV6]:PORT"), with TLS and session.auth
  /// when the options ask; throws std::runtime_error when it cannot
  /// (RpcError when the server refuses the token). A list "a:7878,b:7878"
  /// names several servers sharing a store: the first that answers is used.
  explicit Client(const std::string& address, ClientOptions options = {});
  ~Client();

  /// One call: the result, or RpcError. A "moved" error (-32014) is
  /// followed to the mission's server. With failover, a call whose server
  /// dies or stops answering is sent again to the next one (its outcome was
  /// unknown: a repeated add may answer "duplicate id"), until
  /// options.failover has passed; subscriptions are renewed on the new
  /// server, each announced by a `session.resumed` notification
  /// {mission, version, server} (read the routes if the version is newer
  /// than the last one seen).
  json call(const std::string& method, const json& params = json::object());
  /// The server this client is connected to now.
  const std::string& server() const { return servers_[current_]; }
  /// Servers given up on (dead or silent) and left for the next, since the start.
  std::size_t failovers() const { return failovers_; }
  /// A batch: one response object per call, in order (each has "result" or
  /// "error").
  std::vector<json> batch(const std::vector<std::pair<std::string, json>>& calls);
  /// The next notification (waiting up to `timeout`), or nullopt. With
  /// failover, a server lost meanwhile (or a `mission.moved` notification)
  /// moves the subscriptions to the next one.
  std::optional<json> next_notification(std::chrono::milliseconds timeout);
  /// Sends a raw line and returns the next raw line (for tests).
  std::string raw(const std::string& line);

 private:
  void connect(const std::string& host, const std::string& port, const ClientOptions& options);
  // Failover (failover.cpp).
  void open(std::size_t index);  // connects to servers_[index] and authenticates
  void open_any(std::size_t first);
  void close_connection();
  json call_once(const std::string& method, const json& params, bool timed);
  void resubscribe();
  std::optional<json> next_notification_here(std::chrono::milliseconds timeout);
  std::optional<json> next_notification_failover(std::chrono::milliseconds timeout);
  void note_subscription(const std::string& method, const json& params);
  std::size_t index_of(const std::string& address);
  bool failover_enabled() const { return options_.failover.count() > 0; }
  void send(const std::string& line);
  std::string read_line();  // blocking
  std::optional<std::string> read_line_within(std::chrono::milliseconds timeout);
  bool line_buffered() const;
  json wait_response(const json& id);
  json wait_response_within(const json& id, std::chrono::milliseconds timeout);

  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;
  std::unique_ptr<boost::asio::ssl::context> tls_context_;
  std::unique_ptr<boost::asio::ssl::stream<boost::asio::ip::tcp::socket&>> tls_;
  boost::asio::streambuf buffer_;
  std::deque<json> notifications_;
  long next_id_ = 1;
  ClientOptions options_;
  std::vector<std::string> servers_;
  std::size_t current_ = 0;
  bool connected_ = false;
  std::size_t failovers_ = 0;
  std::vector<std::string> subscribed_;
};

}  // namespace uavroute::client
