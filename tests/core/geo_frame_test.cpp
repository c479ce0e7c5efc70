// The projection to a mission's local plane: round trips, distances and
// headings against GeographicLib's geodesics (an independent computation),
// and the errors of out-of-range input.
#include <catch2/catch.hpp>

#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <functional>
#include <random>

#include "core/error.hpp"
#include "core/geo_frame.hpp"
#include "core/geometry.hpp"

using namespace uavroute;

namespace {

// The point `d` metres from `from` along azimuth `azi` (degrees), on the
// ellipsoid.
LatLon direct(const LatLon& from, double azi, double d) {
  LatLon out;
  GeographicLib::Geodesic::WGS84().Direct(from.lat, from.lon, azi, d, out.lat, out.lon);
  return out;
}

const LatLon kOrigins[] = {
    {47.3769, 8.5417},     // Zürich
    {0.0, 0.0},            // the equator
    {-33.8688, 151.2093},  // Sydney
    {69.6492, 18.9553},    // Tromsø
    {64.8378, -147.7164},  // Fairbanks
    {-16.5, 179.9},        // Fiji, by the antimeridian
};

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.field();
  }
  return "no error";
}

}  // namespace

TEST_CASE("geo frame: lat/lon to the plane and back within a micrometre", "[geo]") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> azi(-180.0, 180.0), dist(0.0, kMaxGeoDistance);
  for (const LatLon& o : kOrigins) {
    const GeoFrame f(o);
    CHECK(f.to_plane(o).x == Approx(0.0).margin(1e-9));
    CHECK(f.to_plane(o).y == Approx(0.0).margin(1e-9));
    for (int i = 0; i < 300; ++i) {
      const LatLon p = direct(o, azi(rng), i < 100 ? dist(rng) / 100.0 : dist(rng));
      const LatLon back = f.to_geo(f.to_plane(p));
      INFO("origin " << o.lat << "," << o.lon << " point " << p.lat << "," << p.lon);
      CHECK(GeoFrame::geodesic_distance(p, back) < 1e-6);
    }
  }
}

TEST_CASE("geo frame: the plane's axes are east and north at the origin", "[geo]") {
  const GeoFrame f(kOrigins[0]);
  const Point east = f.to_plane(direct(kOrigins[0], 90.0, 1000.0));
  const Point north = f.to_plane(direct(kOrigins[0], 0.0, 1000.0));
  CHECK(east.x == Approx(1000.0).margin(1e-3));
  CHECK(east.y == Approx(0.0).margin(0.1));  // the parallel curves away from the east axis
  CHECK(north.x == Approx(0.0).margin(1e-6));
  CHECK(north.y == Approx(1000.0).margin(1e-3));
}

TEST_CASE("geo frame: distances from the origin within the documented error", "[geo]") {
  // docs/maps.md: the projection shortens radial distances by about
  // d³ / (6 R²); the bounds here are that with a margin, and the error
  // must be a shortening, never a stretch.
  const struct {
    double d, most;
  } rows[] = {{10e3, 0.01}, {50e3, 0.6}, {200e3, 40.0}, {999e3, 4200.0}};  // 1,000 km is the limit
  for (const LatLon& o : kOrigins) {
    const GeoFrame f(o);
    for (const auto& row : rows) {
      for (double azi = -180.0; azi < 180.0; azi += 15.0) {
        const Point p = f.to_plane(direct(o, azi, row.d));
        const double err = row.d - std::hypot(p.x, p.y);
        INFO("origin " << o.lat << " d " << row.d << " azimuth " << azi);
        CHECK(err >= -1e-6);
        CHECK(err <= row.most);
      }
    }
  }
}

TEST_CASE("geo frame: headings follow the projected track, both ways", "[geo]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> azi(-180.0, 180.0), dist(0.0, 500e3), deg(0.0, 360.0);
  for (const LatLon& o : kOrigins) {
    const GeoFrame f(o);
    for (int i = 0; i < 200; ++i) {
      const LatLon p = direct(o, azi(rng), dist(rng));
      const double h = deg(rng);
      // The direction in the plane of a short track flown from p at h.
      const Point a = f.to_plane(p), b = f.to_plane(direct(p, h, 1.0));
      const double track = std::atan2(b.y - a.y, b.x - a.x);
      const Angle plane = f.heading_to_plane(p, h);
      INFO("origin " << o.lat << " heading " << h);
      CHECK(std::fabs(wrap_pi(plane - track)) < 1e-5);
      const double back = f.heading_to_geo(p, plane);
      CHECK(std::fabs(wrap_pi((back - h) * kPi / 180.0)) < 1e-9);
      CHECK(back >= 0.0);
      CHECK(back < 360.0);
    }
  }
  // At the origin, north is +y and east is +x.
  const GeoFrame f(kOrigins[0]);
  CHECK(f.heading_to_plane(kOrigins[0], 0.0) == Approx(kPi / 2));
  CHECK(std::fabs(wrap_pi(f.heading_to_plane(kOrigins[0], 90.0))) < 1e-12);
  CHECK(f.heading_to_plane(kOrigins[0], -90.0) == Approx(kPi));
}

TEST_CASE("geo frame: out-of-range positions and headings name their field", "[geo]") {
  CHECK(field_of([] { GeoFrame({91.0, 0.0}); }) == "origin.lat");
  CHECK(field_of([] { GeoFrame({0.0, -180.5}); }) == "origin.lon");
  const GeoFrame f(kOrigins[0]);
  CHECK(field_of([&] { f.to_plane({std::nan(""), 8.0}, "uavs[1]"); }) == "uavs[1].lat");
  CHECK(field_of([&] { f.to_plane({47.0, 1e9}, "destinations[0]"); }) == "destinations[0].lon");
  // Buenos Aires is not part of a Zürich mission.
  CHECK(field_of([&] { f.to_plane({-34.6, -58.4}, "destinations[2]"); }) == "destinations[2]");
  CHECK(field_of([&] { f.heading_to_plane(kOrigins[0], 400.0, "uav.heading"); }) == "uav.heading");
  CHECK(field_of([&] { f.pose_to_plane(kOrigins[0], std::nan(""), "uav"); }) == "uav.heading");
  CHECK(field_of([&] { f.to_geo({1e7, 0.0}); }) == "position");
  CHECK(field_of([&] { f.to_plane({90.0, 8.0}); }) == "position");  // the pole: 4,700 km away
  CHECK(field_of([&] { f.to_plane(direct(kOrigins[0], 30.0, 999e3)); }) == "no error");
}
