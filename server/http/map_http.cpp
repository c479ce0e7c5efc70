#include "server/http/map_http.hpp"

#include <spdlog/spdlog.h>

#include <boost/beast/websocket.hpp>
#include <deque>
#include <optional>

#include "server/http_session.hpp"

namespace uavroute::server {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using asio::ip::tcp;
using Request = http::request<http::empty_body>;

// One page's WebSocket: a queue of messages, one write in flight.
class MapSocket : public std::enable_shared_from_this<MapSocket> {
 public:
  explicit MapSocket(tcp::socket s) : ws_(std::move(s)) {}

  void start(const Request& req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(4096);
    ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->accepted_ = true;
      if (!self->out_.empty()) self->write();
      self->read();
    });
  }
  void send(std::string msg) {
    asio::post(ws_.get_executor(), [self = shared_from_this(), m = std::move(msg)]() mutable {
      self->queue(std::move(m));
    });
  }
  void close() {
    asio::post(ws_.get_executor(), [self = shared_from_this()] {
      self->closed_ = true;
      beast::get_lowest_layer(self->ws_).close();
    });
  }

 private:
  void queue(std::string m) {
    if (closed_) return;
    backlog_ += m.size();
    out_.push_back(std::move(m));
    if (backlog_ > MapHttp::kMaxBacklog) {
      // Too far behind: it reconnects and gets the whole state again.
      spdlog::info("map: a page fell {} bytes behind; closing it", backlog_);
      closed_ = true;
      beast::get_lowest_layer(ws_).close();
      return;
    }
    if (accepted_ && out_.size() == 1) write();
  }
  void write() {
    ws_.text(true);
    ws_.async_write(asio::buffer(out_.front()),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      if (ec) return;
                      self->backlog_ -= self->out_.front().size();
                      self->out_.pop_front();
                      if (!self->out_.empty()) self->write();
                    });
  }
  void read() {
    ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;                       // closed, or a message over the limit
      self->in_.consume(self->in_.size());  // the page has nothing to say
      self->read();
    });
  }

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer in_;
  std::deque<std::string> out_;
  std::size_t backlog_ = 0;
  bool accepted_ = false;
  bool closed_ = false;
};

class MapConnection : public HttpSession<MapConnection> {
 public:
  MapConnection(tcp::socket socket, MapHttp& server)
      : HttpSession(std::move(socket)), server_(server) {}

 private:
  friend class HttpSession<MapConnection>;

  void respond(Request req) {
    const std::string_view target(req.target().data(), req.target().size());
    const std::string_view path = target.substr(0, target.find('?'));
    begin(req);
    if (req.method() != http::verb::get) {
      reply(http::status::method_not_allowed, "text/plain", "only GET\n");
    } else if (!server_.authorized(bearer_token(req), target)) {
      reply(http::status::unauthorized, "text/plain",
            "unauthorized: open the page with ?token=TOKEN (or send Authorization: Bearer)\n");
    } else if (path == "/ws" && websocket::is_upgrade(req)) {
      auto socket = std::make_shared<MapSocket>(stream_.release_socket());
      server_.open_socket(socket);
      socket->start(req);
      return;
    } else if (const auto it =
                   server_.files().by_path.find(std::string(path == "/" ? "/index.html" : path));
               it != server_.files().by_path.end()) {
      reply(http::status::ok, it->second.first, it->second.second);
      res_.set(http::field::cache_control, "no-cache");
    } else {
      reply(http::status::not_found, "text/plain", "not found\n");
    }
    send();
  }

  void reply(http::status status, const std::string& type, const std::string& body) {
    res_.result(status);
    res_.set(http::field::content_type, type);
    res_.set("X-Content-Type-Options", "nosniff");
    res_.set("Content-Security-Policy",
             "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: https: "
             "http:; connect-src 'self'");
    res_.body() = body;
  }

  MapHttp& server_;
};

namespace {

// %XX-decoding of a query value.
std::string decoded(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      const std::string hex(s.substr(i + 1, 2));
      char* end = nullptr;
      const long v = std::strtol(hex.c_str(), &end, 16);
      if (end == hex.c_str() + 2) {
        out += static_cast<char>(v);
        i += 2;
        continue;
      }
    }
    out += s[i] == '+' ? ' ' : s[i];
  }
  return out;
}

}  // namespace

bool MapHttp::authorized(std::optional<std::string_view> bearer, std::string_view target) const {
  if (!tokens_) return true;
  if (bearer && tokens_->accepts(*bearer)) return true;
  const auto q = target.find('?');
  if (q == std::string_view::npos) return false;
  std::string_view query = target.substr(q + 1);
  while (!query.empty()) {
    const std::string_view part = query.substr(0, query.find('&'));
    if (part.substr(0, 6) == "token=" && tokens_->accepts(decoded(part.substr(6)))) return true;
    query.remove_prefix(std::min(query.size(), part.size() + 1));
  }
  return false;
}

MapHttp::MapHttp(asio::io_context& io, tcp::acceptor acceptor, const TokenSet* tokens,
                 Service& service, MapFiles files, std::string tiles)
    : io_(io),
      acceptor_(std::move(acceptor)),
      tokens_(tokens),
      feed_(service, std::move(tiles)),
      files_(std::move(files)),
      retry_(io) {}

MapHttp::~MapHttp() {
  stop();
}

void MapHttp::start() {
  accept_next();
  poller_ = std::thread([this] {
    while (!stopped_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (stopped_) break;
      try {
        broadcast(feed_.poll());
      } catch (const std::exception& e) {
        spdlog::warn("map: {}", e.what());
      }
    }
  });
}

template <typename T>
bool MapHttp::admit(const std::shared_ptr<T>&) {
  http_.remove_if([](const auto& w) { return w.expired(); });
  sockets_.remove_if([](const auto& w) { return w.expired(); });
  return http_.size() + sockets_.size() < kMaxConnections;
}

void MapHttp::accept_next() {
  accept_forever(io_, acceptor_, retry_, stopped_, "map", [this](tcp::socket socket) {
    auto conn = std::make_shared<MapConnection>(std::move(socket), *this);
    {
      std::lock_guard<std::mutex> g(lock_);
      if (admit(conn)) {
        http_.push_back(conn);
      } else {
        conn.reset();  // closes the socket
      }
    }
    if (conn) conn->start();
  });
}

void MapHttp::open_socket(const std::shared_ptr<MapSocket>& socket) {
  // Under the lock that broadcasts hold: no message falls between the
  // snapshot and the first broadcast this socket receives.
  std::lock_guard<std::mutex> g(lock_);
  for (auto& m : feed_.snapshot())
    socket->send(std::move(m));
  sockets_.push_back(socket);
}

void MapHttp::broadcast(const std::vector<std::string>& messages) {
  if (messages.empty()) return;
  std::lock_guard<std::mutex> g(lock_);
  for (const auto& w : sockets_) {
    if (auto s = w.lock()) {
      for (const std::string& m : messages)
        s->send(m);
    }
  }
}

void MapHttp::stop() {
  if (stopped_.exchange(true)) {
    if (poller_.joinable()) poller_.join();
    return;
  }
  if (poller_.joinable()) poller_.join();
  boost::system::error_code ignored;
  acceptor_.close(ignored);
  retry_.cancel();
  std::lock_guard<std::mutex> g(lock_);
  for (auto& w : http_)
    if (auto c = w.lock()) c->close();
  for (auto& w : sockets_)
    if (auto s = w.lock()) s->close();
}

}  // namespace uavroute::server
