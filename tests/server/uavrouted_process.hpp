// A uavrouted child process for end-to-end tests: started on 127.0.0.1 with
// a port of its own choosing (or run to completion, to see it refuse).
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "clients/client/client.hpp"

extern char** environ;

namespace uavroute::testing {

class UavroutedProcess {
 public:
  /// Starts uavrouted with --data `data` and the given extra arguments, and
  /// waits for its "listening on" line.
  explicit UavroutedProcess(const std::string& data, std::vector<std::string> extra = {}) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    std::vector<std::string> args = {UAVROUTED_BIN, "--listen",    "127.0.0.1:0", "--data",
                                     data,          "--log-level", "warn",        "--no-fsync"};
    args.insert(args.end(), extra.begin(), extra.end());
    pid_ = spawn(args, out[1], -1);
    close(out[1]);
    std::string line;
    char c;
    while (read(out[0], &c, 1) == 1 && c != '\n')
      line.push_back(c);
    close(out[0]);
    if (line.rfind("listening on ", 0) != 0) throw std::runtime_error("no listening line: " + line);
    address_ = line.substr(13);
  }
  ~UavroutedProcess() { stop(SIGTERM); }
  UavroutedProcess(const UavroutedProcess&) = delete;
  UavroutedProcess& operator=(const UavroutedProcess&) = delete;

  void stop(int sig) {
    if (pid_ <= 0) return;
    kill(pid_, sig);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  const std::string& address() const { return address_; }

  struct Finished {
    int status = -1;     // the exit status
    std::string output;  // stdout and stderr together
  };
  /// Runs uavrouted with these arguments to completion.
  static Finished run(const std::vector<std::string>& extra) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    std::vector<std::string> args = {UAVROUTED_BIN};
    args.insert(args.end(), extra.begin(), extra.end());
    const pid_t pid = spawn(args, out[1], out[1]);
    close(out[1]);
    Finished f;
    char buf[4096];
    ssize_t n;
    while ((n = read(out[0], buf, sizeof buf)) > 0)
      f.output.append(buf, static_cast<std::size_t>(n));
    close(out[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    f.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return f;
  }

 private:
  static pid_t spawn(std::vector<std::string> args, int out, int err) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out, 1);
    if (err >= 0) posix_spawn_file_actions_adddup2(&actions, err, 2);
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start uavrouted");
    return pid;
  }
  pid_t pid_ = -1;
  std::string address_;
};

inline std::string temp_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("uavroute-e2e-" + tag + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  return dir.string();
}

/// A call that waits while the mission is still being restored (-32011).
inline nlohmann::json call_when_restored(client::Client& c, const std::string& method,
                                         const nlohmann::json& params) {
  // A bound against a restore that never ends, not a measure of its speed.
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

}  // namespace uavroute::testing
