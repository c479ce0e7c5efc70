// What the live map is told: the server's missions and, for each live one,
// its view (core/leg_geometry polylines along the flown arcs), as JSON
// messages for the page's WebSocket (docs/maps.md, "The live map").
//
// poll() compares every mission's version with the last one seen (one
// mission.list), rebuilds the views of those that changed and returns the
// messages to broadcast; snapshot() is everything, for a page that just
// connected. A view copies the mission's problem and routes under the
// mission's lock and builds the geometry outside it, so a large mission
// holds its changes back only for the copy (server/mission_map.hpp). Views
// are bounded: at most kMaxViewDestinations destinations are drawn (the rest are counted) and
// every route's line has at most 20,000 interior points.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace uavroute::server {

class Service;

class MapFeed {
 public:
  /// `tiles`: a base-map URL template for geographic missions, or empty.
  MapFeed(Service& service, std::string tiles);

  /// The messages for what changed since the last poll.
  std::vector<std::string> poll();
  /// Every message a page needs to show the current state.
  std::vector<std::string> snapshot();

 private:
  std::string view_message(const std::string& name);

  Service& service_;
  std::string hello_;
  std::mutex lock_;
  std::string list_;                               // the last mission list message
  std::map<std::string, std::uint64_t> versions_;  // mission → version drawn
  std::map<std::string, std::string> views_;       // mission → its message
};

}  // namespace uavroute::server
