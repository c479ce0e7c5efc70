#include "tests/oracle/dubins_geometric.hpp"

#include <cmath>
#include <limits>

namespace uavroute::oracle {

namespace {

struct V {
  double x, y;
};
V operator-(V a, V b) {
  return {a.x - b.x, a.y - b.y};
}
V operator+(V a, V b) {
  return {a.x + b.x, a.y + b.y};
}
V operator*(double s, V a) {
  return {s * a.x, s * a.y};
}
double norm(V a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}
double ang(V a) {
  return std::atan2(a.y, a.x);
}

// Counter-clockwise sweep from angle a to angle b, in [0, 2π); sweeps within
// 1e-10 of a full turn are rounding and count as none.
double ccw(double a, double b) {
  const double two_pi = 2.0 * kPi;
  double s = std::fmod(b - a, two_pi);
  if (s < 0) s += two_pi;
  if (s > two_pi - 1e-10) s = 0;
  return s;
}

}  // namespace

DubinsAnswer geometric_dubins(const Pose& a, const Pose& b, double r) {
  const V p0{a.x, a.y};
  const V p1{b.x, b.y};
  const V h0{std::cos(a.heading), std::sin(a.heading)};
  const V h1{std::cos(b.heading), std::sin(b.heading)};
  // Left circles lie to the left of the heading, right circles to the right.
  const V l0 = p0 + r * V{-h0.y, h0.x};
  const V r0 = p0 + r * V{h0.y, -h0.x};
  const V l1 = p1 + r * V{-h1.y, h1.x};
  const V r1 = p1 + r * V{h1.y, -h1.x};
  DubinsAnswer best{std::numeric_limits<double>::infinity(), "none"};
  auto offer = [&](double len, const char* w) {
    if (len < best.length) best = {len, w};
  };
  // LSL / RSR: the outer tangent, parallel to the line of centres.
  {
    const V c = l1 - l0;
    const double dist = norm(c);
    const double psi = dist > 0 ? ang(c) : a.heading;
    offer(r * (ccw(a.heading, psi) + ccw(psi, b.heading)) + dist, "LSL");
  }
  {
    const V c = r1 - r0;
    const double dist = norm(c);
    const double psi = dist > 0 ? ang(c) : a.heading;
    offer(r * (ccw(psi, a.heading) + ccw(b.heading, psi)) + dist, "RSR");
  }
  // LSR / RSL: the inner tangent crossing the line of centres; needs the
  // circles apart by at least 2r.
  {
    const V c = r1 - l0;
    const double dist = norm(c);
    if (dist >= 2 * r) {
      const double ell = std::sqrt(dist * dist - 4 * r * r);
      const double psi = ang(c) + std::atan2(2 * r, ell);
      offer(r * (ccw(a.heading, psi) + ccw(b.heading, psi)) + ell, "LSR");
    }
  }
  {
    const V c = l1 - r0;
    const double dist = norm(c);
    if (dist >= 2 * r) {
      const double ell = std::sqrt(dist * dist - 4 * r * r);
      const double psi = ang(c) - std::atan2(2 * r, ell);
      offer(r * (ccw(psi, a.heading) + ccw(psi, b.heading)) + ell, "RSL");
    }
  }
  // CCC: a middle circle of the opposite sense touching both end circles,
  // its centre 2r from each; both intersection points are tried.
  for (const bool lrl : {true, false}) {
    const V c0 = lrl ? l0 : r0;
    const V c1 = lrl ? l1 : r1;
    const V c = c1 - c0;
    const double dist = norm(c);
    if (dist > 4 * r || dist == 0) continue;
    const double h = std::sqrt(std::max(0.0, 4 * r * r - dist * dist / 4));
    const V mid = 0.5 * (c0 + c1);
    const V n{-c.y / dist, c.x / dist};
    for (const double s : {1.0, -1.0}) {
      const V m = mid + (s * h) * n;
      const double g0 = ang(m - c0);  // switch point seen from c0
      const double g1 = ang(m - c1);  // switch point seen from c1
      double len;
      if (lrl) {
        len = r * (ccw(a.heading - kPi / 2, g0) + ccw(ang(c1 - m), ang(c0 - m)) +
                   ccw(g1, b.heading - kPi / 2));
      } else {
        len = r * (ccw(g0, a.heading + kPi / 2) + ccw(ang(c0 - m), ang(c1 - m)) +
                   ccw(b.heading + kPi / 2, g1));
      }
      offer(len, lrl ? "LRL" : "RLR");
    }
  }
  return best;
}

}  // namespace uavroute::oracle
