#include "tests/server/server_process.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "clients/client/client.hpp"

namespace uavroute::test {

namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  int pid = -1;
  int out = -1;  // its stdout
  int err = -1;  // its stderr, when captured
};

// fork + exec, so that the limit on open files can be set in the child
// (only async-signal-safe calls between the two).
Child spawn(const std::vector<std::string>& args, unsigned long max_open_files, bool capture_err) {
  int out[2];
  int err[2] = {-1, -1};
  if (::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  if (capture_err && ::pipe2(err, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(out[1], 1);
    if (capture_err) ::dup2(err[1], 2);
    if (max_open_files > 0) {
      rlimit rl{max_open_files, max_open_files};
      ::setrlimit(RLIMIT_NOFILE, &rl);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  if (capture_err) ::close(err[1]);
  return {pid, out[0], err[0]};
}

std::string read_line_fd(int fd) {
  std::string line;
  char c;
  while (::read(fd, &c, 1) == 1 && c != '\n')
    line.push_back(c);
  return line;
}

std::string read_all(int fd) {
  std::string s;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(fd, buf, sizeof buf)) > 0)
    s.append(buf, static_cast<std::size_t>(n));
  return s;
}

std::optional<int> wait_for(int pid, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (Clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

}  // namespace

ServerProcess::ServerProcess(const std::string& data, SpawnOptions options) {
  std::vector<std::string> args = {UAVROUTED_BIN, "--listen",    options.listen, "--data",
                                   data,          "--log-level", "warn",         "--no-fsync"};
  if (options.metrics) args.insert(args.end(), {"--metrics", "127.0.0.1:0"});
  args.insert(args.end(), options.args.begin(), options.args.end());
  const Child c = spawn(args, options.max_open_files, false);
  pid_ = c.pid;
  const std::string line = read_line_fd(c.out);
  if (line.rfind("listening on ", 0) == 0) address_ = line.substr(13);
  if (options.metrics) {
    const std::string m = read_line_fd(c.out);
    const std::string prefix = "metrics on http://";
    if (m.rfind(prefix, 0) == 0)
      metrics_address_ = m.substr(prefix.size(), m.find("/metrics") - prefix.size());
  }
  ::close(c.out);
  if (address_.empty()) {
    stop(SIGKILL);
    throw std::runtime_error("uavrouted did not start (first line: '" + line + "')");
  }
}

ServerProcess::~ServerProcess() {
  stop(SIGTERM);
}

std::optional<int> ServerProcess::stop(int sig, std::chrono::milliseconds timeout) {
  if (pid_ <= 0) return std::nullopt;
  ::kill(pid_, sig);
  auto status = wait_for(pid_, timeout);
  if (!status) {
    ::kill(pid_, SIGKILL);
    int ignored = 0;
    ::waitpid(pid_, &ignored, 0);
  }
  pid_ = -1;
  return status;
}

Exited run_uavrouted(const std::vector<std::string>& args, std::chrono::milliseconds timeout) {
  std::vector<std::string> full = {UAVROUTED_BIN};
  full.insert(full.end(), args.begin(), args.end());
  const Child c = spawn(full, 0, true);
  Exited e;
  // Read both pipes to their ends (the child exits or is killed).
  std::thread err_reader([&] { e.stderr_text = read_all(c.err); });
  std::thread out_reader([&] { e.stdout_text = read_all(c.out); });
  const auto status = wait_for(c.pid, timeout);
  if (!status) {
    ::kill(c.pid, SIGKILL);
    int ignored = 0;
    ::waitpid(c.pid, &ignored, 0);
  }
  err_reader.join();
  out_reader.join();
  ::close(c.err);
  ::close(c.out);
  if (status && WIFEXITED(*status)) e.code = WEXITSTATUS(*status);
  return e;
}

// ---- RawConnection ----

RawConnection::RawConnection(const std::string& address, int receive_buffer) {
  const auto colon = address.rfind(':');
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(static_cast<std::uint16_t>(std::stoi(address.substr(colon + 1))));
  if (::inet_pton(AF_INET, address.substr(0, colon).c_str(), &sa.sin_addr) != 1) {
    throw std::runtime_error("RawConnection: IPv4 addresses only: " + address);
  }
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error("socket failed");
  if (receive_buffer > 0) {
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
  }
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("connect to " + address + " failed");
  }
}

RawConnection::~RawConnection() {
  close();
}

void RawConnection::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool RawConnection::send(const std::string& bytes) {
  std::size_t off = 0;
  while (off < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL);
    if (n <= 0) return false;
    off += static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<std::string> RawConnection::read_line(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      return line;
    }
    if (eof_) return std::nullopt;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) return std::nullopt;
    char buf[65536];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) {
      eof_ = true;
      continue;
    }
    buffer_.append(buf, static_cast<std::size_t>(n));
  }
}

bool RawConnection::closed_within(std::chrono::milliseconds timeout,
                                  std::vector<std::string>* skipped) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    auto line = read_line(left);
    if (line) {
      if (skipped) skipped->push_back(*line);
      continue;
    }
    if (eof_) return true;
  }
  return eof_;
}

// ---- HTTP ----

HttpResponse http_get(const std::string& address, const std::string& target,
                      const std::string& extra_headers) {
  RawConnection c(address);
  c.send("GET " + target + " HTTP/1.1\r\nHost: " + address + "\r\nConnection: close\r\n" +
         extra_headers + "\r\n");
  std::string all;
  while (auto line = c.read_line(std::chrono::seconds(10)))
    all += *line + "\n";
  HttpResponse r;
  const auto end = all.find("\r\n\r\n");
  r.headers = all.substr(0, end);
  r.body = end == std::string::npos ? std::string() : all.substr(end + 4);
  if (all.rfind("HTTP/1.1 ", 0) == 0) r.status = std::stoi(all.substr(9, 3));
  return r;
}

nlohmann::json call_when_restored(client::Client& c, const std::string& method,
                                  const nlohmann::json& params) {
  // A bound against a restore that never ends, not a measure of its speed
  // (the sanitizer build on a loaded machine restores several times slower).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  for (;;) {
    try {
      return c.call(method, params);
    } catch (const client::RpcError& e) {
      if (e.code() != -32011 || std::chrono::steady_clock::now() > deadline) throw;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
}

std::string temp_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("uavroute-e2e-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_private_file(const std::string& path, const std::string& text) {
  {
    std::ofstream out(path, std::ios::trunc);
    out << text;
  }
  ::chmod(path.c_str(), 0600);
}

}  // namespace uavroute::test
