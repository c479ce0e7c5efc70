// One client connection: newline-framed JSON-RPC with a line-size cap, one
// request in flight at a time (so a connection's requests apply in the order
// sent), a bounded write queue (a subscriber that stops reading is
// disconnected rather than allowed to stall the server), and delivery of
// notifications from any thread.
#pragma once

// Boost 1.74's asio/awaitable.hpp uses std::exchange without <utility>.
#include <utility>

#include <boost/asio.hpp>
#include <deque>
#include <memory>
#include <string>

#include "server/service.hpp"

namespace uavroute::server {

struct SessionLimits {
  std::size_t max_line = 1 << 20;          // bytes in one request line
  std::size_t max_queue_bytes = 16 << 20;  // unsent output before disconnecting
};

class Session : public Subscriber, public std::enable_shared_from_this<Session> {
 public:
  Session(boost::asio::ip::tcp::socket socket, Service& service, boost::asio::thread_pool& workers,
          SessionLimits limits);
  ~Session() override;

  void start();
  void deliver(std::string line) override;
  /// Tells the client the server is going away, then closes.
  void shutdown();
  std::string peer() const { return peer_; }

 private:
  void read_more();
  void process_next();
  void enqueue(std::string line);
  void write_next();
  void close(const char* why);

  boost::asio::ip::tcp::socket socket_;
  boost::asio::strand<boost::asio::any_io_executor> strand_;
  Service& service_;
  boost::asio::thread_pool& workers_;
  SessionLimits limits_;
  std::string peer_;
  std::string input_;
  std::array<char, 64 * 1024> chunk_{};
  bool discarding_ = false;  // dropping the rest of an oversized line
  bool busy_ = false;        // a request is being handled
  bool reading_ = false;
  bool closed_ = false;
  bool close_after_write_ = false;
  std::deque<std::string> queue_;
  std::size_t queued_bytes_ = 0;
  bool writing_ = false;
};

}  // namespace uavroute::server
