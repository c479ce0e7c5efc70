// Leg geometry: segments and sampled polylines against the path's own
// pose_at (an independent formula: it advances the start pose, where the
// sampler works from each arc's centre), the cap on points, and routes
// rebuilt from what solvers record.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "core/best.hpp"
#include "core/dubins.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/leg_geometry.hpp"

using namespace uavroute;

namespace {

// The distance from p to the path: dense samples of pose_at, then a ternary
// search around the nearest one.
double distance_to_path(const DubinsPath& path, Point p) {
  const double step = path.radius() > 0 ? path.radius() / 64 : path.length() / 64 + 1e-300;
  const auto at = [&](double t) {
    return distance(path.pose_at(std::clamp(t, 0.0, path.length())).point(), p);
  };
  double best_t = 0.0, best = at(0.0);
  for (double t = 0.0; t <= path.length(); t += step) {
    if (at(t) < best) best = at(t), best_t = t;
  }
  double lo = std::max(0.0, best_t - step), hi = std::min(path.length(), best_t + step);
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    (at(m1) < at(m2) ? hi : lo) = at(m1) < at(m2) ? m2 : m1;
  }
  return std::min({best, at(lo), at(hi), at(path.length())});
}

std::vector<DubinsPath> random_paths(std::mt19937_64& rng, double r, double scale) {
  std::uniform_real_distribution<double> u(-50.0, 50.0), h(0.0, kTwoPi);
  std::vector<DubinsPath> out;
  for (int i = 0; i < 12; ++i) {
    const Pose a{scale + u(rng) * r, u(rng) * r, h(rng)};
    const Pose b{scale + u(rng) * r * (i % 3 == 0 ? 0.05 : 1.0), u(rng) * r, h(rng)};
    out.push_back(i % 2 ? dubins_shortest(a, b, r) : dubins_to_point(a, b.point(), r));
  }
  return out;
}

}  // namespace

TEST_CASE("leg geometry: segments start where pose_at says, arcs about their centre",
          "[geometry]") {
  std::mt19937_64 rng(1);
  for (double r : {0.01, 1.0, 40.0, 1e5}) {
    for (const DubinsPath& path : random_paths(rng, r, 0.0)) {
      Length t = 0.0;
      for (const SegmentGeometry& s : path_segments(path)) {
        const Pose expect = path.pose_at(t);
        CHECK(distance(s.start.point(), expect.point()) <= 1e-9 * r);
        if (s.kind != Segment::straight) {
          CHECK(std::fabs(distance(s.centre, s.start.point()) - r) <= 1e-9 * r);
          CHECK(std::fabs(distance(s.centre, s.end.point()) - r) <= 1e-9 * r);
          CHECK(s.radius == r);
        }
        t += s.length;
      }
      CHECK(t == Approx(path.length()));
    }
  }
}

TEST_CASE("leg geometry: sampled points lie on the Dubins path to 1e-6 r", "[geometry]") {
  std::mt19937_64 rng(2);
  // Far from the origin too: coordinates of 10⁶ m with a 1 m radius.
  const struct {
    double r, offset;
  } cases[] = {{0.01, 0.0}, {1.0, 0.0}, {40.0, 3000.0}, {1e5, 0.0}, {1.0, 1e6}};
  for (const auto& c : cases) {
    const std::vector<DubinsPath> paths = random_paths(rng, c.r, c.offset);
    for (const DubinsPath& path : paths) {
      const Polyline line = sample_paths(std::span(&path, 1), {.arc = c.r / 4, .straight = c.r});
      CHECK_FALSE(line.capped);
      CHECK(line.points.front() == path.start().point());
      CHECK(distance(line.points.back(), path.end().point()) <= 1e-9 * (c.r + c.offset));
      for (std::size_t i = 0; i < line.points.size(); ++i) {
        INFO("r " << c.r << " word " << word_name(path.word()) << " point " << i);
        CHECK(distance_to_path(path, line.points[i]) <= 1e-6 * c.r);
        // Neighbours are at most one spacing apart (a chord is no longer than its arc).
        if (i > 0) CHECK(distance(line.points[i - 1], line.points[i]) <= c.r * (1 + 1e-9));
      }
    }
  }
}

TEST_CASE("leg geometry: arcs at r/4 never need more than 76 interior points a leg", "[geometry]") {
  std::mt19937_64 rng(3);
  const std::vector<DubinsPath> paths = random_paths(rng, 5.0, 0.0);
  const Polyline line = sample_paths(paths, {.arc = 1.25, .max_interior = 76 * paths.size()});
  CHECK_FALSE(line.capped);
  CHECK(line.arc_spacing == 1.25);
}

TEST_CASE("leg geometry: a 20,000 km leg with a 1 cm radius is capped, and says so", "[geometry]") {
  const DubinsPath leg = dubins_shortest({-1e7, 0, 0}, {1e7, 0, kPi}, 0.01);
  const Polyline line =
      sample_paths(std::span(&leg, 1), {.arc = 0.0025, .straight = 0.0025, .max_interior = 1000});
  CHECK(line.capped);
  CHECK(line.points.size() <= 1000 + 4);
  CHECK(line.arc_spacing > 0.0025);
  CHECK(line.straight_spacing > 0.0025);
  CHECK(line.points.front() == Point{-1e7, 0});
  CHECK(distance(line.points.back(), leg.end().point()) < 1e-6);
  // Nothing at all between segment ends when no interior point is allowed.
  const Polyline bare = sample_paths(std::span(&leg, 1), {.arc = 1.0, .max_interior = 0});
  CHECK(bare.points.size() == path_segments(leg).size() + 1);
}

TEST_CASE("leg geometry: a route rebuilt from its legs flies their lengths through its stops",
          "[geometry]") {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 2000.0);
  Problem p;
  p.uavs.push_back({"a", {0, 0, 0}, 60.0, 0.0, {}});
  p.uavs.push_back({"b", {2000, 2000, 2.0}, 0.0, 0.0, Pose{1900, 2000, 0}});
  for (int i = 0; i < 30; ++i)
    p.destinations.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
  const Solution s =
      solve_best(p, BestOptions{.headings = 8, .time_limit = 0.0, .iterations = 200});
  for (const Route& route : s.routes) {
    const Uav& uav = p.uavs[route.uav];
    std::vector<FlownLeg> legs;
    for (const Leg& l : route.legs) {
      const Point to = l.to == Leg::kEnd ? uav.home_pose().point() : p.destinations[l.to].at;
      legs.push_back({to, l.word, l.arrival_heading});
    }
    const std::vector<DubinsPath> paths = route_paths(uav.pose, uav.turn_radius, legs);
    for (std::size_t i = 0; i < paths.size(); ++i) {
      INFO("uav " << uav.id << " leg " << i << " word " << word_name(route.legs[i].word));
      CHECK(paths[i].word() == route.legs[i].word);
      CHECK(paths[i].length() == Approx(route.legs[i].length).epsilon(1e-9).margin(1e-9));
    }
    const Polyline line = route_polyline(uav.pose, uav.turn_radius, legs, {.arc = 15.0});
    std::size_t next = 0;
    for (const Point& q : line.points) {
      if (next < legs.size() && q == legs[next].to) ++next;
    }
    CHECK(next == legs.size());  // every stop, in order, exactly
    CHECK(line.points.front() == uav.pose.point());
  }
}

TEST_CASE("leg geometry: bad spacings are named", "[geometry]") {
  const DubinsPath leg = dubins_shortest({0, 0, 0}, {10, 0, 0}, 1.0);
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      sample_paths(std::span(&leg, 1), {.arc = bad});
      FAIL("accepted " << bad);
    } catch (const Error& e) {
      CHECK(e.field() == "spacing");
    }
  }
}
