#include "core/dubins.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {

constexpr std::array<std::array<Segment, 3>, 11> kSegments = {{
    {Segment::left, Segment::straight, Segment::left},          // LSL
    {Segment::left, Segment::straight, Segment::right},         // LSR
    {Segment::right, Segment::straight, Segment::left},         // RSL
    {Segment::right, Segment::straight, Segment::right},        // RSR
    {Segment::right, Segment::left, Segment::right},            // RLR
    {Segment::left, Segment::right, Segment::left},             // LRL
    {Segment::left, Segment::straight, Segment::straight},      // LS
    {Segment::right, Segment::straight, Segment::straight},     // RS
    {Segment::left, Segment::right, Segment::straight},         // LR
    {Segment::right, Segment::left, Segment::straight},         // RL
    {Segment::straight, Segment::straight, Segment::straight},  // S
}};

void check_inputs(const Pose& from, const Pose& to, double radius) {
  require_radius(radius, "turn_radius");
  require_finite(from, "from");
  require_finite(to, "to");
}

// Normalised segment lengths (t, p, q) of one word, in turning radii.
using Tpq = std::array<double, 3>;

}  // namespace

struct DubinsPathAccess {
  static DubinsPath make(const Pose& from, double r, DubinsWord w, std::array<Length, 3> seg) {
    return DubinsPath(DubinsPath::Unchecked{}, from, r, w, seg);
  }
};

namespace {

DubinsPath make_path(const Pose& from, double r, DubinsWord w, const Tpq& tpq) {
  return DubinsPathAccess::make(from, r, w, {tpq[0] * r, tpq[1] * r, tpq[2] * r});
}

// ---------------------------------------------------------------------------
// The six-word baseline, in the classic normalised frame: the start is moved
// to the origin, the goal onto the +x axis at distance d = D / r, and the
// headings become alpha and beta (Shkel & Lumelsky, 2001).
struct AngleFrame {
  double d, alpha, beta, sa, ca, sb, cb, cab;
};

AngleFrame angle_frame(const Pose& from, const Pose& to, double r) {
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  const double dist = std::hypot(dx, dy);
  const double theta = dist > 0.0 ? mod2pi(std::atan2(dy, dx)) : 0.0;
  AngleFrame f{};
  f.d = dist / r;
  f.alpha = mod2pi(from.heading - theta);
  f.beta = mod2pi(to.heading - theta);
  f.sa = std::sin(f.alpha);
  f.ca = std::cos(f.alpha);
  f.sb = std::sin(f.beta);
  f.cb = std::cos(f.beta);
  f.cab = std::cos(f.alpha - f.beta);
  return f;
}

std::optional<Tpq> word_by_angles(const AngleFrame& f, DubinsWord w) {
  const double d = f.d;
  const double d2 = d * d;
  switch (w) {
    case DubinsWord::LSL: {
      const double p2 = 2.0 + d2 - 2.0 * f.cab + 2.0 * d * (f.sa - f.sb);
      if (p2 < 0.0) return std::nullopt;
      // Coincident circles (a zero vector) are a pure arc: take t = 0.
      const double vx = d + f.sa - f.sb;
      const double vy = f.cb - f.ca;
      const double phi = (vx == 0.0 && vy == 0.0) ? f.alpha : std::atan2(vy, vx);
      return Tpq{mod2pi(phi - f.alpha), std::sqrt(p2), mod2pi(f.beta - phi)};
    }
    case DubinsWord::RSR: {
      const double p2 = 2.0 + d2 - 2.0 * f.cab + 2.0 * d * (f.sb - f.sa);
      if (p2 < 0.0) return std::nullopt;
      const double vx = d - f.sa + f.sb;
      const double vy = f.ca - f.cb;
      const double phi = (vx == 0.0 && vy == 0.0) ? f.alpha : std::atan2(vy, vx);
      return Tpq{mod2pi(f.alpha - phi), std::sqrt(p2), mod2pi(phi - f.beta)};
    }
    case DubinsWord::LSR: {
      const double p2 = -2.0 + d2 + 2.0 * f.cab + 2.0 * d * (f.sa + f.sb);
      if (p2 < 0.0) return std::nullopt;
      const double p = std::sqrt(p2);
      const double phi = std::atan2(-f.ca - f.cb, d + f.sa + f.sb) - std::atan2(-2.0, p);
      return Tpq{mod2pi(phi - f.alpha), p, mod2pi(phi - f.beta)};
    }
    case DubinsWord::RSL: {
      const double p2 = -2.0 + d2 + 2.0 * f.cab - 2.0 * d * (f.sa + f.sb);
      if (p2 < 0.0) return std::nullopt;
      const double p = std::sqrt(p2);
      const double phi = std::atan2(f.ca + f.cb, d - f.sa - f.sb) - std::atan2(2.0, p);
      return Tpq{mod2pi(f.alpha - phi), p, mod2pi(f.beta - phi)};
    }
    case DubinsWord::RLR: {
      const double c = (6.0 - d2 + 2.0 * f.cab + 2.0 * d * (f.sa - f.sb)) / 8.0;
      if (std::fabs(c) > 1.0) return std::nullopt;
      const double phi = std::atan2(f.ca - f.cb, d - f.sa + f.sb);
      const double p = mod2pi(kTwoPi - std::acos(c));
      const double t = mod2pi(f.alpha - phi + p / 2.0);
      return Tpq{t, p, mod2pi(f.alpha - f.beta - t + p)};
    }
    case DubinsWord::LRL: {
      const double c = (6.0 - d2 + 2.0 * f.cab + 2.0 * d * (f.sb - f.sa)) / 8.0;
      if (std::fabs(c) > 1.0) return std::nullopt;
      const double phi = std::atan2(f.cb - f.ca, d + f.sa - f.sb);
      const double p = mod2pi(kTwoPi - std::acos(c));
      const double t = mod2pi(phi - f.alpha + p / 2.0);
      return Tpq{t, p, mod2pi(f.beta - f.alpha - t + p)};
    }
    default:
      return std::nullopt;
  }
}

// ---------------------------------------------------------------------------
// Fast elementary functions for the hot path. Both reduce the argument to a
// small interval around a tabulated point and finish with a short Taylor
// series whose first omitted term is below 1e-19, so they agree with the
// library to a few units in the last place (tested to 1e-15), at a third of
// its cost. The library handles every corner of IEEE arithmetic; here the
// inputs are finite by construction.

struct TrigTables {
  std::array<double, 17> atan_steps;  // atan(j / 16)
  std::array<double, 256> sin_steps;  // sin(j π / 128), j = 0 .. 255
  // Unfolding an octant: angle = base + sign · (angle in the first octant),
  // indexed by steep | west << 1 | south << 2.
  std::array<double, 8> octant_base;
  std::array<double, 8> octant_sign;
  TrigTables() {
    for (int j = 0; j <= 16; ++j)
      atan_steps[static_cast<std::size_t>(j)] = std::atan(j / 16.0);
    for (int j = 0; j < 256; ++j)
      sin_steps[static_cast<std::size_t>(j)] = std::sin(j * kPi / 128);
    for (int o = 0; o < 8; ++o) {
      // Apply the three reflections in order, steep (π/2 − r), west (π − r),
      // south (2π − r), tracking r ↦ base + sign · r.
      double base = 0.0;
      double sign = 1.0;
      if (o & 1) base = kPi / 2 - base, sign = -sign;
      if (o & 2) base = kPi - base, sign = -sign;
      if (o & 4) base = kTwoPi - base, sign = -sign;
      octant_base[static_cast<std::size_t>(o)] = base;
      octant_sign[static_cast<std::size_t>(o)] = sign;
    }
  }
};
const TrigTables kTrig;

// sin and cos of x. |x| ≤ 1e4 (any heading a caller uses) takes the fast
// path: x = k·π/128 + u with |u| ≤ π/256, k reduced mod 256, and the angle
// addition formulas over tabulated sin/cos of k·π/128.
inline void fast_sincos(double x, double& s, double& c) {
  if (!(std::fabs(x) <= 1e4)) {
    ::sincos(x, &s, &c);
    return;
  }
  // π/128 split in two so that k·hi is exact for |k| < 2^21 (Cody & Waite).
  constexpr double kStep = kPi / 128;
  constexpr double kStepHi = 0.02454369259066879749298095703125;  // 28 significant bits
  constexpr double kStepLo = kStep - kStepHi;
  const double kf = std::nearbyint(x * (1.0 / kStep));
  const double u = (x - kf * kStepHi) - kf * kStepLo;
  const int k = static_cast<int>(kf) & 255;  // the angle k·π/128 mod 2π
  // Table lookups, not a switch on the quadrant: the quadrant is a coin flip.
  const double sk = kTrig.sin_steps[static_cast<std::size_t>(k)];
  const double ck = kTrig.sin_steps[static_cast<std::size_t>((k + 64) & 255)];
  const double u2 = u * u;
  const double su =
      u * (1.0 + u2 * (-1.0 / 6 + u2 * (1.0 / 120 + u2 * (-1.0 / 5040 + u2 * (1.0 / 362880)))));
  const double cu =
      1.0 + u2 * (-0.5 +
                  u2 * (1.0 / 24 + u2 * (-1.0 / 720 + u2 * (1.0 / 40320 + u2 * (-1.0 / 3628800)))));
  s = sk * cu + ck * su;
  c = ck * cu - sk * su;
}

// The angle of (x, y) in [0, 2π):
//   1. fold (x, y) into the first octant: a = min/max of |x|, |y| ∈ [0, 1];
//   2. atan(a) = atan(c) + atan(u) with c = j/16 the nearest sixteenth and
//      u = (a − c) / (1 + a c), so |u| ≤ 1/32;
//   3. atan(u) by its Taylor series to u⁹ (the first omitted term, u¹¹/11,
//      is below 3e-18);
//   4. unfold the octant with a table indexed by three bits (which of |x|,
//      |y| is larger, and the two signs).
inline double fast_arg2pi(double x, double y) {
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  // For non-negative doubles the bit patterns order as the numbers do, so
  // integer compares and masks pick the larger without a branch.
  const std::uint64_t bx = std::bit_cast<std::uint64_t>(ax);
  const std::uint64_t by = std::bit_cast<std::uint64_t>(ay);
  const std::uint64_t steep_mask = 0 - static_cast<std::uint64_t>(by > bx);
  const double hi = std::bit_cast<double>((by & steep_mask) | (bx & ~steep_mask));
  const double lo = std::bit_cast<double>((bx & steep_mask) | (by & ~steep_mask));
  const double a = lo / (hi + std::numeric_limits<double>::min());
  const int j = static_cast<int>(a * 16.0 + 0.5);
  const double c = j * 0.0625;
  const double u = (a - c) / (1.0 + a * c);
  const double u2 = u * u;
  // u − u³/3 + … + u⁹/9 by Estrin's scheme: the terms are combined in a
  // tree, not a chain, which halves the latency of the series.
  const double u4 = u2 * u2;
  const double series = u * ((1.0 - u2 / 3) + u4 * ((1.0 / 5 - u2 / 7) + u4 * (1.0 / 9)));
  const double r = kTrig.atan_steps[static_cast<std::size_t>(j)] + series;
  const std::size_t octant =
      static_cast<std::size_t>((steep_mask & 1) | ((std::bit_cast<std::uint64_t>(x) >> 63) << 1) |
                               ((std::bit_cast<std::uint64_t>(y) >> 63) << 2));
  // The zero vector (coincident turning circles) has angle 0, whatever the
  // signs of its zeros: a rare, predictable branch.
  if (hi == 0.0) return 0.0;
  return kTrig.octant_base[octant] + kTrig.octant_sign[octant] * r;
}

// Reductions for the hot path, where each argument's range is known:
// an angle in [0, 2π] (from fast_arg2pi), or a sum of such angles. The
// coin-flip wraps use sign-bit arithmetic; the snap to 0 of an angle a hair
// below 2π (see mod2pi) is a rare, predictable branch.
inline double snap_angle(double a) {
  if (a >= kTwoPi - kAngleSnap) a = 0.0;
  return a;
}
// For a in (−2π, 2π).
inline double wrap_once_up(double a) {
  return snap_angle(a + kTwoPi * negative_flag(a));
}
// For a in [0, 4π).
inline double wrap_once_down(double a) {
  return snap_angle(a - kTwoPi * (1.0 - negative_flag(a - kTwoPi)));
}
// For a in (−4π, 4π).
inline double wrap_twice(double a) {
  a += kTwoPi * negative_flag(a);
  a += kTwoPi * negative_flag(a);
  return wrap_once_down(a);
}

// ---------------------------------------------------------------------------
// The fast method works in the same frame but with unit vectors instead of
// angles: a = (cos α, sin α), b = (cos β, sin β) come from products of the
// headings' sines and cosines with the chord's direction, so no atan2 is
// needed to set up; see fast_shortest for how words are bounded and chosen.
struct VectorFrame {
  double d, sa, ca, sb, cb, cab;
  double turn;  // th1 - th0 reduced to [0, 2π): the net left turn
};

VectorFrame vector_frame(const Pose& from, const Pose& to, double r) {
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  const double dist = std::sqrt(dx * dx + dy * dy);
  double ux = 1.0;
  double uy = 0.0;
  if (dist > 0.0) {
    ux = dx / dist;
    uy = dy / dist;
  }
  double s0, c0, s1, c1;
  fast_sincos(from.heading, s0, c0);
  fast_sincos(to.heading, s1, c1);
  VectorFrame f{};
  f.d = dist / r;
  // Rotating a heading by -θ, with (cos θ, sin θ) = (ux, uy).
  f.ca = c0 * ux + s0 * uy;
  f.sa = s0 * ux - c0 * uy;
  f.cb = c1 * ux + s1 * uy;
  f.sb = s1 * ux - c1 * uy;
  f.cab = f.ca * f.cb + f.sa * f.sb;
  f.turn = mod2pi(to.heading - from.heading);
  return f;
}

struct Best {
  DubinsWord word;
  Tpq tpq;
};

// 1.0 when the angle of z in [0, 2π) exceeds that of w by more than
// rounding, 0.0 otherwise (a tie counts as "not more": bounds stay below).
inline double angle_exceeds(double zx, double zy, double wx, double wy) {
  // Upper half plane [0, π) is 0, lower [π, 2π) is 1. Written with & and |
  // on comparisons so that it compiles to flag arithmetic, not branches.
  const bool hz = (zy < 0.0) | ((zy == 0.0) & (zx < 0.0));
  const bool hw = (wy < 0.0) | ((wy == 0.0) & (wx < 0.0));
  const double cross = wx * zy - wy * zx;  // > 0: z is counter-clockwise of w
  const bool ccw =
      cross > 1e-14 * (std::fabs(zx) + std::fabs(zy)) * (std::fabs(wx) + std::fabs(wy));
  return static_cast<double>((hz & !hw) | ((hz == hw) & ccw));
}

// The fast method: the same six words as the baseline, with every angle
// difference of the closed forms done as a complex product (only two
// sincos, for the headings), and a bound that decides most words without
// any arctangent. In kPoseWords order (LSL, LSR, RSL, RSR, RLR, LRL), z is
// the complex number whose angle is the first arc t (shifted by half the
// middle arc for CCC words) and, with δ = th1 − th0,
//   LSL q = δ − t, LSR q = t − δ, RSL q = t + δ, RSR q = −δ − t,
//   RLR q = −δ − t + mid, LRL q = δ − t + mid   (all mod 2π).
// Lower bounds, in radii:
//   - LSL is p + δ, plus a full turn exactly when t passes δ: a cross
//     product decides, so the bound is the length; RSR likewise with 2π − δ;
//   - a mixed word turns at least the net heading change the short way:
//     t + q ≥ min(δ, 2π − δ), since q ≡ t ∓ δ;
//   - a CCC word's middle arc is longer than π.
// The word with the least bound is evaluated exactly (one fast_arg2pi),
// then any other whose bound undercuts the best length so far.
Best fast_shortest(const VectorFrame& f) {
  constexpr double kQSign[6] = {-1.0, 1.0, 1.0, -1.0, -1.0, -1.0};
  const double inf = std::numeric_limits<double>::infinity();
  const double delta = f.turn;
  const double right_turn = wrap_once_up(-delta);
  const double qconst[6] = {delta, -delta, delta, -delta, -delta, delta};
  const double d = f.d;
  const double d2 = d * d;
  double zx[6], zy[6], body[6], bound[6];
  // (cos δ, sin δ) = b · conj(a).
  const double ex = f.cb * f.ca + f.sb * f.sa;
  const double ey = f.sb * f.ca - f.cb * f.sa;
  {  // LSL: v = (d + sa − sb, cb − ca), p = |v|, z = v · conj(a).
    const double vx = d + f.sa - f.sb;
    const double vy = f.cb - f.ca;
    body[0] = std::sqrt(vx * vx + vy * vy);
    zx[0] = vx * f.ca + vy * f.sa;
    zy[0] = vy * f.ca - vx * f.sa;
    bound[0] = body[0] + delta + kTwoPi * angle_exceeds(zx[0], zy[0], ex, ey);
  }
  {  // RSR: v = (d − sa + sb, ca − cb), z = a · conj(v); e^{i(2π−δ)} = conj(e^{iδ}).
    const double vx = d - f.sa + f.sb;
    const double vy = f.ca - f.cb;
    body[3] = std::sqrt(vx * vx + vy * vy);
    zx[3] = f.ca * vx + f.sa * vy;
    zy[3] = f.sa * vx - f.ca * vy;
    bound[3] = body[3] + right_turn + kTwoPi * angle_exceeds(zx[3], zy[3], ex, -ey);
  }
  const double short_turn = std::min(delta, right_turn);
  {  // LSR: w = (d + sa + sb, −ca − cb), u = (p, −2), z = w · conj(u) · conj(a).
    const double p2 = -2.0 + d2 + 2.0 * f.cab + 2.0 * d * (f.sa + f.sb);
    bound[1] = inf;
    if (p2 >= 0.0) {
      const double p = std::sqrt(p2);
      const double wx = d + f.sa + f.sb;
      const double wy = -f.ca - f.cb;
      const double ux = wx * p - wy * 2.0;
      const double uy = wy * p + wx * 2.0;
      body[1] = p;
      zx[1] = ux * f.ca + uy * f.sa;
      zy[1] = uy * f.ca - ux * f.sa;
      bound[1] = p + short_turn;
    }
  }
  {  // RSL: w = (d − sa − sb, ca + cb), u = (p, 2), z = a · conj(w) · u.
    const double p2 = -2.0 + d2 + 2.0 * f.cab - 2.0 * d * (f.sa + f.sb);
    bound[2] = inf;
    if (p2 >= 0.0) {
      const double p = std::sqrt(p2);
      const double wx = d - f.sa - f.sb;
      const double wy = f.ca + f.cb;
      const double ax = f.ca * wx + f.sa * wy;
      const double ay = f.sa * wx - f.ca * wy;
      body[2] = p;
      zx[2] = ax * p - ay * 2.0;
      zy[2] = ay * p + ax * 2.0;
      bound[2] = p + short_turn;
    }
  }
  // CCC words exist only when the end circles are within 4r of each other,
  // which needs d < 4; body keeps c until the middle arc is needed.
  bound[4] = bound[5] = inf;
  if (d < 4.0) {
    const double c4 = (6.0 - d2 + 2.0 * f.cab + 2.0 * d * (f.sa - f.sb)) / 8.0;
    const double c5 = (6.0 - d2 + 2.0 * f.cab + 2.0 * d * (f.sb - f.sa)) / 8.0;
    if (std::fabs(c4) <= 1.0) bound[4] = kPi, body[4] = c4, zx[4] = zx[3], zy[4] = zy[3];
    if (std::fabs(c5) <= 1.0) bound[5] = kPi, body[5] = c5, zx[5] = zx[0], zy[5] = zy[0];
  }
  auto exact = [&](int i) -> Tpq {
    const double t0 = snap_angle(fast_arg2pi(zx[i], zy[i]));
    if (i < 4) return {t0, body[i], wrap_twice(kQSign[i] * t0 + qconst[i])};
    // The middle arc is 2π − acos(c); acos(c) is the angle of
    // (c, √((1 − c)(1 + c))), the product keeping precision near ±1.
    const double c = body[i];
    const double mid = snap_angle(kTwoPi - fast_arg2pi(c, std::sqrt((1.0 - c) * (1.0 + c))));
    const double t = wrap_once_down(t0 + mid / 2.0);
    return {t, mid, wrap_twice(kQSign[i] * t + qconst[i] + mid)};
  };
  int first = 0;
  for (int i = 1; i < 6; ++i)
    first = bound[i] < bound[first] ? i : first;
  Best best{kPoseWords[static_cast<std::size_t>(first)], exact(first)};
  double best_len = best.tpq[0] + best.tpq[1] + best.tpq[2];
  bound[first] = inf;
  for (int i = 0; i < 6; ++i) {
    if (!(bound[i] < best_len - 1e-12 * best_len)) continue;  // cannot be shorter
    const Tpq tpq = exact(i);
    const double len = tpq[0] + tpq[1] + tpq[2];
    if (len < best_len) {
      best_len = len;
      best = {kPoseWords[static_cast<std::size_t>(i)], tpq};
    }
  }
  return best;
}

}  // namespace

std::string_view word_name(DubinsWord word) {
  static constexpr std::array<std::string_view, 11> names = {
      "LSL", "LSR", "RSL", "RSR", "RLR", "LRL", "LS", "RS", "LR", "RL", "S"};
  return names[static_cast<std::size_t>(word)];
}

int segment_count(DubinsWord word) {
  switch (word) {
    case DubinsWord::S:
      return 1;
    case DubinsWord::LS:
    case DubinsWord::RS:
    case DubinsWord::LR:
    case DubinsWord::RL:
      return 2;
    default:
      return 3;
  }
}

Segment segment_type(DubinsWord word, int i) {
  return kSegments[static_cast<std::size_t>(word)][static_cast<std::size_t>(i)];
}

DubinsPath::DubinsPath(Pose start, double radius, DubinsWord word, std::array<Length, 3> lengths)
    : start_(start), radius_(radius), word_(word), lengths_(lengths) {
  require_finite(start, "start");
  if (word != DubinsWord::S) require_radius(radius, "turn_radius");
  for (std::size_t i = 0; i < 3; ++i) {
    if (!std::isfinite(lengths[i]) || lengths[i] < 0.0) {
      throw Error(Errc::invalid_argument, "segment_lengths", "must be finite and >= 0");
    }
    if (static_cast<int>(i) >= segment_count(word) && lengths[i] != 0.0) {
      throw Error(Errc::invalid_argument, "segment_lengths", "the word has fewer segments");
    }
  }
}

namespace {

Pose advance(const Pose& p, Segment s, double r, Length len) {
  switch (s) {
    case Segment::straight:
      return {p.x + len * std::cos(p.heading), p.y + len * std::sin(p.heading), p.heading};
    case Segment::left: {
      const double h = p.heading + len / r;
      return {p.x + r * (std::sin(h) - std::sin(p.heading)),
              p.y + r * (std::cos(p.heading) - std::cos(h)), mod2pi(h)};
    }
    case Segment::right: {
      const double h = p.heading - len / r;
      return {p.x + r * (std::sin(p.heading) - std::sin(h)),
              p.y + r * (std::cos(h) - std::cos(p.heading)), mod2pi(h)};
    }
  }
  return p;
}

}  // namespace

Pose DubinsPath::pose_at(Length t) const {
  if (!(t >= 0.0 && t <= length())) {
    throw Error(Errc::out_of_range, "t", "must lie in [0, length]");
  }
  Pose p = start_;
  for (int i = 0; i < 3 && t > 0.0; ++i) {
    const Length len = std::min(t, lengths_[static_cast<std::size_t>(i)]);
    p = advance(p, segment_type(word_, i), radius_, len);
    t -= len;
  }
  return p;
}

Pose DubinsPath::end() const {
  return pose_at(length());
}

void DubinsPath::sample(Length step, const std::function<bool(const Pose&, Length)>& visit) const {
  if (!std::isfinite(step) || step <= 0.0) {
    throw Error(Errc::invalid_argument, "step", "must be finite and > 0");
  }
  const Length total = length();
  // Counting steps (instead of adding step repeatedly) keeps samples exact.
  for (std::size_t k = 0;; ++k) {
    const Length t = static_cast<double>(k) * step;
    if (t >= total) break;
    if (!visit(pose_at(t), t)) return;
  }
  visit(end(), total);
}

std::vector<Pose> DubinsPath::sample(Length step) const {
  std::vector<Pose> out;
  sample(step, [&out](const Pose& p, Length) {
    out.push_back(p);
    return true;
  });
  return out;
}

DubinsPath dubins_shortest(const Pose& from, const Pose& to, double radius) {
  check_inputs(from, to, radius);
  const Best b = fast_shortest(vector_frame(from, to, radius));
  return make_path(from, radius, b.word, b.tpq);
}

Length dubins_distance(const Pose& from, const Pose& to, double radius) {
  check_inputs(from, to, radius);
  const Best b = fast_shortest(vector_frame(from, to, radius));
  // Summed as DubinsPath::length() sums, so both give the same double.
  return b.tpq[0] * radius + b.tpq[1] * radius + b.tpq[2] * radius;
}

DubinsPath dubins_shortest_all_words(const Pose& from, const Pose& to, double radius) {
  check_inputs(from, to, radius);
  const AngleFrame f = angle_frame(from, to, radius);
  double best_len = std::numeric_limits<double>::infinity();
  DubinsWord best_word = DubinsWord::LSL;
  Tpq best{0.0, 0.0, 0.0};
  for (DubinsWord w : kPoseWords) {
    if (const auto tpq = word_by_angles(f, w)) {
      const double len = (*tpq)[0] + (*tpq)[1] + (*tpq)[2];
      if (len < best_len) {
        best_len = len;
        best_word = w;
        best = *tpq;
      }
    }
  }
  // Some CSC word always exists (LSL and RSR need no separation), so best is set.
  return make_path(from, radius, best_word, best);
}

std::optional<DubinsPath> dubins_word_path_if(const Pose& from, const Pose& to, double radius,
                                              DubinsWord word) {
  check_inputs(from, to, radius);
  if (segment_count(word) != 3) {
    throw Error(Errc::invalid_argument, "word", "not a pose-to-pose word");
  }
  const auto tpq = word_by_angles(angle_frame(from, to, radius), word);
  if (!tpq) return std::nullopt;
  return make_path(from, radius, word, *tpq);
}

DubinsPath dubins_word_path(const Pose& from, const Pose& to, double radius, DubinsWord word) {
  auto p = dubins_word_path_if(from, to, radius, word);
  if (!p) {
    throw Error(Errc::no_path, "word",
                "no " + std::string(word_name(word)) + " path between these poses");
  }
  return *p;
}

DubinsPath dubins_to_point(const Pose& from, Point to, double radius) {
  require_radius(radius, "turn_radius");
  require_finite(from, "from");
  require_finite(to, "to");
  const double r = radius;
  // A target within rounding of the start is the start: flying a full loop
  // to reach it would be an artefact of the last bits of the coordinates.
  if (distance(from.point(), to) <= 1e-12 * (r + std::fabs(from.x) + std::fabs(from.y))) {
    return DubinsPathAccess::make(from, r, DubinsWord::LS, {0.0, 0.0, 0.0});
  }
  // The table-driven sincos and arctangent of the fast pose-to-pose method:
  // this runs for every leg of every served route.
  double sh, ch;
  fast_sincos(from.heading, sh, ch);
  // Centres of the left and right turning circles at the start.
  const Point cl{from.x - r * sh, from.y + r * ch};
  const Point cr{from.x + r * sh, from.y - r * ch};
  double best_len = std::numeric_limits<double>::infinity();
  DubinsWord best_word = DubinsWord::LS;
  std::array<Length, 3> best_seg{0.0, 0.0, 0.0};
  auto offer = [&](DubinsWord w, double a, double b) {
    if (a + b < best_len) {
      best_len = a + b;
      best_word = w;
      best_seg = {a, b, 0.0};
    }
  };
  const double ang_start_l = from.heading - kPi / 2.0;  // position angle on the left circle
  const double ang_start_r = from.heading + kPi / 2.0;  // position angle on the right circle
  // CS: arc until the heading points at the target, then straight. The line
  // leaves the circle at the tangent point, so it exists iff the target is
  // on or outside the circle.
  for (const bool left : {true, false}) {
    const Point c = left ? cl : cr;
    const double wx = to.x - c.x;
    const double wy = to.y - c.y;
    const double rho2 = wx * wx + wy * wy;
    if (rho2 < r * r) continue;
    const double ell = std::sqrt(rho2 - r * r);
    const double w_ang = fast_arg2pi(wx, wy);
    const double tang = fast_arg2pi(r, ell);
    if (left) {
      offer(DubinsWord::LS, r * mod2pi(w_ang - tang - ang_start_l), ell);
    } else {
      offer(DubinsWord::RS, r * mod2pi(ang_start_r - (w_ang + tang)), ell);
    }
  }
  // CC: arc on the first circle, then the opposite turn on a circle tangent
  // to it (centre 2r away) that passes through the target. Needed when the
  // target is inside a turning circle, and offered whenever it exists.
  for (const bool left : {true, false}) {
    const Point c1 = left ? cl : cr;
    const double dx = to.x - c1.x;
    const double dy = to.y - c1.y;
    const double dd = std::sqrt(dx * dx + dy * dy);
    // Circle (c1, 2r) meets circle (to, r) iff r ≤ dd ≤ 3r.
    if (dd < r || dd > 3.0 * r || dd == 0.0) continue;
    const double along = (4.0 * r * r - r * r + dd * dd) / (2.0 * dd);  // from c1 towards `to`
    const double h = std::sqrt(std::max(0.0, 4.0 * r * r - along * along));
    const double ux = dx / dd;
    const double uy = dy / dd;
    for (const double sgn : {1.0, -1.0}) {
      const Point c2{c1.x + along * ux - sgn * h * uy, c1.y + along * uy + sgn * h * ux};
      const double g_switch = fast_arg2pi(c2.x - c1.x, c2.y - c1.y);
      const double g_target = fast_arg2pi(to.x - c2.x, to.y - c2.y);
      if (left) {
        const double a1 = mod2pi(g_switch - ang_start_l);
        const double a2 = mod2pi(g_switch + kPi - g_target);
        offer(DubinsWord::LR, r * a1, r * a2);
      } else {
        const double a1 = mod2pi(ang_start_r - g_switch);
        const double a2 = mod2pi(g_target - (g_switch + kPi));
        offer(DubinsWord::RL, r * a1, r * a2);
      }
    }
  }
  return DubinsPathAccess::make(from, r, best_word, best_seg);
}

}  // namespace uavroute
