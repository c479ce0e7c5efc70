#include "server/protocol/geojson.hpp"

#include <cmath>

#include "core/error.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/read.hpp"

namespace uavroute::protocol {

namespace {

json position(const Coord& c) {
  return json::array({c[0], c[1]});
}

json point_feature(const Coord& at, json properties) {
  return {{"type", "Feature"},
          {"geometry", {{"type", "Point"}, {"coordinates", position(at)}}},
          {"properties", std::move(properties)}};
}

// The line cut where it crosses the antimeridian (a step of more than 180°
// in longitude), each crossing interpolated onto ±180.
std::vector<std::vector<Coord>> cut_at_antimeridian(const std::vector<Coord>& line) {
  std::vector<std::vector<Coord>> parts(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (i > 0 && std::fabs(line[i][0] - line[i - 1][0]) > 180.0) {
      const Coord a = line[i - 1], b = line[i];
      const double east = a[0] > 0 ? 180.0 : -180.0;  // the side a is on
      const double b_lon = b[0] + (east > 0 ? 360.0 : -360.0);
      const double f = (east - a[0]) / (b_lon - a[0]);
      const double lat = a[1] + f * (b[1] - a[1]);
      parts.back().push_back({east, lat});
      parts.push_back({{-east, lat}});
    }
    parts.back().push_back(line[i]);
  }
  return parts;
}

json line_geometry(const std::vector<Coord>& line) {
  auto coords = [](const std::vector<Coord>& part) {
    json a = json::array();
    for (const Coord& c : part)
      a.push_back(position(c));
    // A route of one point (a UAV that flies nowhere) is still a line.
    if (part.size() == 1) a.push_back(position(part[0]));
    return a;
  };
  const auto parts = cut_at_antimeridian(line);
  if (parts.size() == 1) return {{"type", "LineString"}, {"coordinates", coords(parts[0])}};
  json multi = json::array();
  for (const auto& p : parts)
    multi.push_back(coords(p));
  return {{"type", "MultiLineString"}, {"coordinates", multi}};
}

}  // namespace

json geojson_from_map(const MapView& v) {
  if (!v.geographic) {
    throw ProtocolError(kInvalidParams, "frame",
                        "GeoJSON positions are WGS84: give the mission \"frame\": \"wgs84\", or "
                        "an origin to place the plane on the Earth (--origin LAT,LON)");
  }
  json features = json::array();
  for (std::size_t i = 0; i < v.routes.size(); ++i) {
    const MapView::Route& r = v.routes[i];
    if (r.line.empty()) continue;
    json props = {{"kind", "route"},     {"uav", r.uav},
                  {"order", r.sequence}, {"stops", r.sequence.size()},
                  {"length", r.length},  {"capped", r.capped}};
    if (r.time) props["time"] = *r.time;
    features.push_back(
        {{"type", "Feature"}, {"geometry", line_geometry(r.line)}, {"properties", props}});
  }
  for (const MapView::Uav& u : v.uavs) {
    features.push_back(point_feature(
        u.at,
        {{"kind", "uav"}, {"uav", u.id}, {"heading", u.heading}, {"turn_radius", u.turn_radius}}));
  }
  for (const MapView::Destination& d : v.destinations) {
    if (d.uav.empty()) continue;
    features.push_back(point_feature(
        d.at, {{"kind", "destination"}, {"id", d.id}, {"uav", d.uav}, {"order", d.order}}));
  }
  for (const MapView::Unassigned& u : v.unassigned) {
    for (const MapView::Destination& d : v.destinations) {
      if (d.id != u.id) continue;
      features.push_back(
          point_feature(d.at, {{"kind", "unassigned"}, {"id", d.id}, {"reason", u.reason}}));
    }
  }
  json out = {{"type", "FeatureCollection"}, {"features", std::move(features)}};
  out["mission"] = v.mission;
  if (v.version) out["version"] = *v.version;
  out["cost"] = v.cost;
  out["lower_bound"] = v.lower_bound;
  return out;
}

}  // namespace uavroute::protocol
