// Several uavrouted processes on one PostgreSQL database, for the failover
// tests and the failover benchmark: each on a loopback port of its own,
// kept across restarts, so a client's server list stays right.
#pragma once

#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace uavroute::testing {

/// A free TCP port on 127.0.0.1 (bound, read, released).
inline int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    ::close(fd);
    throw std::runtime_error("no free port");
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

class StoreServer {
 public:
  /// uavrouted --store URL on 127.0.0.1:PORT (a free one), with `extra`.
  StoreServer(std::string binary, std::string url, std::vector<std::string> extra)
      : binary_(std::move(binary)), url_(std::move(url)), extra_(std::move(extra)) {
    address_ = "127.0.0.1:" + std::to_string(free_loopback_port());
    start();
  }
  ~StoreServer() { stop(SIGTERM); }
  StoreServer(const StoreServer&) = delete;
  StoreServer& operator=(const StoreServer&) = delete;

  /// Starts it (again) on its address; returns once it listens.
  void start() {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    std::vector<std::string> args = {binary_, "--listen",    address_, "--store",
                                     url_,    "--log-level", "error"};
    args.insert(args.end(), extra_.begin(), extra_.end());
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    if (rc != 0) throw std::runtime_error("cannot start " + binary_);
    std::string line;
    char c;
    while (read(out[0], &c, 1) == 1 && c != '\n')
      line.push_back(c);
    close(out[0]);
    if (line.rfind("listening on ", 0) != 0) {
      stop(SIGKILL);
      throw std::runtime_error("uavrouted did not start: '" + line + "'");
    }
  }
  /// Sends `sig`; SIGKILL and SIGTERM also wait for the end.
  void signal(int sig) {
    if (pid_ > 0) ::kill(pid_, sig);
    if (sig == SIGKILL || sig == SIGTERM) reap();
  }
  void stop(int sig) {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGCONT);  // a stopped process cannot act on SIGTERM
    signal(sig);
  }
  bool running() const { return pid_ > 0; }
  const std::string& address() const { return address_; }

 private:
  void reap() {
    int status = 0;
    if (pid_ > 0) ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  std::string binary_, url_;
  std::vector<std::string> extra_;
  std::string address_;
  pid_t pid_ = -1;
};

/// "a,b,c" of the servers' addresses.
template <class Servers>
std::string server_list(const Servers& servers) {
  std::string out;
  for (const auto& s : servers)
    out += (out.empty() ? "" : ",") + s->address();
  return out;
}

}  // namespace uavroute::testing
