#include "server/store/open_store.hpp"

#include "server/store/pg_store.hpp"
#include "server/store/sqlite_store.hpp"

namespace uavroute::server {

std::optional<std::string> sqlite_dir(const std::string& url) {
  const std::string scheme = "sqlite:";
  if (url.compare(0, scheme.size(), scheme) != 0) return std::nullopt;
  return url.substr(scheme.size());
}

bool is_postgresql(const std::string& url) {
  return url.rfind("postgresql://", 0) == 0 || url.rfind("postgres://", 0) == 0;
}

std::string check_store_url(const std::string& url) {
  if (const auto dir = sqlite_dir(url)) {
    return dir->empty() ? "sqlite: needs a directory (sqlite:DIR)" : "";
  }
  if (is_postgresql(url)) return "";
  return "expected sqlite:DIR or postgresql://USER@HOST:PORT/DB, not '" +
         url.substr(0, std::min<std::size_t>(url.size(), 60)) + "'";
}

std::unique_ptr<Store> open_store(const StoreConfig& config) {
  if (const auto dir = sqlite_dir(config.url)) {
    return std::make_unique<SqliteStore>(*dir, config.fsync);
  }
  if (!is_postgresql(config.url)) throw StoreFailure("--store: " + check_store_url(config.url));
  PgStore::Options o;
  o.url = config.url;
  o.id = config.id;
  o.address = config.address;
  o.lease = config.lease;
  o.connections = config.connections;
  return std::make_unique<PgStore>(o);
}

}  // namespace uavroute::server
