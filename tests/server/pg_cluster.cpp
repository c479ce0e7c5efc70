#include "tests/server/pg_cluster.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <pqxx/pqxx>
#include <random>
#include <stdexcept>

namespace uavroute::test {

namespace fs = std::filesystem;

namespace {

std::string fixture_script() {
  return std::string(UAVROUTE_SOURCE_DIR) + "/tests/server/pg_fixture.sh";
}

std::string own_state;  // set when this process started the server

void stop_own_server() {
  if (own_state.empty()) return;
  const std::string cmd = "bash '" + fixture_script() + "' stop '" + own_state + "'";
  if (std::system(cmd.c_str()) != 0) {
    // Nothing more to do at exit; the directory is a temporary one.
  }
}

std::string read_url(const std::string& state) {
  std::ifstream in(state);
  std::string dir, url;
  std::getline(in, dir);
  std::getline(in, url);
  return url;
}

std::string start_url() {
  if (const char* s = std::getenv("UAVROUTE_TEST_PG_STATE"); s && *s && fs::exists(s)) {
    return read_url(s);
  }
  own_state =
      (fs::temp_directory_path() / ("uavroute-pg-state-" + std::to_string(::getpid()))).string();
  const std::string cmd = "bash '" + fixture_script() + "' start '" + own_state + "'";
  if (std::system(cmd.c_str()) != 0) {
    throw std::runtime_error("cannot start PostgreSQL for the tests (" + cmd + ")");
  }
  std::atexit(stop_own_server);
  return read_url(own_state);
}

std::string with_database(const std::string& url, const std::string& db) {
  return url.substr(0, url.rfind('/') + 1) + db;
}

}  // namespace

const std::string& pg_server_url() {
  static const std::string url = start_url();
  return url;
}

std::string pg_fresh_database(const std::string& tag) {
  std::string db = "t_";
  for (char c : tag)
    db += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  db += "_" + std::to_string(::getpid()) + "_" + std::to_string(std::random_device{}() % 100000);
  pqxx::connection c(pg_server_url());
  pqxx::nontransaction n(c);
  n.exec("CREATE DATABASE " + c.quote_name(db));
  return with_database(pg_server_url(), db);
}

void pg_exec(const std::string& url, const std::string& sql) {
  pqxx::connection c(url);
  pqxx::nontransaction n(c);
  n.exec(sql);
}

}  // namespace uavroute::test
