#include "server/protocol/frame_json.hpp"

#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/read.hpp"

namespace uavroute::protocol {

namespace {

LatLon read_lat_lon(const json& j, const std::string& where) {
  return {read_number(j, where, "lat"), read_number(j, where, "lon")};
}

// Core's errors (range checks of the projection) as the wire's.
template <typename F>
auto checked(F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    throw from_core(e);
  }
}

}  // namespace

void Frame::refuse_other_keys(const json& j, const std::string& where) const {
  if (!j.is_object()) return;
  for (const char* key : geo_ ? std::array{"x", "y"} : std::array{"lat", "lon"}) {
    if (!j.contains(key)) continue;
    bad_field(field_path(where, key),
              geo_ ? "a wgs84 problem gives positions as lat and lon (degrees)"
                   : "positions in lat/lon need \"frame\": \"wgs84\" at the top level");
  }
}

Point Frame::read_point(const json& j, const std::string& where) const {
  refuse_other_keys(j, where);
  if (!geo_) return {read_number(j, where, "x"), read_number(j, where, "y")};
  const LatLon p = read_lat_lon(j, where);
  return checked([&] { return geo_->to_plane(p, where); });
}

Pose Frame::read_pose(const json& j, const std::string& where, bool heading_required) const {
  refuse_other_keys(j, where);
  if (!geo_) return protocol::read_pose(j, where, heading_required);
  const LatLon p = read_lat_lon(j, where);
  const double deg =
      heading_required ? read_number(j, where, "heading") : read_number(j, where, "heading", 0.0);
  return checked([&] { return geo_->pose_to_plane(p, deg, where); });
}

void Frame::put_point(json& obj, const Point& p) const {
  if (!geo_) {
    obj["x"] = p.x;
    obj["y"] = p.y;
    return;
  }
  const LatLon q = geo_->to_geo(p);
  obj["lat"] = q.lat;
  obj["lon"] = q.lon;
}

double Frame::heading_out(const Point& at, Angle heading) const {
  if (!geo_) return heading;
  return geo_->heading_to_geo(geo_->to_geo(at), heading);
}

std::array<double, 2> Frame::coordinates(const Point& p) const {
  if (!geo_) return {p.x, p.y};
  const LatLon q = geo_->to_geo(p);
  return {q.lon, q.lat};
}

void Frame::describe(json& top) const {
  top["frame"] = name();
  if (geo_) top["origin"] = {{"lat", geo_->origin().lat}, {"lon", geo_->origin().lon}};
}

Frame frame_from_json(const json& top, const json* first_uav) {
  if (!top.is_object()) return {};
  const std::optional<std::string> name = read_optional_string(top, "", "frame");
  if (!name || *name == "plane") {
    if (top.contains("origin")) bad_field("origin", "only a wgs84 frame has an origin");
    return {};
  }
  if (*name != "wgs84") bad_field("frame", "expected \"plane\" or \"wgs84\"");
  LatLon origin;
  if (top.contains("origin")) {
    const json& o = read_object(top, "", "origin");
    require_object(o, "origin", {"lat", "lon"});
    origin = read_lat_lon(o, "origin");
  } else if (first_uav && first_uav->is_object()) {
    origin = read_lat_lon(*first_uav, "uavs[0]");
    checked([&] {
      check_lat_lon(origin, "uavs[0]");
      return 0;
    });
  } else {
    bad_field("origin", "missing: a wgs84 problem without UAVs needs an origin");
  }
  return checked([&] { return Frame(GeoFrame(origin)); });
}

LatLon parse_lat_lon(const std::string& text, const std::string& field) {
  const auto comma = text.find(',');
  LatLon out;
  auto number = [&](std::string_view s, double& v) {
    while (!s.empty() && s.front() == ' ')
      s.remove_prefix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size();
  };
  if (comma == std::string::npos || !number(std::string_view(text).substr(0, comma), out.lat) ||
      !number(std::string_view(text).substr(comma + 1), out.lon)) {
    throw Error(Errc::invalid_argument, field, "expected LAT,LON in degrees (e.g. 47.37,8.54)");
  }
  check_lat_lon(out, field);
  return out;
}

}  // namespace uavroute::protocol
