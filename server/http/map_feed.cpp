#include "server/http/map_feed.hpp"

#include <spdlog/spdlog.h>

#include <set>

#include "server/mission_map.hpp"
#include "server/protocol/line.hpp"
#include "server/service.hpp"

namespace uavroute::server {

using nlohmann::json;
using protocol::MapView;

MapFeed::MapFeed(Service& service, std::string tiles)
    : service_(service),
      hello_(protocol::dump(
          {{"type", "hello"}, {"tiles", tiles.empty() ? json(nullptr) : json(tiles)}})) {}

std::string MapFeed::view_message(const std::string& name) {
  MapView view;
  if (!live_mission_view(service_, name, view)) return {};
  json j = protocol::map_to_json(view);
  j["type"] = "mission";
  return protocol::dump(j);
}

std::vector<std::string> MapFeed::poll() {
  const json list = service_.call("mission.list", json::object(), nullptr).at("missions");
  std::vector<std::string> out;
  std::lock_guard<std::mutex> g(lock_);
  std::set<std::string> present;
  for (const json& m : list) {
    const std::string name = m.at("mission");
    present.insert(name);
    if (m.value("state", "") != "live") continue;
    const std::uint64_t version = m.at("version");
    const auto it = versions_.find(name);
    if (it != versions_.end() && it->second == version) continue;
    try {
      std::string msg = view_message(name);
      if (msg.empty()) continue;
      versions_[name] = version;
      views_[name] = msg;
      out.push_back(std::move(msg));
    } catch (const std::exception& e) {
      spdlog::warn("map: mission '{}' could not be drawn: {}", protocol::printable(name), e.what());
      versions_[name] = version;  // not again until it changes
    }
  }
  for (auto it = views_.begin(); it != views_.end();) {
    if (present.count(it->first)) {
      ++it;
      continue;
    }
    out.push_back(protocol::dump({{"type", "removed"}, {"mission", it->first}}));
    versions_.erase(it->first);
    it = views_.erase(it);
  }
  std::string list_msg = protocol::dump({{"type", "missions"}, {"missions", list}});
  if (list_msg != list_) {
    list_ = list_msg;
    out.insert(out.begin(), std::move(list_msg));
  }
  return out;
}

std::vector<std::string> MapFeed::snapshot() {
  std::lock_guard<std::mutex> g(lock_);
  std::vector<std::string> out{hello_};
  if (!list_.empty()) out.push_back(list_);
  for (const auto& [name, msg] : views_)
    out.push_back(msg);
  return out;
}

}  // namespace uavroute::server
