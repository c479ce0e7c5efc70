// `uavrouted --http HOST:PORT`: the live map (docs/maps.md). Off by
// default; loopback by default when on; a non-loopback address needs
// --token-file, as the JSON-RPC port does (docs/operations.md, "Tokens").
//
// HTTP/1.1 (Boost.Beast), GET only:
//   /            the page (built into the binary from server/http/page/)
//   /map.js, /map.css
//   /leaflet/... Leaflet's files, read at start from where Debian's
//                libjs-leaflet installs them (never copied into the tree)
//   /ws          a WebSocket: the server sends JSON messages (hello, the
//                mission list, every live mission's view, removals) and
//                reads nothing but closes and pings
// With tokens, every request carries one: "Authorization: Bearer TOKEN" or
// "?token=TOKEN" (the page passes its own on to /ws). Bounds: 64
// connections, 8 KiB of headers, no bodies, 10 s per HTTP request, 4 KiB
// per WebSocket message read, and 16 MiB of unsent messages per page (a
// page that falls further behind is closed; it reconnects and starts from
// the whole state again).
#pragma once

#include <utility>  // before Boost 1.74 asio: it needs std::exchange

#include <atomic>
#include <boost/asio.hpp>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "server/http/map_feed.hpp"
#include "server/tokens.hpp"

namespace uavroute::server {

class MapConnection;
class MapSocket;

struct MapFiles {
  std::map<std::string, std::pair<std::string, std::string>> by_path;  // path → (type, body)
  /// The page and Leaflet's files from `leaflet_dir`; std::runtime_error
  /// naming the directory and the Debian package when Leaflet is missing.
  static MapFiles load(const std::string& leaflet_dir);
};

class MapHttp {
 public:
  static constexpr std::size_t kMaxConnections = 64;
  static constexpr std::size_t kMaxBacklog = 16u << 20;

  /// `tokens` null: no token asked. The service outlives this object.
  MapHttp(boost::asio::io_context& io, boost::asio::ip::tcp::acceptor acceptor,
          const TokenSet* tokens, Service& service, MapFiles files, std::string tiles);
  ~MapHttp();
  /// Accepts connections and starts the feed (a thread polling every 100 ms).
  void start();
  /// Stops accepting and the feed, and closes every connection.
  void stop();
  boost::asio::ip::tcp::endpoint local_endpoint() const { return acceptor_.local_endpoint(); }

  // For the connections.
  const MapFiles& files() const { return files_; }
  /// The token set accepts the request's bearer token or its ?token=.
  bool authorized(std::optional<std::string_view> bearer, std::string_view target) const;
  void open_socket(const std::shared_ptr<MapSocket>& socket);

 private:
  void accept_next();
  void broadcast(const std::vector<std::string>& messages);
  template <typename T>
  bool admit(const std::shared_ptr<T>& c);

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  const TokenSet* tokens_;
  MapFeed feed_;
  MapFiles files_;
  boost::asio::steady_timer retry_;
  std::mutex lock_;
  std::list<std::weak_ptr<MapConnection>> http_;
  std::list<std::weak_ptr<MapSocket>> sockets_;
  std::atomic<bool> stopped_{false};
  std::thread poller_;
};

}  // namespace uavroute::server
