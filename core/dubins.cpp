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

// The rounding tolerance of the closed forms, in turning radii. Offsets
// between turning circles below it are rounding (of the inputs, whose
// coordinates carry ~1e-16 relative error, or of a heading turned by a few
// units in the last place), not geometry, and within it the shorter reading
// wins: circles that coincide are one circle (the first arc is 0), and
// circles whose inner tangent came out with p² a hair below 0 touch (p = 0).
// The Dubins distance jumps by a full turn at such configurations; a loop
// made of rounding would be an artefact. Both methods use the same rule.
inline double coincidence_tolerance(const Pose& from, double inv_r) {
  return 1e-13 * (1.0 + (std::fabs(from.x) + std::fabs(from.y)) * inv_r);
}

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
  double tol;  // coincidence_tolerance
};

AngleFrame angle_frame(const Pose& from, const Pose& to, double r) {
  const double dx = to.x - from.x;
  const double dy = to.y - from.y;
  const double dist = std::sqrt(dx * dx + dy * dy);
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
  f.tol = coincidence_tolerance(from, 1.0 / r);
  return f;
}

std::optional<Tpq> word_by_angles(const AngleFrame& f, DubinsWord w) {
  const double d = f.d;
  const double d2 = d * d;
  switch (w) {
    case DubinsWord::LSL: {
      // p² = |v|² ≥ 0: a negative value is rounding.
      const double p2 = std::max(0.0, 2.0 + d2 - 2.0 * f.cab + 2.0 * d * (f.sa - f.sb));
      // Coincident circles are a pure arc: take t = 0.
      const double vx = d + f.sa - f.sb;
      const double vy = f.cb - f.ca;
      const bool one_circle = vx * vx + vy * vy <= f.tol * f.tol;
      const double phi = one_circle ? f.alpha : std::atan2(vy, vx);
      return Tpq{mod2pi(phi - f.alpha), std::sqrt(p2), mod2pi(f.beta - phi)};
    }
    case DubinsWord::RSR: {
      const double p2 = std::max(0.0, 2.0 + d2 - 2.0 * f.cab + 2.0 * d * (f.sb - f.sa));
      const double vx = d - f.sa + f.sb;
      const double vy = f.ca - f.cb;
      const bool one_circle = vx * vx + vy * vy <= f.tol * f.tol;
      const double phi = one_circle ? f.alpha : std::atan2(vy, vx);
      return Tpq{mod2pi(f.alpha - phi), std::sqrt(p2), mod2pi(phi - f.beta)};
    }
    case DubinsWord::LSR: {
      // Circles overlapping by less than the tolerance touch: p = 0.
      const double p2 = -2.0 + d2 + 2.0 * f.cab + 2.0 * d * (f.sa + f.sb);
      if (p2 < -4.0 * f.tol) return std::nullopt;
      const double p = std::sqrt(std::max(0.0, p2));
      const double phi = std::atan2(-f.ca - f.cb, d + f.sa + f.sb) - std::atan2(-2.0, p);
      return Tpq{mod2pi(phi - f.alpha), p, mod2pi(phi - f.beta)};
    }
    case DubinsWord::RSL: {
      const double p2 = -2.0 + d2 + 2.0 * f.cab - 2.0 * d * (f.sa + f.sb);
      if (p2 < -4.0 * f.tol) return std::nullopt;
      const double p = std::sqrt(std::max(0.0, p2));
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
  // Round x / step to the nearest integer by adding 1.5 · 2^52: the sum's
  // last mantissa bits are then that integer (plus 2^51, a multiple of 256).
  // std::nearbyint would be a library call on baseline x86-64.
  constexpr double kRound = 6755399441055744.0;  // 1.5 · 2^52
  const double shifted = x * (1.0 / kStep) + kRound;
  const double kf = shifted - kRound;
  const double u = (x - kf * kStepHi) - kf * kStepLo;
  // The angle k·π/128 mod 2π.
  const auto k = static_cast<std::size_t>(std::bit_cast<std::uint64_t>(shifted) & 255);
  // Table lookups, not a switch on the quadrant: the quadrant is a coin flip.
  const double sk = kTrig.sin_steps[k];
  const double ck = kTrig.sin_steps[(k + 64) & 255];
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
  const double series =
      u * ((1.0 - u2 * (1.0 / 3)) + u4 * ((1.0 / 5 - u2 * (1.0 / 7)) + u4 * (1.0 / 9)));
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
// The fast method needs no chord frame. Every quantity of the closed forms
// is a vector between turning-circle centres, in radii and in world
// coordinates, and every arc of a word is the angle of a complex product
// with the start heading h0 = (cos th0, sin th0). With D = (to − from) / r
// and the left normal n(h) = (−sin, cos) of a heading:
//   LSL  v = D + n(h1) − n(h0)   p = |v|           t = arg(v · conj h0)
//   RSR  v = D − n(h1) + n(h0)   p = |v|           t = arg(h0 · conj v)
//   LSR  w = D − n(h1) − n(h0)   p = √(|w|² − 4)   t = arg(w · (p + 2i) · conj h0)
//   RSL  w = D + n(h1) + n(h0)   p = √(|w|² − 4)   t = arg(h0 · conj w · (p + 2i))
//   RLR on RSR's v and LRL on LSL's v, when |v| ≤ 4: c = 1 − |v|² / 8, the
//   middle arc is mid = 2π − acos c, and t = arg(z) + mid / 2 with z RSR's
//   (LSL's) product;
// and with δ = th1 − th0 in [0, 2π), the last arc follows from t:
//   LSL q = δ − t, LSR q = t − δ, RSL q = t + δ, RSR q = −δ − t,
//   RLR q = −δ − t + mid, LRL q = δ − t + mid   (all mod 2π).
//
// How the words are decided, cheapest first:
//   - LSL's arcs sum to δ, or to δ + 2π exactly when t passes δ: a cross
//     product decides, so LSL's length needs no arctangent; RSR likewise
//     with 2π − δ. The shorter of the two is the first best;
//   - a mixed word turns at least the net heading change the short way,
//     t + q ≥ min(δ, 2π − δ) (as q ≡ t ∓ δ), so it is evaluated (one
//     arctangent) only when p plus that undercuts the best;
//   - a CCC word's middle arc is 2π − acos(1 − s²/8) for end circles s
//     apart, and its other arcs add up to the net turn plus that arc, mod
//     2π: a bound with no arctangent (ccc_bound), and two arctangents only
//     when it undercuts the best;
//   - the winner's arcs are computed at the end (one arctangent if it is
//     LSL or RSR).
struct Best {
  DubinsWord word;
  Tpq tpq;
};

class FastDubins {
 public:
  FastDubins(const Pose& from, const Pose& to, double r) {
    const double inv_r = 1.0 / r;
    const double dx = (to.x - from.x) * inv_r;
    const double dy = (to.y - from.y) * inv_r;
    double s1, c1;
    fast_sincos(from.heading, s0_, c0_);
    fast_sincos(to.heading, s1, c1);
    delta_ = mod2pi(to.heading - from.heading);
    right_turn_ = wrap_once_up(-delta_);
    // (cos δ, sin δ) = h1 · conj(h0).
    ex_ = c1 * c0_ + s1 * s0_;
    ey_ = s1 * c0_ - c1 * s0_;
    lx_ = dx - s1 + s0_;
    ly_ = dy + c1 - c0_;
    rx_ = dx + s1 - s0_;
    ry_ = dy - c1 + c0_;
    mx_[0] = dx + s1 + s0_;  // LSR's w
    my_[0] = dy - c1 - c0_;
    mx_[1] = dx - s1 - s0_;  // RSL's w
    my_[1] = dy + c1 + c0_;
    ln2_ = lx_ * lx_ + ly_ * ly_;
    rn2_ = rx_ * rx_ + ry_ * ry_;
    tol_ = coincidence_tolerance(from, inv_r);
    l_one_ = ln2_ <= tol_ * tol_;
    r_one_ = rn2_ <= tol_ * tol_;
  }

  Best shortest() const {
    const double lp = std::sqrt(ln2_);
    const double rp = std::sqrt(rn2_);
    // One circle (l_one_, r_one_) is a rare, predictable branch.
    const double lsl =
        lp + (l_one_ ? delta_ : csc_turn(lsl_zx(), lsl_zy(), ex_, ey_, delta_, delta_));
    const double rsr =
        rp + (r_one_ ? right_turn_ : csc_turn(rsr_zx(), rsr_zy(), ex_, -ey_, right_turn_, -delta_));
    DubinsWord word = rsr < lsl ? DubinsWord::RSR : DubinsWord::LSL;
    double best_len = std::min(lsl, rsr);
    Tpq best{};
    auto offer = [&](DubinsWord w, const Tpq& tpq) {
      const double len = tpq[0] + tpq[1] + tpq[2];
      if (len < best_len) {
        best_len = len;
        word = w;
        best = tpq;
      }
    };
    // A bound must undercut by more than rounding to be worth evaluating.
    constexpr double kMargin = 1.0 - 1e-12;
    const double short_turn = std::min(delta_, right_turn_);
    for (int k = 0; k < 2; ++k) {
      const double room = best_len * kMargin - short_turn;  // best_len ≥ short_turn
      // Circles overlapping by less than the tolerance touch (p = 0).
      const double p2 = mx_[k] * mx_[k] + my_[k] * my_[k] - 4.0;
      if (p2 >= -4.0 * tol_ && room > 0.0 && p2 < room * room) {
        offer(k == 0 ? DubinsWord::LSR : DubinsWord::RSL, mixed(k, std::sqrt(std::max(0.0, p2))));
      }
    }
    // CCC words exist only when the end circles are at most 4r apart.
    if (rn2_ <= 16.0 && ccc_bound(rp, right_turn_) < best_len * kMargin) {
      offer(DubinsWord::RLR, ccc(false));
    }
    if (ln2_ <= 16.0 && ccc_bound(lp, delta_) < best_len * kMargin) {
      offer(DubinsWord::LRL, ccc(true));
    }
    if (word == DubinsWord::LSL) {
      const double t = lsl_t();
      best = {t, lp, wrap_twice(delta_ - t)};
    } else if (word == DubinsWord::RSR) {
      const double t = rsr_t();
      best = {t, rp, wrap_twice(-delta_ - t)};
    }
    return {word, best};
  }

 private:
  double lsl_zx() const { return lx_ * c0_ + ly_ * s0_; }
  double lsl_zy() const { return ly_ * c0_ - lx_ * s0_; }
  double rsr_zx() const { return c0_ * rx_ + s0_ * ry_; }
  double rsr_zy() const { return s0_ * rx_ - c0_ * ry_; }
  // t + q of LSL (or RSR), whose first arc is the angle of z, for the net
  // turn `turn` in the direction w = (cos turn, sin turn): the turn, plus 2π
  // when t passes it, which the half planes of z and w and a cross product
  // decide. Where z lies within 1e-9 of the real axis or of w's direction,
  // rounding could make that test and the arcs' 1e-12 snap disagree; there
  // (a rare branch) the arcs are computed as the final path computes them,
  // with q = q_base − t (q_base is δ for LSL, −δ for RSR).
  [[gnu::noinline, gnu::cold]] static double csc_turn_by_arcs(double zx, double zy, double q_base) {
    const double t = snap_angle(fast_arg2pi(zx, zy));
    return t + wrap_twice(q_base - t);
  }
  static double csc_turn(double zx, double zy, double wx, double wy, double turn, double q_base) {
    const double cross = wx * zy - wy * zx;  // > 0: z is counter-clockwise of w
    const double zn = std::fabs(zx) + std::fabs(zy);
    // (w is a unit vector, so |cross| is |z| times the sine of the gap.)
    if (std::min(std::fabs(zy), std::fabs(cross)) <= 1e-9 * zn) [[unlikely]] {
      return csc_turn_by_arcs(zx, zy, q_base);
    }
    // Clear of the axis, z's half plane is the sign of zy; w's is the
    // turn's own, whatever the rounding of its sine.
    const bool z_lower = zy < 0.0;
    const bool w_lower = turn >= kPi;
    return turn + kTwoPi * static_cast<double>((z_lower & !w_lower) |
                                               ((z_lower == w_lower) & (cross > 0.0)));
  }

  // The first arc of LSL and RSR (0 on one circle), the shift of LRL's and RLR's.
  double lsl_t() const { return l_one_ ? 0.0 : snap_angle(fast_arg2pi(lsl_zx(), lsl_zy())); }
  double rsr_t() const { return r_one_ ? 0.0 : snap_angle(fast_arg2pi(rsr_zx(), rsr_zy())); }

  // LSR (k = 0) or RSL (k = 1) with straight length p.
  Tpq mixed(int k, double p) const {
    const double wx = mx_[k];
    const double wy = my_[k];
    double zx, zy;
    if (k == 0) {  // z = w · (p + 2i) · conj(h0)
      const double ux = wx * p - wy * 2.0;
      const double uy = wy * p + wx * 2.0;
      zx = ux * c0_ + uy * s0_;
      zy = uy * c0_ - ux * s0_;
    } else {  // z = h0 · conj(w) · (p + 2i)
      const double ax = c0_ * wx + s0_ * wy;
      const double ay = s0_ * wx - c0_ * wy;
      zx = ax * p - ay * 2.0;
      zy = ay * p + ax * 2.0;
    }
    const double t = snap_angle(fast_arg2pi(zx, zy));
    return {t, p, wrap_twice(k == 0 ? t - delta_ : t + delta_)};
  }

  // A lower bound on LRL (RLR) from the distance s ≤ 4 between its end
  // circles and the net turn δ' = δ (2π − δ). The middle arc is 2π − a with
  // a = acos(1 − s²/8) = 2 asin(y), y = s/4, and asin(y) ≤ y + (π/2 − 1) y³
  // on [0, 1] (equal at both ends; their difference falls, then rises), so
  // a ≤ â := 2y + (π − 2) y³. The other arcs add up to δ' + mid mod 2π, so
  // t + q ≥ (δ' + mid) mod 2π, and the least of mid + ((δ' + mid) mod 2π)
  // over a ∈ [0, â] is 2π − â + |δ' − â|: the expression falls as a grows.
  static double ccc_bound(double s, double turn) {
    const double y = 0.25 * s;
    const double a_hi = y * (2.0 + (kPi - 2.0) * y * y);
    return kTwoPi - a_hi + std::fabs(turn - a_hi);
  }

  // LRL on LSL's centres, or RLR on RSR's; the centres are at most 4r apart.
  Tpq ccc(bool lrl) const {
    const double c = 1.0 - (lrl ? ln2_ : rn2_) * 0.125;
    // acos(c) is the angle of (c, √((1 − c)(1 + c))), the product keeping
    // precision near ±1.
    const double mid = snap_angle(kTwoPi - fast_arg2pi(c, std::sqrt((1.0 - c) * (1.0 + c))));
    const double t = wrap_once_down((lrl ? lsl_t() : rsr_t()) + mid / 2.0);
    return {t, mid, wrap_twice((lrl ? delta_ : -delta_) - t + mid)};
  }

  double c0_, s0_;             // the start heading h0
  double delta_, right_turn_;  // δ and 2π − δ (0 for δ = 0)
  double ex_, ey_;             // (cos δ, sin δ)
  double lx_, ly_, rx_, ry_;   // LSL's and RSR's v
  double mx_[2], my_[2];       // LSR's and RSL's w
  double ln2_, rn2_;           // |v|² of LSL and RSR
  double tol_;                 // coincidence_tolerance
  bool l_one_, r_one_;         // LSL's, RSR's circles coincide
};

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
  const Best b = FastDubins(from, to, radius).shortest();
  return make_path(from, radius, b.word, b.tpq);
}

Length dubins_distance(const Pose& from, const Pose& to, double radius) {
  check_inputs(from, to, radius);
  const Best b = FastDubins(from, to, radius).shortest();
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
