// The network layer's pieces without sockets: line framing, the
// authentication gate, token files and listening addresses.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "server/address.hpp"
#include "server/auth_gate.hpp"
#include "server/line_framer.hpp"
#include "server/output_budget.hpp"
#include "server/tokens.hpp"

using nlohmann::json;
using namespace uavroute::server;

namespace {

void feed(LineFramer& f, const std::string& bytes) {
  std::memcpy(f.prepare(bytes.size()), bytes.data(), bytes.size());
  f.commit(bytes.size());
}

std::vector<std::string> lines(LineFramer& f) {
  std::vector<std::string> out;
  for (auto n = f.next(); n.kind != LineFramer::Kind::none; n = f.next())
    out.push_back(n.kind == LineFramer::Kind::line ? n.line : "<oversized>");
  return out;
}

const std::string kToken = "0123456789abcdef-token";

}  // namespace

TEST_CASE("line framer: lines, CRLF, pieces and a line over the cap", "[net]") {
  LineFramer f(16);
  feed(f, "one\r\ntw");
  CHECK(lines(f) == std::vector<std::string>{"one"});
  CHECK(f.partial());
  feed(f, "o\n\nthree\n");
  CHECK(lines(f) == std::vector<std::string>{"two", "", "three"});
  CHECK(!f.partial());
  // Over the cap without a newline: reported once, skipped to its newline.
  feed(f, std::string(20, 'x'));
  CHECK(lines(f) == std::vector<std::string>{"<oversized>"});
  feed(f, std::string(50, 'y'));
  CHECK(lines(f).empty());
  CHECK(f.partial());
  feed(f, "zz\nafter\n");
  CHECK(lines(f) == std::vector<std::string>{"after"});
  // Over the cap with its newline in the same piece.
  feed(f, std::string(17, 'w') + "\nok\n");
  CHECK(lines(f) == std::vector<std::string>{"<oversized>", "ok"});
  // Exactly the cap is allowed.
  feed(f, std::string(16, 'v') + "\n");
  CHECK(lines(f) == std::vector<std::string>{std::string(16, 'v')});
  f.shrink();
  CHECK(f.buffered() == 0);
}

TEST_CASE("line framer: many short lines in one read take linear work", "[net]") {
  LineFramer f(1 << 20);
  std::string burst;
  for (int i = 0; i < 20000; ++i)
    burst += std::to_string(i) + "\n";
  feed(f, burst);
  const auto got = lines(f);
  REQUIRE(got.size() == 20000);
  CHECK(got.front() == "0");
  CHECK(got.back() == "19999");
}

TEST_CASE("auth gate: open server", "[net][auth]") {
  AuthGate g(nullptr);
  CHECK(g.authenticated());
  CHECK(g.screen(R"({"jsonrpc":"2.0","id":1,"method":"mission.list"})").pass);
  const auto a = g.screen(R"({"jsonrpc":"2.0","id":2,"method":"session.auth","params":{}})");
  CHECK(!a.pass);
  CHECK(json::parse(a.reply)["result"]["authenticated"] == true);
  CHECK(g.screen("not json").pass);  // the service answers it as it always does
}

TEST_CASE("auth gate: with a token", "[net][auth]") {
  const TokenSet tokens = TokenSet::from_tokens({kToken});
  AuthGate g(&tokens);
  auto code = [](const AuthGate::Outcome& o) {
    return json::parse(o.reply)["error"]["code"].get<int>();
  };
  auto o = g.screen(R"({"jsonrpc":"2.0","id":"a","method":"mission.list"})");
  CHECK(!o.pass);
  CHECK(code(o) == -32020);
  CHECK(json::parse(o.reply)["id"] == "a");
  CHECK(g.screen(R"({"jsonrpc":"2.0","method":"mission.delete","params":{}})").reply.empty());
  CHECK(code(g.screen("\xff\xfe not json")) == -32700);
  const json batch = json::parse(g.screen(R"([{"jsonrpc":"2.0","id":1,"method":"x"},3])").reply);
  REQUIRE(batch.size() == 2);
  CHECK(batch[0]["error"]["code"] == -32020);
  CHECK(batch[1]["id"].is_null());
  // session.auth inside a batch is not special.
  CHECK(!g.screen(R"([{"jsonrpc":"2.0","id":1,"method":"session.auth","params":{"token":")" +
                  kToken + R"("}}])")
             .pass);
  CHECK(!g.authenticated());
  // An unknown field is an error naming it, even beside the right token,
  // and no failed attempt.
  o = g.screen(R"({"jsonrpc":"2.0","id":4,"method":"session.auth","params":{"token":")" + kToken +
               R"(","x":1}})");
  CHECK(code(o) == -32602);
  CHECK(json::parse(o.reply)["error"]["data"]["field"] == "x");
  CHECK(!o.failed);
  CHECK(!g.authenticated());
  o = g.screen(R"({"jsonrpc":"2.0","id":5,"method":"session.auth","params":{"token":"nope"}})");
  CHECK(code(o) == -32020);
  CHECK(o.failed);
  CHECK(!o.close);
  o = g.screen(R"({"jsonrpc":"2.0","id":6,"method":"session.auth","params":{"token":")" + kToken +
               R"("}})");
  CHECK(json::parse(o.reply)["result"]["authenticated"] == true);
  CHECK(g.authenticated());
  CHECK(g.screen(R"({"jsonrpc":"2.0","id":7,"method":"mission.list"})").pass);
  // Two more failures make three: close.
  const std::string wrong =
      R"({"jsonrpc":"2.0","id":8,"method":"session.auth","params":{"token":"x"}})";
  CHECK(!g.screen(wrong).close);
  CHECK(g.screen(wrong).close);
}

TEST_CASE("tokens: the file's format and its errors", "[net][auth]") {
  const auto dir = std::filesystem::temp_directory_path() / "uavroute-tokens-test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "t").string();
  std::ofstream(path) << "# comment\n\n  " << kToken << "\t\nsecond-token-0123456789\n";
  std::string warning;
  const TokenSet set = TokenSet::from_file(path, &warning);
  CHECK(set.size() == 2);
  CHECK(set.accepts(kToken));
  CHECK(set.accepts("second-token-0123456789"));
  CHECK(!set.accepts(kToken + "x"));
  CHECK(!set.accepts(kToken.substr(1)));
  CHECK(!set.accepts(""));
  std::filesystem::permissions(
      path, std::filesystem::perms::owner_read | std::filesystem::perms::group_read);
  TokenSet::from_file(path, &warning);
  CHECK_THAT(warning, Catch::Contains("other users"));
  std::ofstream(path) << kToken << "\nshort\n";
  CHECK_THROWS_WITH(TokenSet::from_file(path), Catch::Contains(path + ":2"));
  std::ofstream(path) << "# only a comment\n";
  CHECK_THROWS_WITH(TokenSet::from_file(path), Catch::Contains("no token"));
  CHECK_THROWS_WITH(TokenSet::from_file((dir / "missing").string()), Catch::Contains("missing"));
  CHECK_THROWS(TokenSet::from_tokens({"has a space in it, sixteen+"}));
  std::filesystem::remove_all(dir);
}

TEST_CASE("addresses: forms, errors and loopback", "[net]") {
  auto hp = parse_host_port("localhost:7878", "--listen");
  CHECK(hp.host == "localhost");
  CHECK(hp.port == 7878);
  hp = parse_host_port("[::1]:0", "--listen");
  CHECK(hp.host == "::1");
  hp = parse_host_port("9464", "--metrics", "127.0.0.1");
  CHECK(hp.host == "127.0.0.1");
  CHECK(hp.port == 9464);
  CHECK_THROWS_WITH(parse_host_port("9464", "--listen"), Catch::Contains("--listen 9464"));
  CHECK_THROWS_WITH(parse_host_port("h:65536", "--listen"), Catch::Contains("port"));
  CHECK_THROWS_WITH(parse_host_port("h:", "--listen"), Catch::Contains("port"));
  CHECK_THROWS_WITH(parse_host_port(":80", "--listen"), Catch::Contains("host"));
  CHECK_THROWS_WITH(parse_host_port("::1:80", "--listen"), Catch::Contains("brackets"));
  CHECK(all_loopback(resolve(parse_host_port("localhost:1", "x"), "x")));
  CHECK(all_loopback(resolve(parse_host_port("127.3.2.1:1", "x"), "x")));
  CHECK(all_loopback(resolve(parse_host_port("[::ffff:127.0.0.1]:1", "x"), "x")));
  CHECK(!all_loopback(resolve(parse_host_port("0.0.0.0:1", "x"), "x")));
  CHECK(!all_loopback(resolve(parse_host_port("[::]:1", "x"), "x")));
  CHECK(!all_loopback(resolve(parse_host_port("192.0.2.1:1", "x"), "x")));
}

TEST_CASE("output budget: notifications refused past the limit, answers never", "[net]") {
  OutputBudget b(100);
  CHECK(b.try_acquire(60));
  CHECK(!b.try_acquire(50));
  CHECK(b.used() == 60);
  b.acquire(50);  // an answer
  CHECK(b.exhausted());
  b.release(110);
  CHECK(b.used() == 0);
  CHECK(b.try_acquire(100));
}
