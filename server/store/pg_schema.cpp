// PgStore's connections and its schema: created by the first server that
// opens the database, migrated format by format, refused when newer.
#include <regex>

#include "server/store/pg_pool.hpp"

namespace uavroute::server {

namespace {

// Every format's statements, applied in order from the database's format to
// the last. A format is never edited once released: a change of schema is a
// new entry here.
const std::vector<std::vector<const char*>> kMigrations = {
    // Format 1: missions with their leases, records, snapshots.
    {
        "CREATE TABLE uavroute.missions ("
        " key bigserial PRIMARY KEY,"
        " name text NOT NULL UNIQUE,"
        " reserved_version bigint NOT NULL DEFAULT 0,"
        " owner_id text,"
        " owner_address text,"
        " epoch bigint NOT NULL DEFAULT 0,"
        " lease_until timestamptz NOT NULL DEFAULT '-infinity')",
        "CREATE INDEX missions_owner ON uavroute.missions (owner_id)",
        "CREATE TABLE uavroute.records ("
        " mission bigint NOT NULL REFERENCES uavroute.missions (key) ON DELETE CASCADE,"
        " seq bigint NOT NULL, version bigint NOT NULL, body bytea NOT NULL,"
        " crc bigint NOT NULL, PRIMARY KEY (mission, seq))",
        "CREATE TABLE uavroute.snapshots ("
        " mission bigint PRIMARY KEY REFERENCES uavroute.missions (key) ON DELETE CASCADE,"
        " seq bigint NOT NULL, version bigint NOT NULL, body bytea NOT NULL,"
        " crc bigint NOT NULL)",
    },
};

// Any number, so that no other program's advisory lock is mistaken for ours.
constexpr long long kMigrationLock = 0x7561'7672'6f75'7465;  // "uavroute"

}  // namespace

std::string pg_redacted(const std::string& url) {
  // postgresql://user:secret@host/db and password=secret both hide the secret.
  static const std::regex uri_password(R"(^([a-z]+://[^:/@]*):[^@/]*@)");
  static const std::regex kv_password(R"(password\s*=\s*('[^']*'|\S+))");
  std::string out = std::regex_replace(url, uri_password, "$1:***@");
  return std::regex_replace(out, kv_password, "password=***");
}

std::unique_ptr<pqxx::connection> pg_connect(const std::string& url) {
  try {
    return std::make_unique<pqxx::connection>(url);
  } catch (const std::exception& e) {
    std::string why = e.what();
    while (!why.empty() && (why.back() == '\n' || why.back() == ' '))
      why.pop_back();
    throw StoreFailure("cannot connect to the database " + pg_redacted(url) + ": " + why);
  }
}

void pg_migrate(pqxx::connection& c) {
  pqxx::work w(c);
  w.exec_params("SELECT pg_advisory_xact_lock($1)", kMigrationLock);
  w.exec("CREATE SCHEMA IF NOT EXISTS uavroute");
  w.exec("CREATE TABLE IF NOT EXISTS uavroute.meta (key text PRIMARY KEY, value text NOT NULL)");
  const pqxx::result f = w.exec("SELECT value FROM uavroute.meta WHERE key = 'format'");
  long long format = 0;
  if (!f.empty()) {
    try {
      format = std::stoll(f[0][0].as<std::string>());
    } catch (const std::exception&) {
      throw StoreDamaged("the database's uavroute.meta has a format that is not a number");
    }
  }
  const auto latest = static_cast<long long>(kMigrations.size());
  if (format > latest || format < 0) {
    throw StoreDamaged("the database's uavroute schema has format " + std::to_string(format) +
                       "; this version reads formats up to " + std::to_string(latest));
  }
  if (format == 0) {
    // A schema of ours holds nothing but our tables; anything else there
    // belongs to someone else.
    const pqxx::result other = w.exec(
        "SELECT count(*) FROM pg_tables WHERE schemaname = 'uavroute' AND tablename <> 'meta'");
    if (other[0][0].as<long long>() != 0) {
      throw StoreDamaged("the database's schema 'uavroute' has tables that are not uavroute's");
    }
  }
  for (long long next = format + 1; next <= latest; ++next) {
    for (const char* sql : kMigrations[static_cast<std::size_t>(next - 1)])
      w.exec(sql);
  }
  w.exec_params(
      "INSERT INTO uavroute.meta (key, value) VALUES ('format', $1)"
      " ON CONFLICT (key) DO UPDATE SET value = EXCLUDED.value",
      std::to_string(latest));
  w.commit();
}

std::unique_ptr<pqxx::connection> PgStore::Pool::take() {
  std::unique_lock<std::mutex> g(lock_);
  free_.wait(g, [&] { return !idle_.empty() || open_ < size_; });
  if (!idle_.empty()) {
    auto c = std::move(idle_.back());
    idle_.pop_back();
    return c;
  }
  ++open_;
  g.unlock();
  try {
    return pg_connect(url_);
  } catch (...) {
    drop();
    throw;
  }
}

void PgStore::Pool::give(std::unique_ptr<pqxx::connection> c) {
  {
    std::lock_guard<std::mutex> g(lock_);
    idle_.push_back(std::move(c));
  }
  free_.notify_one();
}

void PgStore::Pool::drop() {
  {
    std::lock_guard<std::mutex> g(lock_);
    --open_;
  }
  free_.notify_one();
}

}  // namespace uavroute::server
