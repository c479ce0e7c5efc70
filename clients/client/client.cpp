#include "clients/client/client.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <istream>
#include <string_view>

namespace uavroute::client {

namespace asio = boost::asio;
namespace ssl = boost::asio::ssl;
using asio::ip::tcp;

namespace {

std::pair<std::string, std::string> split_address(const std::string& address) {
  if (!address.empty() && address.front() == '[') {
    const auto close = address.find(']');
    if (close != std::string::npos && close + 1 < address.size() && address[close + 1] == ':') {
      return {address.substr(1, close - 1), address.substr(close + 2)};
    }
  } else if (const auto colon = address.rfind(':'); colon != std::string::npos) {
    return {address.substr(0, colon), address.substr(colon + 1)};
  }
  throw std::runtime_error("server: expected HOST:PORT, not '" + address + "'");
}

}  // namespace

std::string read_token_file(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("token file " + path + ": cannot read: " + std::strerror(errno));
  std::string line;
  while (std::getline(in, line)) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    const auto e = line.find_last_not_of(" \t\r");
    return line.substr(b, e - b + 1);
  }
  throw std::runtime_error("token file " + path + ": no token in it");
}

std::vector<std::string> split_servers(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = list.find(',', start);
    std::string one = list.substr(start, comma == std::string::npos ? comma : comma - start);
    if (one.empty()) throw std::runtime_error("server: an empty address in '" + list + "'");
    out.push_back(std::move(one));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

Client::Client(const std::string& address, ClientOptions options)
    : socket_(io_), options_(std::move(options)), servers_(split_servers(address)) {
  open_any(0);
}

void Client::open(std::size_t index) {
  close_connection();
  current_ = index;
  const std::string& address = servers_[index];
  const auto [host, port] = split_address(address);
  try {
    connect(host, port, options_);
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("server: " + address + ": " + e.what());
  }
  connected_ = true;
  if (options_.token) call_once("session.auth", {{"token", *options_.token}}, failover_enabled());
}

Client::~Client() = default;

void Client::connect(const std::string& host, const std::string& port,
                     const ClientOptions& options) {
  tcp::resolver resolver(io_);
  boost::system::error_code ec;
  const auto endpoints = resolver.resolve(host, port, ec);
  const std::string address =
      host.find(':') == std::string::npos ? host + ":" + port : "[" + host + "]:" + port;
  if (ec) throw std::runtime_error("server: cannot resolve " + address + ": " + ec.message());
  asio::connect(socket_, endpoints, ec);
  if (ec) throw std::runtime_error("server: cannot connect to " + address + ": " + ec.message());
  socket_.set_option(tcp::no_delay(true), ec);
  if (!options.tls) return;
  const TlsOptions& t = *options.tls;
  tls_context_ = std::make_unique<ssl::context>(ssl::context::tls_client);
  tls_context_->set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 |
                            ssl::context::no_sslv3 | ssl::context::no_tlsv1 |
                            ssl::context::no_tlsv1_1);
  if (t.ca_file.empty()) {
    tls_context_->set_default_verify_paths();
  } else {
    tls_context_->load_verify_file(t.ca_file, ec);
    if (ec) throw std::runtime_error("TLS CA file " + t.ca_file + ": " + ec.message());
  }
  tls_ = std::make_unique<ssl::stream<tcp::socket&>>(socket_, *tls_context_);
  const std::string name = t.server_name.empty() ? host : t.server_name;
  boost::system::error_code not_ip;
  asio::ip::make_address(name, not_ip);
  if (not_ip) SSL_set_tlsext_host_name(tls_->native_handle(), name.c_str());  // SNI: names only
  if (t.verify) {
    tls_->set_verify_mode(ssl::verify_peer);
    tls_->set_verify_callback(ssl::host_name_verification(name));
  } else {
    tls_->set_verify_mode(ssl::verify_none);
  }
  tls_->handshake(ssl::stream_base::client, ec);
  if (ec) throw std::runtime_error("TLS handshake with " + name + " failed: " + ec.message());
}

void Client::send(const std::string& line) {
  std::string out = line;
  out.push_back('\n');
  if (tls_) {
    asio::write(*tls_, asio::buffer(out));
  } else {
    asio::write(socket_, asio::buffer(out));
  }
}

std::string Client::read_line() {
  if (tls_) {
    asio::read_until(*tls_, buffer_, '\n');
  } else {
    asio::read_until(socket_, buffer_, '\n');
  }
  std::istream in(&buffer_);
  std::string line;
  std::getline(in, line);
  return line;
}

bool Client::line_buffered() const {
  const std::string_view data(asio::buffer_cast<const char*>(buffer_.data()), buffer_.size());
  return data.find('\n') != std::string_view::npos;
}

std::optional<std::string> Client::read_line_within(std::chrono::milliseconds timeout) {
  if (line_buffered()) return read_line();
  // An asynchronous read bounded by the io_context's run time: this works
  // for TLS too, where data can wait inside the TLS layer unseen by poll().
  bool done = false;
  boost::system::error_code result;
  auto handler = [&](const boost::system::error_code& ec, std::size_t) {
    done = true;
    result = ec;
  };
  io_.restart();
  if (tls_) {
    asio::async_read_until(*tls_, buffer_, '\n', handler);
  } else {
    asio::async_read_until(socket_, buffer_, '\n', handler);
  }
  io_.run_for(timeout);
  if (!done) {
    boost::system::error_code ignored;
    socket_.cancel(ignored);
    io_.restart();
    io_.run();  // the handler completes (aborted, or with the data just in)
  }
  if (result == asio::error::operation_aborted && !line_buffered()) return std::nullopt;
  if (result && result != asio::error::operation_aborted) throw boost::system::system_error(result);
  return read_line();
}

json Client::wait_response(const json& id) {
  for (;;) {
    json msg = json::parse(read_line());
    if (msg.is_array()) return msg;
    if (!msg.contains("id")) {
      notifications_.push_back(std::move(msg));
      continue;
    }
    if (msg["id"] == id || msg["id"].is_null()) return msg;
  }
}

json Client::call_once(const std::string& method, const json& params, bool timed) {
  const json id = next_id_++;
  send(json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}}.dump());
  const json r = timed ? wait_response_within(id, options_.request_timeout) : wait_response(id);
  if (r.contains("error")) {
    const json& e = r["error"];
    throw RpcError(e.value("code", 0), e.value("message", std::string("error")),
                   e.value("data", json(nullptr)));
  }
  return r["result"];
}

std::vector<json> Client::batch(const std::vector<std::pair<std::string, json>>& calls) {
  json req = json::array();
  std::vector<json> ids;
  for (const auto& [method, params] : calls) {
    ids.push_back(next_id_++);
    req.push_back({{"jsonrpc", "2.0"}, {"id", ids.back()}, {"method", method}, {"params", params}});
  }
  send(req.dump());
  json r;
  for (;;) {
    r = json::parse(read_line());
    if (r.is_array()) break;
    if (!r.contains("id")) notifications_.push_back(r);
  }
  std::vector<json> out;
  for (const json& id : ids) {
    for (const json& m : r) {
      if (m["id"] == id) out.push_back(m);
    }
  }
  return out;
}

std::optional<json> Client::next_notification(std::chrono::milliseconds timeout) {
  if (failover_enabled()) return next_notification_failover(timeout);
  return next_notification_here(timeout);
}

std::optional<json> Client::next_notification_here(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (!notifications_.empty()) {
      json n = std::move(notifications_.front());
      notifications_.pop_front();
      return n;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 && !line_buffered()) return std::nullopt;
    const auto line = read_line_within(std::max(left, std::chrono::milliseconds(0)));
    if (!line) return std::nullopt;
    json msg = json::parse(*line);
    if (!msg.contains("id")) notifications_.push_back(std::move(msg));
  }
}

std::string Client::raw(const std::string& line) {
  send(line);
  return read_line();
}

}  // namespace uavroute::client
