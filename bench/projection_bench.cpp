// uavroute-bench projection: how far the mission plane's distances are from
// the Earth's (docs/maps.md). Not a timing: it measures the projection of
// core/geo_frame.hpp against GeographicLib's geodesic distances, at 10, 50,
// 200, 500 and 990 km from the origin, every 5° of azimuth, for origins
// at several latitudes. Deterministic: the same figures on every run.
#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <cstdio>

#include "bench/bench_support.hpp"
#include "core/geo_frame.hpp"
#include "core/geometry.hpp"

namespace uavroute::bench {

namespace {

LatLon direct(const LatLon& from, double azi, double d) {
  LatLon out;
  GeographicLib::Geodesic::WGS84().Direct(from.lat, from.lon, azi, d, out.lat, out.lon);
  return out;
}

struct Row {
  double radial = 0.0;   // |geodesic − plane| of the distance from the origin, m (worst)
  double leg = 0.0;      // worst relative error of a 1 km leg there, any direction
  double heading = 0.0;  // worst angle between true north and the plane's +y, degrees
};

Row measure(double d) {
  const LatLon origins[] = {{0.0, 0.0}, {47.3769, 8.5417}, {69.6492, 18.9553}, {-33.87, 151.21}};
  Row row;
  for (const LatLon& o : origins) {
    const GeoFrame f(o);
    for (double azi = -180.0; azi < 180.0; azi += 5.0) {
      const LatLon p = direct(o, azi, d);
      const Point q = f.to_plane(p);
      row.radial = std::max(row.radial, std::fabs(d - std::hypot(q.x, q.y)));
      for (double leg_azi = 0.0; leg_azi < 180.0; leg_azi += 15.0) {
        const Point r = f.to_plane(direct(p, leg_azi, 1000.0));
        row.leg = std::max(row.leg, std::fabs(distance(q, r) - 1000.0) / 1000.0);
      }
      const double north = f.heading_to_plane(p, 0.0);
      row.heading = std::max(row.heading, std::fabs(wrap_pi(north - kPi / 2)) * 180.0 / kPi);
    }
  }
  return row;
}

int run() {
  std::printf(
      "| distance from the origin | distance error (worst) | relative | a 1 km leg there | "
      "true north vs the plane's +y |\n|---|---|---|---|---|\n");
  for (double d : {10e3, 50e3, 200e3, 500e3, 990e3}) {  // 1,000 km is the limit
    const Row r = measure(d);
    std::printf("| %.0f km | %.4g m | %.2g | %.3g m | %.2f° |\n", d / 1000, r.radial, r.radial / d,
                r.leg * 1000.0, r.heading);
  }
  return 0;
}

}  // namespace

void add_projection_bench(CLI::App& app, cli::Context& ctx) {
  CLI::App* cmd = app.add_subcommand(
      "projection",
      "the mission plane's distance errors against geodesics (docs/maps.md)\n"
      "\n"
      "Projects points 10, 50, 200, 500 and 990 km from origins at 0°, 47°, 70°\n"
      "and -34° latitude, every 5° of azimuth, and prints the worst error of the\n"
      "distance from the origin, of a 1 km leg there, and the angle between true\n"
      "north and the plane's +y (what the heading conversion corrects).");
  cli::on_run(cmd, ctx, [] { return run(); });
}

}  // namespace uavroute::bench
