// The store named by `uavrouted --store URL`: "sqlite:DIR" (what --data DIR
// means, the default) or a PostgreSQL connection URI ("postgresql://..." or
// "postgres://..."), shared by several servers (docs/deployment.md).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "server/store/store.hpp"

namespace uavroute::server {

struct StoreConfig {
  std::string url;      // sqlite:DIR or postgresql://...
  bool fsync = true;    // SQLite: wait for the disk at every commit
  std::string id;       // PostgreSQL: this server's id in the leases
  std::string address;  // PostgreSQL: where clients reach this server
  std::chrono::milliseconds lease{2000};
  std::size_t connections = 4;
};

/// DIR of "sqlite:DIR"; nullopt for another scheme.
std::optional<std::string> sqlite_dir(const std::string& url);
/// Whether the URL names a PostgreSQL database.
bool is_postgresql(const std::string& url);
/// Empty when the URL names a store this version opens, else what is wrong.
std::string check_store_url(const std::string& url);

/// Opens it; StoreDamaged, StoreLocked or StoreFailure when it cannot.
std::unique_ptr<Store> open_store(const StoreConfig& config);

}  // namespace uavroute::server
