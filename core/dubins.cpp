#include "core/dubins.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {

constexpr std::array<std::array<Segment, 3>, 11> kSegments = {{
    {Segment::left, Segment::straight, Segment::left},     // LSL
    {Segment::left, Segment::straight, Segment::right},    // LSR
    {Segment::right, Segment::straight, Segment::left},    // RSL
    {Segment::right, Segment::straight, Segment::right},   // RSR
    {Segment::right, Segment::left, Segment::right},       // RLR
    {Segment::left, Segment::right, Segment::left},        // LRL
    {Segment::left, Segment::straight, Segment::straight},  // LS
    {Segment::right, Segment::straight, Segment::straight},  // RS
    {Segment::left, Segment::right, Segment::straight},     // LR
    {Segment::right, Segment::left, Segment::straight},     // RL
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
      const double phi = std::atan2(f.cb - f.ca, d + f.sa - f.sb);
      return Tpq{mod2pi(phi - f.alpha), std::sqrt(p2), mod2pi(f.beta - phi)};
    }
    case DubinsWord::RSR: {
      const double p2 = 2.0 + d2 - 2.0 * f.cab + 2.0 * d * (f.sb - f.sa);
      if (p2 < 0.0) return std::nullopt;
      const double phi = std::atan2(f.ca - f.cb, d - f.sa + f.sb);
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
  ::sincos(from.heading, &s0, &c0);
  ::sincos(to.heading, &s1, &c1);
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

// The same angle to within kApproxArgError, from a polynomial (Abramowitz &
// Stegun 4.4.49) after folding into the first octant: a few multiplications
// instead of a library call, and no data-dependent branch. Used only to
// bound words, never as a result.
inline constexpr double kApproxArgError = 2e-5;
inline double approx_arg2pi(double x, double y) {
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
  const double s = a * a;
  double r = a * (0.9998660 + s * (-0.3302995 + s * (0.1801410 + s * (-0.0851330 + s * 0.0208351))));
  const double steep = static_cast<double>(static_cast<int>(steep_mask & 1));
  r = steep * (kPi / 2.0) + (1.0 - 2.0 * steep) * r;
  const double west = negative_flag(x);
  r = west * kPi + (1.0 - 2.0 * west) * r;
  const double south = negative_flag(y);
  r = south * kTwoPi + (1.0 - 2.0 * south) * r;
  return r;
}

// A lower bound on mod2pi(θ) given an estimate within `err`: an estimate
// near the wrap point may stand for an arc of almost nothing.
inline double arc_lower_bound(double estimate, double err) {
  const double clear = (1.0 - negative_flag(estimate - err)) *
                       (1.0 - negative_flag((kTwoPi - err) - estimate));
  return clear * (estimate - err);
}

// mod2pi for arguments known to lie in [-4π, 6π), without division.
inline double wrap_small(double a) {
  a += kTwoPi * negative_flag(a);
  a += kTwoPi * negative_flag(a);
  a -= kTwoPi * (1.0 - negative_flag(a - kTwoPi));
  a -= kTwoPi * (1.0 - negative_flag(a - kTwoPi));
  return a;
}

// 1.0 when the angle of z exceeds the angle of w by more than rounding, both
// taken in [0, 2π); 0.0 otherwise (so ties count as "not more", which keeps
// the bounds below lower bounds).
inline double angle_exceeds(double zx, double zy, double wx, double wy) {
  // Half planes: 0 for angles in [0, π), 1 for [π, 2π).
  const double hz = negative_flag(zy) * (1.0 - negative_flag(-zy) * (1.0 - negative_flag(zx)));
  const double hw = negative_flag(wy) * (1.0 - negative_flag(-wy) * (1.0 - negative_flag(wx)));
  const double cross = wx * zy - wy * zx;  // > 0 when z is counter-clockwise of w
  const double tol = 1e-12 * (std::fabs(zx) + std::fabs(zy)) * (std::fabs(wx) + std::fabs(wy));
  const double same_half_more = (1.0 - negative_flag(cross - tol)) * (cross > tol ? 1.0 : 0.0);
  return hz * (1.0 - hw) + (1.0 - std::fabs(hz - hw)) * same_half_more;
}

struct Best {
  DubinsWord word;
  Tpq tpq;
};

// The fast method. The six words are those of the baseline, with every angle
// difference of the closed forms done as a complex product; in kPoseWords
// order (LSL, LSR, RSL, RSR, RLR, LRL), z is the complex number whose angle
// is the first arc t (shifted by half the middle arc for CCC words) and, with
// δ = th1 − th0,
//   LSL q = δ − t, LSR q = t − δ, RSL q = t + δ, RSR q = −δ − t,
//   RLR q = −δ − t + mid, LRL q = δ − t + mid   (all mod 2π).
// Each word first gets a cheap lower bound on its length:
//   - LSL and RSR exactly, without any arctangent: their arcs sum to δ (or
//     2π − δ) plus a full turn exactly when t passes δ, which a cross product
//     decides;
//   - mixed and CCC words from the polynomial angle, its error subtracted.
// Only the least bound's word, and any word whose bound undercuts the best
// exact length found, are evaluated exactly (library atan2, acos). Feasibility
// is folded into the bounds as a huge penalty instead of a branch: on random
// poses it is a coin flip, and mispredicted branches dominated earlier
// versions of this function.
Best fast_shortest(const VectorFrame& f) {
  constexpr double kQSign[6] = {-1.0, 1.0, 1.0, -1.0, -1.0, -1.0};
  constexpr double kNever = 1e300;
  const double delta = f.turn;
  const double qconst[6] = {delta, -delta, delta, -delta, -delta, delta};
  const double e = kApproxArgError;
  const double d = f.d;
  const double d2 = d * d;
  double zx[6], zy[6], body[6], bound[6];
  // (cos δ, sin δ) = b · conj(a), with no trigonometry.
  const double dx = f.cb * f.ca + f.sb * f.sa;
  const double dy = f.sb * f.ca - f.cb * f.sa;

  {
    const double vx = d + f.sa - f.sb;  // LSL: v = (d + sa − sb, cb − ca), z = v · conj(a)
    const double vy = f.cb - f.ca;
    body[0] = std::sqrt(vx * vx + vy * vy);
    zx[0] = vx * f.ca + vy * f.sa;
    zy[0] = vy * f.ca - vx * f.sa;
    bound[0] = body[0] + delta + kTwoPi * angle_exceeds(zx[0], zy[0], dx, dy);
  }
  {
    const double vx = d - f.sa + f.sb;  // RSR: v = (d − sa + sb, ca − cb), z = a · conj(v)
    const double vy = f.ca - f.cb;
    body[3] = std::sqrt(vx * vx + vy * vy);
    zx[3] = f.ca * vx + f.sa * vy;
    zy[3] = f.sa * vx - f.ca * vy;
    const double right_turn = wrap_small(-delta);
    bound[3] = body[3] + right_turn + kTwoPi * angle_exceeds(zx[3], zy[3], dx, -dy);
  }
  {
    // LSR: w = (d + sa + sb, −ca − cb), u = (p, −2), z = w · conj(u) · conj(a).
    const double p2 = -2.0 + d2 + 2.0 * f.cab + 2.0 * d * (f.sa + f.sb);
    const double no = negative_flag(p2);  // the circles are closer than 2r
    const double p = std::sqrt(p2 * (1.0 - no));
    const double wx = d + f.sa + f.sb;
    const double wy = -f.ca - f.cb;
    const double ux = wx * p - wy * 2.0;
    const double uy = wy * p + wx * 2.0;
    body[1] = p;
    zx[1] = ux * f.ca + uy * f.sa;
    zy[1] = uy * f.ca - ux * f.sa;
    const double t = approx_arg2pi(zx[1], zy[1]);
    bound[1] = p + arc_lower_bound(t, e) + arc_lower_bound(wrap_small(t - delta), e) + kNever * no;
  }
  {
    // RSL: w = (d − sa − sb, ca + cb), u = (p, 2), z = a · conj(w) · u.
    const double p2 = -2.0 + d2 + 2.0 * f.cab - 2.0 * d * (f.sa + f.sb);
    const double no = negative_flag(p2);
    const double p = std::sqrt(p2 * (1.0 - no));
    const double wx = d - f.sa - f.sb;
    const double wy = f.ca + f.cb;
    const double ax = f.ca * wx + f.sa * wy;
    const double ay = f.sa * wx - f.ca * wy;
    body[2] = p;
    zx[2] = ax * p - ay * 2.0;
    zy[2] = ay * p + ax * 2.0;
    const double t = approx_arg2pi(zx[2], zy[2]);
    bound[2] = p + arc_lower_bound(t, e) + arc_lower_bound(wrap_small(t + delta), e) + kNever * no;
  }
  bound[4] = bound[5] = kNever;
  // CCC words exist only when the end circles are within 4r of each other,
  // which needs d < 4; far apart they are skipped without any arithmetic.
  // The middle arc is 2π − acos(c), and acos(c) is the angle of (c, √(1 − c²)).
  if (d < 4.0) {
    zx[4] = zx[3];  // RLR's first arc starts from RSR's line of centres
    zy[4] = zy[3];
    zx[5] = zx[0];  // LRL's from LSL's
    zy[5] = zy[0];
    // body keeps c until the exact middle arc is needed.
    body[4] = (6.0 - d2 + 2.0 * f.cab + 2.0 * d * (f.sa - f.sb)) / 8.0;
    body[5] = (6.0 - d2 + 2.0 * f.cab + 2.0 * d * (f.sb - f.sa)) / 8.0;
    for (int i = 4; i < 6; ++i) {
      const double no = negative_flag(1.0 - std::fabs(body[i]));
      const double c = body[i] * (1.0 - no);
      const double mid = kTwoPi - approx_arg2pi(c, std::sqrt((1.0 - c) * (1.0 + c)));
      const double t = wrap_small(approx_arg2pi(zx[i], zy[i]) + mid / 2.0);
      const double q = wrap_small(kQSign[i] * t + qconst[i] + mid);
      // mid is off by e at most, t by 1.5 e, q by 2.5 e.
      bound[i] = std::max(kPi, mid - e) + arc_lower_bound(t, 2 * e) + arc_lower_bound(q, 3 * e) +
                 kNever * no;
    }
  }

  auto exact = [&](int i) -> Tpq {
    double mid = body[i];
    double shift = 0.0;
    double qc = qconst[i];
    if (i >= 4) {
      mid = mod2pi(kTwoPi - std::acos(body[i]));
      shift = mid / 2.0;
      qc += mid;
    }
    const double t = mod2pi(mod2pi(std::atan2(zy[i], zx[i])) + shift);
    return {t, mid, mod2pi(kQSign[i] * t + qc)};
  };
  int first = 0;
  for (int i = 1; i < 6; ++i) first = bound[i] < bound[first] ? i : first;
  Best best{kPoseWords[static_cast<std::size_t>(first)], exact(first)};
  double best_len = best.tpq[0] + best.tpq[1] + best.tpq[2];
  bound[first] = kNever;
  for (int i = 0; i < 6; ++i) {
    if (!(bound[i] < best_len)) continue;  // cannot be shorter: the usual case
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

Pose DubinsPath::end() const { return pose_at(length()); }

void DubinsPath::sample(Length step,
                        const std::function<bool(const Pose&, Length)>& visit) const {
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
  const double sh = std::sin(from.heading);
  const double ch = std::cos(from.heading);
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
    const double w_ang = std::atan2(wy, wx);
    const double tang = std::atan2(ell, r);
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
    const double dd = std::hypot(dx, dy);
    // Circle (c1, 2r) meets circle (to, r) iff r ≤ dd ≤ 3r.
    if (dd < r || dd > 3.0 * r || dd == 0.0) continue;
    const double along = (4.0 * r * r - r * r + dd * dd) / (2.0 * dd);  // from c1 towards `to`
    const double h = std::sqrt(std::max(0.0, 4.0 * r * r - along * along));
    const double ux = dx / dd;
    const double uy = dy / dd;
    for (const double sgn : {1.0, -1.0}) {
      const Point c2{c1.x + along * ux - sgn * h * uy, c1.y + along * uy + sgn * h * ux};
      const double g_switch = std::atan2(c2.y - c1.y, c2.x - c1.x);
      const double g_target = std::atan2(to.y - c2.y, to.x - c2.x);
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
