// PgStore's connections: a few libpqxx connections shared by the worker
// threads, one request at a time each; a connection that broke is dropped
// and the next request opens a new one. Internal to the PostgreSQL store.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <pqxx/pqxx>
#include <string>
#include <type_traits>
#include <vector>

#include "server/store/pg_store.hpp"

namespace uavroute::server {

/// Opens a connection; StoreFailure (naming the database, never its
/// password) when it cannot.
std::unique_ptr<pqxx::connection> pg_connect(const std::string& url);

/// The URL without its password, for messages.
std::string pg_redacted(const std::string& url);

/// Creates the schema or migrates it to this version's format, under an
/// advisory lock; StoreDamaged for a format newer than this version reads.
void pg_migrate(pqxx::connection& c);

class PgStore::Pool {
 public:
  Pool(std::string url, std::size_t size) : url_(std::move(url)), size_(size) {}

  /// run(f) for an f that may run twice (a read, a renewal): once more on a
  /// new connection when the first one's link was broken (the database
  /// restarted, or ended the session).
  template <class F>
  auto run_again_if_broken(F&& f) -> decltype(f(std::declval<pqxx::connection&>())) {
    try {
      return run(f);
    } catch (const pqxx::broken_connection&) {
      return run(f);
    }
  }

  /// Runs f(connection); a connection whose link broke is dropped.
  template <class F>
  auto run(F&& f) -> decltype(f(std::declval<pqxx::connection&>())) {
    std::unique_ptr<pqxx::connection> c = take();
    try {
      if constexpr (std::is_void_v<decltype(f(*c))>) {
        f(*c);
        give(std::move(c));
      } else {
        auto r = f(*c);
        give(std::move(c));
        return r;
      }
    } catch (const pqxx::broken_connection&) {
      drop();
      throw;
    } catch (const pqxx::in_doubt_error&) {
      drop();
      throw;
    } catch (...) {
      give(std::move(c));
      throw;
    }
  }

 private:
  std::unique_ptr<pqxx::connection> take();
  void give(std::unique_ptr<pqxx::connection> c);
  void drop();

  std::string url_;
  std::size_t size_;
  std::mutex lock_;
  std::condition_variable free_;
  std::vector<std::unique_ptr<pqxx::connection>> idle_;
  std::size_t open_ = 0;
};

template <class F>
auto PgStore::write(MissionKey key, const std::string& what, F&& f) {
  try {
    return pool_->run(std::forward<F>(f));
  } catch (const pqxx::broken_connection& e) {
    // The statement may have committed or not: the mission is read again
    // from the store before anything else is done with it.
    if (key) forget(key);
    throw StoreFailure(what + ": the connection to the database failed (" + e.what() +
                       "); whether it was kept is unknown until the mission is read again");
  } catch (const pqxx::in_doubt_error& e) {
    if (key) forget(key);
    throw StoreFailure(what + ": the commit's outcome is unknown (" + e.what() + ")");
  } catch (const pqxx::failure& e) {
    throw StoreFailure(what + ": " + e.what());
  }
}

}  // namespace uavroute::server
