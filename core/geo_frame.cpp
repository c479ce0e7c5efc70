#include "core/geo_frame.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {

constexpr double kDegree = kPi / 180.0;

[[noreturn]] void bad(const std::string& field, const std::string& reason) {
  throw Error(Errc::invalid_argument, field, reason);
}

std::string km(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f km", metres / 1000.0);
  return buf;
}

}  // namespace

struct GeoFrame::Impl {
  GeographicLib::LocalCartesian plane;
  explicit Impl(const LatLon& o) : plane(o.lat, o.lon, 0.0) {}
  // The rotation from east-north-up at `at` to the plane's axes (row-major).
  std::vector<double> rotation(const LatLon& at) const {
    std::vector<double> m(9);
    double x, y, z;
    plane.Forward(at.lat, at.lon, 0.0, x, y, z, m);
    return m;
  }
};

void check_lat_lon(const LatLon& p, const std::string& field) {
  const std::string sep = field.empty() ? "" : ".";
  if (!std::isfinite(p.lat)) bad(field + sep + "lat", "must be finite");
  if (!std::isfinite(p.lon)) bad(field + sep + "lon", "must be finite");
  if (p.lat < -90.0 || p.lat > 90.0) {
    bad(field + sep + "lat", "a latitude is within [-90, 90] degrees");
  }
  if (p.lon < -180.0 || p.lon > 180.0) {
    bad(field + sep + "lon", "a longitude is within [-180, 180] degrees");
  }
}

GeoFrame::GeoFrame(LatLon origin) : origin_(origin) {
  check_lat_lon(origin, "origin");
  impl_ = std::make_shared<const Impl>(origin);
}

double GeoFrame::geodesic_distance(const LatLon& a, const LatLon& b) {
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat, a.lon, b.lat, b.lon, s12);
  return s12;
}

Point GeoFrame::to_plane(const LatLon& p, const std::string& field) const {
  check_lat_lon(p, field);
  const double d = geodesic_distance(origin_, p);
  if (d > kMaxGeoDistance) {
    bad(field, km(d) + " from the mission's origin; a geographic mission spans at most " +
                   km(kMaxGeoDistance) + " from it (docs/maps.md)");
  }
  double x, y, z;
  impl_->plane.Forward(p.lat, p.lon, 0.0, x, y, z);
  return {x, y};
}

LatLon GeoFrame::to_geo(const Point& p, const std::string& field) const {
  if (!is_finite(p)) bad(field, "must be finite");
  // Within this circle the surface point is unique and Newton's method on
  // the height converges in a few steps (the sphere's answer is the start).
  const double a = GeographicLib::Constants::WGS84_a();
  const double rho2 = p.x * p.x + p.y * p.y;
  if (rho2 > 0.81 * a * a) bad(field, "too far from the origin to be a point of the Earth");
  double z = -rho2 / (a + std::sqrt(a * a - rho2));
  std::vector<double> m(9);
  LatLon out;
  for (int step = 0; step < 12; ++step) {
    double h = 0.0;
    impl_->plane.Reverse(p.x, p.y, z, out.lat, out.lon, h, m);
    if (std::fabs(h) < 1e-10) break;
    // Moving along the plane's up axis by dz changes the height by about
    // (up at the point) · (plane's up) · dz = m[8] · dz.
    z -= h / m[8];
  }
  return out;
}

Angle GeoFrame::heading_to_plane(const LatLon& at, double degrees, const std::string& field) const {
  if (!std::isfinite(degrees)) bad(field, "must be finite");
  if (std::fabs(degrees) > kMaxHeadingDegrees) {
    bad(field, "a heading is in degrees clockwise from north, within [-360, 360]");
  }
  const std::vector<double> m = impl_->rotation(at);
  const double e = std::sin(degrees * kDegree), n = std::cos(degrees * kDegree);
  return mod2pi(std::atan2(m[3] * e + m[4] * n, m[0] * e + m[1] * n));
}

double GeoFrame::heading_to_geo(const LatLon& at, Angle radians) const {
  const std::vector<double> m = impl_->rotation(at);
  // Solve [m0 m1; m3 m4] (e, n) = (cos θ, sin θ): the local east and north
  // components of the direction whose projection is θ.
  const double c = std::cos(radians), s = std::sin(radians);
  const double det = m[0] * m[4] - m[1] * m[3];
  const double e = (c * m[4] - m[1] * s) / det;
  const double n = (m[0] * s - m[3] * c) / det;
  double deg = std::atan2(e, n) / kDegree;
  if (deg < 0.0) deg += 360.0;
  return deg >= 360.0 ? 0.0 : deg;
}

Pose GeoFrame::pose_to_plane(const LatLon& at, double degrees, const std::string& field) const {
  const Point p = to_plane(at, field);
  return {p.x, p.y, heading_to_plane(at, degrees, field + (field.empty() ? "" : ".") + "heading")};
}

}  // namespace uavroute
