#include "server/metrics_http.hpp"

#include "server/http_session.hpp"

namespace uavroute::server {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using asio::ip::tcp;

class MetricsHttpConnection : public HttpSession<MetricsHttpConnection> {
 public:
  MetricsHttpConnection(tcp::socket socket, const TokenSet* tokens,
                        const metrics::Registry& registry)
      : HttpSession(std::move(socket)), tokens_(tokens), registry_(registry) {}

 private:
  friend class HttpSession<MetricsHttpConnection>;

  void respond(const Request& req) {
    begin(req);
    const std::string target(req.target().substr(0, req.target().find('?')));
    if (req.method() != http::verb::get) {
      reply(http::status::method_not_allowed, "only GET\n");
      res_.set(http::field::allow, "GET");
    } else if (target != "/metrics") {
      reply(http::status::not_found, "not found: GET /metrics\n");
    } else if (!authorized(req)) {
      reply(http::status::unauthorized, "unauthorized: Authorization: Bearer TOKEN\n");
      res_.set(http::field::www_authenticate, "Bearer realm=\"uavrouted\"");
    } else {
      res_.result(http::status::ok);
      res_.set(http::field::content_type, metrics::kContentType);
      res_.body() = registry_.render();
    }
    send();
  }

  void reply(http::status status, const char* text) {
    res_.result(status);
    res_.set(http::field::content_type, "text/plain; charset=utf-8");
    res_.body() = text;
  }

  bool authorized(const Request& req) const {
    if (!tokens_) return true;
    const auto token = bearer_token(req);
    return token && tokens_->accepts(*token);
  }

  const TokenSet* tokens_;
  const metrics::Registry& registry_;
};

MetricsHttp::MetricsHttp(asio::io_context& io, tcp::acceptor acceptor, const TokenSet* tokens,
                         const metrics::Registry& registry)
    : io_(io), acceptor_(std::move(acceptor)), tokens_(tokens), registry_(registry), retry_(io) {}

void MetricsHttp::start() {
  accept_next();
}

void MetricsHttp::accept_next() {
  accept_forever(io_, acceptor_, retry_, stopped_, "metrics", [this](tcp::socket socket) {
    auto conn = std::make_shared<MetricsHttpConnection>(std::move(socket), tokens_, registry_);
    {
      std::lock_guard<std::mutex> g(lock_);
      open_.remove_if([](const auto& w) { return w.expired(); });
      if (open_.size() >= kMaxConnections) {
        conn.reset();  // closes the socket: a scraper needs one connection
      } else {
        open_.push_back(conn);
      }
    }
    if (conn) conn->start();
  });
}

void MetricsHttp::stop() {
  stopped_ = true;
  boost::system::error_code ignored;
  acceptor_.close(ignored);
  retry_.cancel();
  std::lock_guard<std::mutex> g(lock_);
  for (auto& w : open_) {
    if (auto c = w.lock()) c->close();
  }
}

}  // namespace uavroute::server
