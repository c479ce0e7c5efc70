#include "server/mission_frame.hpp"

#include <memory>
#include <string>
#include <unordered_map>

namespace uavroute::server {

protocol::Frame frame_of(const std::optional<LatLon>& origin) {
  if (!origin) return {};
  return protocol::Frame(GeoFrame(*origin));
}

WireFrame wire_frame(const Mission& mission) {
  WireFrame out{frame_of(mission.origin()), {}};
  if (!out.frame.geographic()) return out;
  struct Ends {
    std::unordered_map<std::string, Point> destination, home;
  };
  auto ends = std::make_shared<Ends>();
  const Problem p = mission.problem();
  for (const Destination& d : p.destinations)
    ends->destination.emplace(d.id, d.at);
  for (const Uav& u : p.uavs)
    ends->home.emplace(u.id, u.home_pose().point());
  out.end = [ends](const std::string& uav, const std::string& to) {
    const auto d = ends->destination.find(to);
    if (d != ends->destination.end()) return d->second;
    const auto h = ends->home.find(uav);
    return h != ends->home.end() ? h->second : Point{};
  };
  return out;
}

}  // namespace uavroute::server
