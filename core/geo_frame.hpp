// A mission's local plane on the Earth: positions given as WGS84 latitude
// and longitude (degrees) projected to an east-north tangent plane around an
// origin, and back; headings in degrees clockwise from true north turned
// into the plane's radians counter-clockwise from +x (east), and back.
//
// The plane is GeographicLib's LocalCartesian at the origin (height 0): a
// point of the ellipsoid goes to its east and north coordinates there (the
// up coordinate is dropped: an orthographic projection onto the tangent
// plane). Back from the plane, a point is the point of the ellipsoid's
// surface (height 0), on the origin's side, whose projection it is (a few
// Newton steps on the height). Headings follow the projection's
// differential at the point (the direction the projected track takes), so
// that true north far from the origin is not taken for the plane's +y:
// 200 km east of an origin at 47° N they differ by ~2°.
//
// Accuracy (docs/maps.md, measured against GeographicLib's geodesics): the
// projection shortens distances radial to the origin by ~d³/6R² (0.004 m at
// 10 km, 0.5 m at 50 km, 33 m at 200 km from the origin); tangential
// distances are exact to first order. Points farther than kMaxGeoDistance
// from the origin are refused: the projection folds back beyond a quarter
// of the globe, and long before that its distances are of little use.
//
// Errors (uavroute::Error, invalid_argument, naming the field): latitude
// outside [-90, 90], longitude outside [-180, 180], non-finite values, a
// point too far from the origin, a heading outside [-360, 360] degrees.
//
// Usage:
//   GeoFrame f({47.3769, 8.5417});                  // Zürich
//   Point p = f.to_plane({47.40, 8.60}, "uavs[0]");  // metres east, north
//   LatLon q = f.to_geo(p);                          // back (to < 1 µm)
//   Angle h = f.heading_to_plane(q, 90.0);           // due east ≈ 0 rad
#pragma once

#include <memory>
#include <string>

#include "core/types.hpp"

namespace uavroute {

struct LatLon {
  double lat = 0.0;  // degrees north, [-90, 90]
  double lon = 0.0;  // degrees east, [-180, 180]
  friend bool operator==(const LatLon&, const LatLon&) = default;
};

/// The farthest a geographic mission's point may be from its origin
/// (metres along the ellipsoid).
inline constexpr double kMaxGeoDistance = 1'000'000.0;
/// |heading| in degrees accepted from a geographic mission.
inline constexpr double kMaxHeadingDegrees = 360.0;

/// Throws Error naming `field`.lat / `field`.lon unless p is a finite
/// latitude in [-90, 90] and longitude in [-180, 180].
void check_lat_lon(const LatLon& p, const std::string& field);

class GeoFrame {
 public:
  /// The plane around `origin` (checked; the field is "origin").
  explicit GeoFrame(LatLon origin);

  const LatLon& origin() const { return origin_; }

  /// East and north metres of `p` in the plane. Checks p (naming `field`)
  /// and its distance from the origin.
  Point to_plane(const LatLon& p, const std::string& field = "position") const;
  /// The point of the ellipsoid whose projection is `p`; invalid_argument
  /// naming `field` when p lies beyond kMaxGeoDistance's circle (no point
  /// of the origin's side projects there).
  LatLon to_geo(const Point& p, const std::string& field = "position") const;

  /// A heading at `at` in degrees clockwise from true north, as radians
  /// counter-clockwise from the plane's +x, in [0, 2π). `at` must be valid.
  Angle heading_to_plane(const LatLon& at, double degrees,
                         const std::string& field = "heading") const;
  /// The plane's heading at `at` back in degrees from true north, [0, 360).
  double heading_to_geo(const LatLon& at, Angle radians) const;

  /// A pose from a position and a heading in degrees (both checked).
  Pose pose_to_plane(const LatLon& at, double degrees, const std::string& field) const;

  /// Geodesic distance between two points on the ellipsoid (metres).
  static double geodesic_distance(const LatLon& a, const LatLon& b);

 private:
  struct Impl;
  LatLon origin_;
  std::shared_ptr<const Impl> impl_;  // immutable: copies share it
};

}  // namespace uavroute
