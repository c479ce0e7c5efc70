// Missions in a store shared by several servers (docs/deployment.md): a
// request for a mission this server does not have claims it when no live
// server holds it (restoring it from its snapshot and log, then serving
// it), and a mission whose lease another server took over is dropped here
// and answered with where it went. With a store of one server none of this
// does anything: its claims find nothing and it holds every mission.
#include <spdlog/spdlog.h>

#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/service.hpp"

namespace uavroute::server {

using namespace protocol;

Service::EntryPtr Service::claim_entry(const std::string& name) {
  const std::optional<MissionKey> key = store_ ? store_->claim(name) : std::nullopt;
  if (!key) throw ProtocolError(kUnknownMission, "mission", "no mission '" + name + "'");
  auto e = std::make_shared<Entry>();
  e->state = State::restoring;
  e->key = *key;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    const auto it = missions_.find(name);
    if (it != missions_.end()) return it->second;  // claimed by a request beside this one
    missions_.emplace(name, e);
    counts_->missions++;
  }
  const RestoreReport r = restore_one(name, e);
  if (r.ok) {
    spdlog::info("mission '{}' taken over: restored and verified ({} changes replayed, {:.1f} ms)",
                 name, r.replayed, r.ms);
  } else {
    spdlog::error("mission '{}' taken over: {}", name, r.problem);
  }
  return e;
}

bool Service::still_held(const EntryPtr& e) {
  if (!store_) return true;
  try {
    store_->check_held(e->key);
    return true;
  } catch (const MissionMoved& moved) {
    drop_lost(e->key, moved.owner());
    return false;
  }
}

void Service::drop_lost(MissionKey key, const std::string& owner) {
  std::string name;
  EntryPtr e;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    for (auto it = missions_.begin(); it != missions_.end(); ++it) {
      if (it->second->key == key) {
        name = it->first;
        e = it->second;
        missions_.erase(it);
        break;
      }
    }
  }
  if (!e) return;
  std::lock_guard<std::mutex> lock(e->lock);
  if (e->state == State::deleted) return;  // deleted here meanwhile
  // Requests already holding the entry find it gone; its next claim here
  // (once the other server lets go) restores it afresh from the store.
  if (e->state == State::live) {
    count_destinations(-static_cast<std::int64_t>(e->mission.destination_count()));
  }
  counts_->missions--;
  e->state = State::deleted;
  const std::string line = protocol::dump({{"jsonrpc", "2.0"},
                                           {"method", "mission.moved"},
                                           {"params", {{"mission", name}, {"owner", owner}}}});
  for (const auto& w : e->subscribers) {
    if (auto s = w.lock()) s->deliver(line);
  }
  e->subscribers.clear();
}

void Service::follow_ownership() {
  if (!store_) return;
  store_->on_lost([this](MissionKey key, const std::string& owner) { drop_lost(key, owner); });
}

}  // namespace uavroute::server
