// PgStore's leases: claims (at start and on demand), renewal, and what a
// server learns when its lease on a mission was taken over.
//
// Time is the database's: a lease runs until `lease_until` in its clock,
// and a claim succeeds only once that has passed, so the servers' clocks
// never matter. This server trusts its own leases for reads until
// `valid_until_`, measured on its monotonic clock from before the renewal
// was sent (so never later than the database's expiry); past it, the next
// request renews first.
#include <spdlog/spdlog.h>

#include "server/store/pg_pool.hpp"

namespace uavroute::server {

namespace {

constexpr const char* kTake =
    "owner_id = $1, owner_address = $2, epoch = epoch + 1,"
    " lease_until = clock_timestamp() + $3 * interval '1 millisecond'";
// Free: never held, held by an earlier run of this server (same id), or
// its lease ran out.
constexpr const char* kFree =
    "(owner_id IS NULL OR owner_id = $1 OR lease_until < clock_timestamp())";

long long ms(std::chrono::milliseconds d) {
  return static_cast<long long>(d.count());
}

}  // namespace

std::vector<MissionEntry> PgStore::missions() {
  std::lock_guard<std::mutex> cl(claim_lock_);
  const pqxx::result r = write(0, "claiming missions", [&](pqxx::connection& c) {
    pqxx::nontransaction n(c);
    return n.exec_params(std::string("UPDATE uavroute.missions SET ") + kTake + " WHERE " + kFree +
                             " RETURNING key, name, epoch",
                         options_.id, options_.address, ms(options_.lease));
  });
  std::vector<MissionEntry> out;
  std::lock_guard<std::mutex> g(lock_);
  for (const auto& row : r) {
    const MissionKey key = row[0].as<long long>();
    const auto epoch = static_cast<std::uint64_t>(row[2].as<long long>());
    held_[key] = Held{epoch, 0, 0, row[1].as<std::string>(), round_};
    out.push_back({key, row[1].as<std::string>()});
  }
  return out;
}

std::optional<MissionKey> PgStore::claim(const std::string& name) {
  std::lock_guard<std::mutex> cl(claim_lock_);
  {
    std::lock_guard<std::mutex> g(lock_);
    for (const auto& [key, h] : held_) {
      if (h.name == name) return key;
    }
  }
  const pqxx::result r = write(0, "claiming a mission", [&](pqxx::connection& c) {
    pqxx::nontransaction n(c);
    pqxx::result taken =
        n.exec_params(std::string("UPDATE uavroute.missions SET ") + kTake +
                          " WHERE name = $4 AND " + kFree + " RETURNING key, epoch",
                      options_.id, options_.address, ms(options_.lease), name);
    if (!taken.empty()) return taken;
    return n.exec_params(
        "SELECT key, -1, owner_address,"
        " greatest(0, ceil(extract(epoch FROM lease_until - clock_timestamp()) * 1000))::bigint"
        " FROM uavroute.missions WHERE name = $1",
        name);
  });
  if (r.empty()) return std::nullopt;
  const MissionKey key = r[0][0].as<long long>();
  const long long epoch = r[0][1].as<long long>();
  if (epoch < 0) {
    const std::string owner = r[0][2].is_null() ? "" : r[0][2].as<std::string>();
    throw MissionMoved("'" + name + "' is held by the server at " + owner, owner,
                       static_cast<std::uint64_t>(r[0][3].as<long long>()));
  }
  std::lock_guard<std::mutex> g(lock_);
  held_[key] = Held{static_cast<std::uint64_t>(epoch), 0, 0, name, round_};
  return key;
}

PgStore::Held PgStore::held_or_throw(MissionKey key) {
  {
    std::lock_guard<std::mutex> g(lock_);
    const auto it = held_.find(key);
    if (it != held_.end()) return it->second;
  }
  throw_moved(key, "this server no longer holds the mission");
}

void PgStore::check_held(MissionKey key) {
  {
    std::lock_guard<std::mutex> g(lock_);
    if (held_.count(key) && std::chrono::steady_clock::now() < valid_until_) return;
  }
  renew();  // StoreFailure when the database cannot say
  held_or_throw(key);
}

MissionMoved PgStore::moved_error(MissionKey key, const std::string& what) {
  pqxx::result r;
  try {
    r = pool_->run_again_if_broken([&](pqxx::connection& c) {
      pqxx::nontransaction n(c);
      return n.exec_params(
          "SELECT owner_address,"
          " greatest(0, ceil(extract(epoch FROM lease_until - clock_timestamp()) * 1000))::bigint"
          " FROM uavroute.missions WHERE key = $1",
          key);
    });
  } catch (const pqxx::failure& e) {
    throw StoreFailure(std::string("finding a mission's server: ") + e.what());
  }
  if (r.empty()) return MissionMoved(what + " (it was deleted there)", "", 0);
  const std::string owner = r[0][0].is_null() ? "" : r[0][0].as<std::string>();
  return MissionMoved(what + "; it is held by the server at " + owner, owner,
                      static_cast<std::uint64_t>(r[0][1].as<long long>()));
}

void PgStore::throw_moved(MissionKey key, const std::string& what) {
  throw moved_error(key, what);
}

void PgStore::forget(MissionKey key) {
  std::lock_guard<std::mutex> g(lock_);
  held_.erase(key);
}

std::uint64_t PgStore::epoch_of(MissionKey key) {
  std::lock_guard<std::mutex> g(lock_);
  const auto it = held_.find(key);
  return it == held_.end() ? 0 : it->second.epoch;
}

void PgStore::renew() {
  // The lost missions are reported after the renewal lock is let go: their
  // handler waits for the missions' own locks, and renewal must not.
  report_lost(renew_round());
}

std::vector<MissionKey> PgStore::renew_round() {
  std::lock_guard<std::mutex> rg(renew_lock_);
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t round = 0;
  {
    std::lock_guard<std::mutex> g(lock_);
    round = ++round_;
  }
  pqxx::result r;
  try {
    r = lease_pool_->run_again_if_broken([&](pqxx::connection& c) {
      pqxx::nontransaction n(c);
      return n.exec_params(
          "UPDATE uavroute.missions SET lease_until = clock_timestamp() + $2 * interval "
          "'1 millisecond' WHERE owner_id = $1 RETURNING key, epoch",
          options_.id, ms(options_.lease));
    });
  } catch (const pqxx::broken_connection& e) {
    throw StoreFailure(std::string("renewing the leases: the database is unreachable: ") +
                       e.what());
  } catch (const pqxx::failure& e) {
    throw StoreFailure(std::string("renewing the leases: ") + e.what());
  }
  std::map<MissionKey, std::uint64_t> renewed;
  for (const auto& row : r)
    renewed[row[0].as<long long>()] = static_cast<std::uint64_t>(row[1].as<long long>());
  std::vector<MissionKey> lost;
  {
    std::lock_guard<std::mutex> g(lock_);
    for (auto it = held_.begin(); it != held_.end();) {
      const auto found = renewed.find(it->first);
      // Claims made while this round ran are not judged by it.
      const bool gone = found == renewed.end() || found->second != it->second.epoch;
      if (gone && it->second.round < round) {
        lost.push_back(it->first);
        it = held_.erase(it);
      } else {
        ++it;
      }
    }
    // A tenth of the lease is left for the clocks' rates and the reply's way.
    valid_until_ = t0 + options_.lease - options_.lease / 10;
  }
  return lost;
}

void PgStore::report_lost(const std::vector<MissionKey>& lost) {
  for (const MissionKey key : lost) {
    std::string owner;
    try {
      owner = moved_error(key, "lost").owner();
    } catch (const StoreFailure&) {
      // Where it went is only a hint for the clients.
    }
    spdlog::warn("mission #{}: its lease was taken over by {}", key,
                 owner.empty() ? "another server" : owner);
    std::lock_guard<std::mutex> g(handler_lock_);
    if (handler_) handler_(key, owner);
  }
}

void PgStore::on_lost(LostHandler handler) {
  std::lock_guard<std::mutex> g(handler_lock_);
  handler_ = std::move(handler);
}

void PgStore::renew_loop() {
  const auto every = std::max(options_.lease / 4, std::chrono::milliseconds(10));
  std::unique_lock<std::mutex> g(stop_lock_);
  while (!stop_cv_.wait_for(g, every, [&] { return stopping_; })) {
    g.unlock();
    try {
      renew();
    } catch (const StoreFailure& e) {
      spdlog::warn("{}", e.what());
    }
    g.lock();
  }
}

PgStore::~PgStore() {
  {
    std::lock_guard<std::mutex> g(stop_lock_);
    stopping_ = true;
  }
  stop_cv_.notify_all();
  if (renewer_.joinable()) renewer_.join();
  if (!options_.release_on_close) return;
  try {
    lease_pool_->run([&](pqxx::connection& c) {
      pqxx::nontransaction n(c);
      n.exec_params(
          "UPDATE uavroute.missions SET lease_until = clock_timestamp() WHERE owner_id = $1",
          options_.id);
    });
  } catch (const std::exception& e) {
    spdlog::warn("leases not released (they run out on their own): {}", e.what());
  }
}

}  // namespace uavroute::server
