// libFuzzer harness over the whole request path: the input is a session of
// lines, each line → parse → decode → validate → append to an in-memory
// store → apply → answer. Whatever the bytes, every answer must be one line
// of valid JSON, and every mission must verify against a from-scratch
// rebuild afterwards; a restart from the store must rebuild them all.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "server/protocol/line.hpp"
#include "server/request_handler.hpp"
#include "server/service.hpp"
#include "server/store/sqlite_store.hpp"

using namespace uavroute;
using namespace uavroute::server;

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "request fuzzer: %s: %s\n", what, detail.substr(0, 500).c_str());
  std::abort();
}

struct Sink : Subscriber {
  std::size_t lines = 0;
  void deliver(std::string line) override {
    // Notifications are valid JSON too (checked without building a tree:
    // the harness's own parses were a fifth of its time).
    if (!nlohmann::json::accept(line)) fail("a notification is not JSON", line);
    ++lines;
  }
};

// One store and one service for the whole run (opening a store costs more
// than most inputs): every input starts with no mission and leaves none.
struct World {
  std::unique_ptr<SqliteStore> store = SqliteStore::in_memory();
  Service::Options options = [] {
    Service::Options o;
    o.snapshot_every = 8;
    o.max_improve_ms = 0.5;
    return o;
  }();
  Service service{store.get(), options};
};

nlohmann::json call(Service& s, const char* method, const nlohmann::json& params) {
  const nlohmann::json req = {
      {"jsonrpc", "2.0"}, {"id", 1}, {"method", method}, {"params", params}};
  return protocol::parse_line(handle_line(s, protocol::dump(req), nullptr));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static World world;
  Service& service = world.service;
  auto sink = std::make_shared<Sink>();
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0;
  for (int lines = 0; start <= input.size() && lines < 64; ++lines) {
    std::size_t end = input.find('\n', start);
    if (end == std::string_view::npos) end = input.size();
    const std::string out = handle_line(service, input.substr(start, end - start), sink);
    if (!out.empty()) {
      if (out.find('\n') != std::string::npos) fail("an answer spans lines", out);
      if (!nlohmann::json::accept(out)) fail("an answer is not JSON", out);
    }
    start = end + 1;
  }
  // Every mission the session left behind is consistent; one input in
  // eight also restarts from the store, which must rebuild them all.
  const auto missions =
      call(service, "mission.list", nlohmann::json::object())["result"]["missions"];
  for (const auto& m : missions) {
    const auto v = call(service, "mission.verify", {{"mission", m["mission"]}});
    if (!v.contains("result") || v["result"]["ok"] != true) fail("verify failed", v.dump());
  }
  if (!missions.empty() && size % 8 == 0) {
    Service restarted(world.store.get(), world.options);
    restarted.open_store();
    for (const RestoreReport& r : restarted.restore_all()) {
      if (!r.ok) fail("restore failed", r.mission + ": " + r.problem);
    }
  }
  for (const auto& m : missions) {
    const auto d = call(service, "mission.delete", {{"mission", m["mission"]}});
    if (!d.contains("result")) fail("delete failed", d.dump());
  }
  return 0;
}
