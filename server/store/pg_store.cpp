// PgStore's records: create, append, load, snapshot, delete. Every write
// names the epoch this server holds the mission under and locks the
// mission's row in the same statement (FOR SHARE conflicts with a claim's
// UPDATE): it either commits before a takeover, which then reads it, or is
// refused after it.
#include <spdlog/spdlog.h>

#include "server/store/pg_pool.hpp"
#include "server/store/record_codec.hpp"

namespace uavroute::server {

namespace {

long long ll(std::uint64_t v) {
  return static_cast<long long>(v);
}
std::uint64_t u64(const pqxx::field& f) {
  return static_cast<std::uint64_t>(f.as<long long>());
}

Bytes bytes_of(const pqxx::field& f) {
  const pqxx::binarystring b(f);
  const auto* p = reinterpret_cast<const std::uint8_t*>(b.data());
  return Bytes(p, p + b.size());
}

pqxx::binarystring blob(const Bytes& b) {
  return pqxx::binarystring(b.data(), b.size());
}

constexpr const char* kInsertRecord =
    "INSERT INTO uavroute.records (mission, seq, version, body, crc)"
    " VALUES ($1, $2, $3, $4, $5)";
// One statement, one transaction: the row lock and the epoch check go with
// the insert.
constexpr const char* kAppend =
    "INSERT INTO uavroute.records (mission, seq, version, body, crc)"
    " SELECT key, $3, $4, $5, $6 FROM uavroute.missions"
    " WHERE key = $1 AND epoch = $2 FOR SHARE";

}  // namespace

PgStore::PgStore(Options options)
    : options_(std::move(options)),
      pool_(std::make_unique<Pool>(options_.url, std::max<std::size_t>(1, options_.connections))) {
  if (options_.id.empty()) throw StoreFailure("a shared store needs this server's id");
  if (options_.address.empty()) options_.address = options_.id;
  lease_pool_ = std::make_unique<Pool>(options_.url, 1);
  try {
    lease_pool_->run([](pqxx::connection& c) { pg_migrate(c); });
  } catch (const pqxx::failure& e) {
    throw StoreFailure("creating the schema in " + pg_redacted(options_.url) + ": " + e.what());
  }
  if (options_.renew_in_background) renewer_ = std::thread([this] { renew_loop(); });
}

MissionKey PgStore::create(const std::string& name, const CreateMission& create,
                           std::uint64_t version) {
  const Bytes body = encode_command(create);
  const MissionKey key = write(0, "creating mission", [&](pqxx::connection& c) {
    pqxx::work w(c);
    const pqxx::result r = w.exec_params(
        "INSERT INTO uavroute.missions"
        " (name, reserved_version, owner_id, owner_address, epoch, lease_until)"
        " VALUES ($1, $2, $3, $4, 1, clock_timestamp() + $5 * interval '1 millisecond')"
        " ON CONFLICT (name) DO NOTHING RETURNING key",
        name, ll(version), options_.id, options_.address,
        static_cast<long long>(options_.lease.count()));
    if (r.empty()) throw MissionNameTaken("'" + name + "' already exists (on another server)");
    const MissionKey k = r[0][0].as<long long>();
    w.exec_params(kInsertRecord, k, 1LL, ll(version), blob(body), ll(row_crc(k, 1, version, body)));
    w.commit();
    return k;
  });
  std::lock_guard<std::mutex> g(lock_);
  held_[key] = Held{1, 1, 1, name, round_};
  return key;
}

void PgStore::append(MissionKey key, std::uint64_t version, const Command& command) {
  const Held h = held_or_throw(key);
  const std::uint64_t seq = h.last_seq + 1;
  const Bytes body = encode_command(command);
  const auto rows = write(key, "appending a change", [&](pqxx::connection& c) {
    pqxx::nontransaction n(c);
    return n
        .exec_params(kAppend, key, ll(h.epoch), ll(seq), ll(version), blob(body),
                     ll(row_crc(key, seq, version, body)))
        .affected_rows();
  });
  if (rows == 0) {
    forget(key);
    throw_moved(key, "the change was not kept: another server has taken the mission over");
  }
  std::lock_guard<std::mutex> g(lock_);
  if (auto it = held_.find(key); it != held_.end()) {
    it->second.last_seq = seq;
    ++it->second.since_snapshot;
  }
}

void PgStore::reserve_versions(MissionKey key, std::uint64_t version) {
  const Held h = held_or_throw(key);
  const auto rows = write(key, "reserving versions", [&](pqxx::connection& c) {
    pqxx::nontransaction n(c);
    return n
        .exec_params(
            "UPDATE uavroute.missions SET reserved_version = $3 WHERE key = $1 AND epoch = $2", key,
            ll(h.epoch), ll(version))
        .affected_rows();
  });
  if (rows == 0) {
    forget(key);
    throw_moved(key, "another server has taken the mission over");
  }
}

void PgStore::compact(MissionKey key, const MissionSnapshot& snapshot) {
  const Held h = held_or_throw(key);
  const Bytes body = encode_snapshot(snapshot);
  const bool kept = write(key, "writing a snapshot", [&](pqxx::connection& c) {
    pqxx::work w(c);
    const pqxx::result r =
        w.exec_params("SELECT 1 FROM uavroute.missions WHERE key = $1 AND epoch = $2 FOR SHARE",
                      key, ll(h.epoch));
    if (r.empty()) return false;
    w.exec_params(
        "INSERT INTO uavroute.snapshots (mission, seq, version, body, crc)"
        " VALUES ($1, $2, $3, $4, $5) ON CONFLICT (mission) DO UPDATE SET seq = EXCLUDED.seq,"
        " version = EXCLUDED.version, body = EXCLUDED.body, crc = EXCLUDED.crc",
        key, ll(h.last_seq), ll(snapshot.version), blob(body),
        ll(row_crc(key, h.last_seq, snapshot.version, body)));
    w.exec_params("DELETE FROM uavroute.records WHERE mission = $1 AND seq <= $2", key,
                  ll(h.last_seq));
    w.commit();
    return true;
  });
  if (!kept) {
    forget(key);
    throw_moved(key, "another server has taken the mission over");
  }
  std::lock_guard<std::mutex> g(lock_);
  if (auto it = held_.find(key); it != held_.end()) it->second.since_snapshot = 0;
}

void PgStore::remove(MissionKey key) {
  const Held h = held_or_throw(key);
  const auto rows = write(key, "deleting a mission", [&](pqxx::connection& c) {
    pqxx::nontransaction n(c);
    // Records and snapshot go with it (ON DELETE CASCADE), in one statement.
    return n
        .exec_params("DELETE FROM uavroute.missions WHERE key = $1 AND epoch = $2", key,
                     ll(h.epoch))
        .affected_rows();
  });
  if (rows == 0) {
    forget(key);
    throw_moved(key, "another server has taken the mission over");
  }
  forget(key);
}

std::uint64_t PgStore::records_since_snapshot(MissionKey key) {
  std::lock_guard<std::mutex> g(lock_);
  const auto it = held_.find(key);
  return it == held_.end() ? 0 : it->second.since_snapshot;
}

StoredMission PgStore::load(MissionKey key) {
  StoredMission m;
  m.key = key;
  const std::string at = pg_redacted(options_.url) + ": mission #" + std::to_string(key);
  try {
    pool_->run_again_if_broken([&](pqxx::connection& c) {
      // One snapshot of the database: a compaction meanwhile cannot make
      // the snapshot and the records disagree.
      m = StoredMission{};
      m.key = key;
      pqxx::transaction<pqxx::isolation_level::repeatable_read, pqxx::read_only> w(c);
      const pqxx::result ms =
          w.exec_params("SELECT name, reserved_version FROM uavroute.missions WHERE key = $1", key);
      if (ms.empty()) throw StoreDamaged(at + ": not in the store");
      m.name = ms[0][0].as<std::string>();
      m.reserved_version = u64(ms[0][1]);
      const pqxx::result ss = w.exec_params(
          "SELECT seq, version, body, crc FROM uavroute.snapshots WHERE mission = $1", key);
      if (!ss.empty()) {
        const Bytes body = bytes_of(ss[0][2]);
        m.snapshot_seq = u64(ss[0][0]);
        if (row_crc(key, m.snapshot_seq, u64(ss[0][1]), body) != u64(ss[0][3]))
          throw StoreDamaged(at + ": the snapshot fails its checksum");
        m.snapshot = decode_snapshot(body);
      }
      const pqxx::result rs = w.exec_params(
          "SELECT seq, version, body, crc FROM uavroute.records WHERE mission = $1 AND seq > $2"
          " ORDER BY seq",
          key, ll(m.snapshot_seq));
      std::uint64_t expected = m.snapshot_seq + 1;
      for (const auto& row : rs) {
        StoredCommand sc;
        sc.seq = u64(row[0]);
        sc.version = u64(row[1]);
        const Bytes body = bytes_of(row[2]);
        if (sc.seq != expected)
          throw StoreDamaged(at + ": record " + std::to_string(expected) + " is missing");
        if (row_crc(key, sc.seq, sc.version, body) != u64(row[3]))
          throw StoreDamaged(at + ", record " + std::to_string(sc.seq) + ": fails its checksum");
        sc.command = decode_command(body);
        m.commands.push_back(std::move(sc));
        ++expected;
      }
      w.commit();
    });
  } catch (const DecodeError& e) {
    throw StoreDamaged(at + ": " + e.what());
  } catch (const pqxx::failure& e) {
    throw StoreFailure(at + ": reading it: " + e.what());
  }
  if (!m.snapshot && m.commands.empty()) throw StoreDamaged(at + ": the mission has no records");
  std::lock_guard<std::mutex> g(lock_);
  if (auto it = held_.find(key); it != held_.end()) {
    it->second.last_seq = m.commands.empty() ? m.snapshot_seq : m.commands.back().seq;
    it->second.since_snapshot = m.commands.size();
  }
  return m;
}

}  // namespace uavroute::server
