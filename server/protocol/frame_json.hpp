// The frame a problem or a mission is given in, at the protocol's edge:
// positions and headings of the wire ⇄ the engine's plane (metres, radians).
//
// - "plane" (the default): positions {"x", "y"} in metres, headings in
//   radians counter-clockwise from +x. Nothing is converted.
// - "wgs84": positions {"lat", "lon"} in degrees, headings in degrees
//   clockwise from true north; projected to the east-north plane around the
//   origin (core/geo_frame.hpp) on the way in, and back on the way out.
//
// A problem or mission declares it at its top level: "frame" and, for
// wgs84, an optional "origin": {"lat", "lon"} (default: the first UAV's
// position). Everything inside is then in that frame; mixing x/y into a
// wgs84 problem (or lat/lon into a planar one) is an error that says so.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/geo_frame.hpp"
#include "core/types.hpp"

namespace uavroute::protocol {

using nlohmann::json;

class Frame {
 public:
  /// The plane (metres, radians).
  Frame() = default;
  /// WGS84 around `origin`.
  explicit Frame(const GeoFrame& geo) : geo_(geo) {}

  bool geographic() const { return geo_.has_value(); }
  const GeoFrame& geo() const { return *geo_; }
  /// "plane" or "wgs84".
  const char* name() const { return geo_ ? "wgs84" : "plane"; }

  /// A position of the frame ({x, y} or {lat, lon}) as a plane point.
  /// Members other than the position's are left to the caller to check.
  Point read_point(const json& j, const std::string& where) const;
  /// A pose: the position and "heading" (radians or degrees; 0 when absent
  /// unless required).
  Pose read_pose(const json& j, const std::string& where, bool heading_required) const;
  /// Throws naming the field when `j` holds the other frame's position
  /// members ("x" in a wgs84 problem, "lat" in a planar one).
  void refuse_other_keys(const json& j, const std::string& where) const;

  /// Sets the position members of `obj` for plane point p.
  void put_point(json& obj, const Point& p) const;
  /// A plane heading at plane point p, in the frame's unit.
  double heading_out(const Point& at, Angle heading) const;
  /// p as [east, north]: [x, y] in the plane, [lon, lat] in wgs84 (the
  /// order of GeoJSON).
  std::array<double, 2> coordinates(const Point& p) const;

  /// {"frame": ..., "origin"?: {...}} members added to a top-level object.
  void describe(json& top) const;

 private:
  std::optional<GeoFrame> geo_;
};

/// The frame a top-level object declares ("frame", "origin"); for wgs84
/// without an origin, the position of `first_uav` (an object of the uavs
/// array, or null). Errors name "frame", "origin" or the UAV's field.
Frame frame_from_json(const json& top, const json* first_uav);

/// "LAT,LON" (degrees) as given on a command line; Error naming `field`.
LatLon parse_lat_lon(const std::string& text, const std::string& field);

}  // namespace uavroute::protocol
