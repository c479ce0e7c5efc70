#include "clients/client/client.hpp"

#include <poll.h>

#include <istream>
#include <string_view>

namespace uavroute::client {

namespace asio = boost::asio;
using asio::ip::tcp;

Client::Client(const std::string& address) : socket_(io_) {
  const auto colon = address.rfind(':');
  if (colon == std::string::npos) throw std::runtime_error("server: expected HOST:PORT");
  tcp::resolver resolver(io_);
  boost::system::error_code ec;
  const auto endpoints = resolver.resolve(address.substr(0, colon), address.substr(colon + 1), ec);
  if (ec) throw std::runtime_error("server: cannot resolve " + address + ": " + ec.message());
  asio::connect(socket_, endpoints, ec);
  if (ec) throw std::runtime_error("server: cannot connect to " + address + ": " + ec.message());
}

void Client::send(const std::string& line) {
  std::string out = line;
  out.push_back('\n');
  asio::write(socket_, asio::buffer(out));
}

std::string Client::read_line() {
  asio::read_until(socket_, buffer_, '\n');
  std::istream in(&buffer_);
  std::string line;
  std::getline(in, line);
  return line;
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

json Client::call(const std::string& method, const json& params) {
  const json id = next_id_++;
  send(json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}}.dump());
  const json r = wait_response(id);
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
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (!notifications_.empty()) {
      json n = std::move(notifications_.front());
      notifications_.pop_front();
      return n;
    }
    // A whole line may already be buffered; otherwise wait for the socket.
    const bool buffered =
        std::string_view(asio::buffer_cast<const char*>(buffer_.data()), buffer_.size())
            .find('\n') != std::string_view::npos;
    if (!buffered) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      pollfd pfd{socket_.native_handle(), POLLIN, 0};
      if (::poll(&pfd, 1, static_cast<int>(left.count())) <= 0) return std::nullopt;
    }
    json msg = json::parse(read_line());
    if (!msg.contains("id")) notifications_.push_back(std::move(msg));
  }
}

std::string Client::raw(const std::string& line) {
  send(line);
  return read_line();
}

}  // namespace uavroute::client
