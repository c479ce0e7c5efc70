#include "core/leg_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/dubins_baseline.hpp"
#include "core/dubins_to_point.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {

bool pose_word(DubinsWord w) {
  return std::find(kPoseWords.begin(), kPoseWords.end(), w) != kPoseWords.end();
}

// Interior pieces of a segment of length `len` at spacing `s`.
std::size_t pieces(Length len, Length s) {
  if (!std::isfinite(s)) return 1;
  const double n = std::ceil(len / s);
  // Beyond this count the cap applies anyway; keep the arithmetic finite.
  return n < 1.0 ? 1 : (n > 1e15 ? static_cast<std::size_t>(1e15) : static_cast<std::size_t>(n));
}

std::size_t interior_needed(const std::vector<std::vector<SegmentGeometry>>& segs, Length arc,
                            Length straight) {
  std::size_t total = 0;
  for (const auto& path : segs) {
    for (const SegmentGeometry& s : path) {
      total += pieces(s.length, s.kind == Segment::straight ? straight : arc) - 1;
      if (total > (std::size_t{1} << 60)) return total;
    }
  }
  return total;
}

}  // namespace

std::vector<SegmentGeometry> path_segments(const DubinsPath& path) {
  std::vector<SegmentGeometry> out;
  Pose at = path.start();
  const double r = path.radius();
  Length done = 0.0;
  for (int i = 0; i < segment_count(path.word()); ++i) {
    const Length len = path.segment_length(i);
    if (len <= 0.0) continue;
    SegmentGeometry s;
    s.kind = segment_type(path.word(), i);
    s.start = at;
    s.length = len;
    const double sh = std::sin(at.heading), ch = std::cos(at.heading);
    if (s.kind == Segment::left) {
      s.radius = r;
      s.centre = {at.x - r * sh, at.y + r * ch};
    } else if (s.kind == Segment::right) {
      s.radius = r;
      s.centre = {at.x + r * sh, at.y - r * ch};
    } else {
      s.centre = at.point();
    }
    done += len;
    // The end as the path itself computes it, so joins agree with pose_at.
    s.end = path.pose_at(std::min(done, path.length()));
    at = s.end;
    out.push_back(s);
  }
  return out;
}

Point segment_point(const SegmentGeometry& s, Length t) {
  const double h = s.start.heading;
  switch (s.kind) {
    case Segment::straight:
      return {s.start.x + t * std::cos(h), s.start.y + t * std::sin(h)};
    case Segment::left: {
      const double phi = h + t / s.radius;
      return {s.centre.x + s.radius * std::sin(phi), s.centre.y - s.radius * std::cos(phi)};
    }
    case Segment::right: {
      const double phi = h - t / s.radius;
      return {s.centre.x - s.radius * std::sin(phi), s.centre.y + s.radius * std::cos(phi)};
    }
  }
  return s.start.point();
}

DubinsPath leg_path(const Pose& from, double radius, const FlownLeg& leg) {
  if (radius <= 0.0 || leg.word == DubinsWord::S) {
    const Length len = distance(from.point(), leg.to);
    // A zero-length straight keeps the heading it had (core's rule).
    const Angle h = len > 0.0 ? std::atan2(leg.to.y - from.y, leg.to.x - from.x) : from.heading;
    return DubinsPath({from.x, from.y, h}, radius, DubinsWord::S, {len, 0.0, 0.0});
  }
  if (pose_word(leg.word)) {
    return dubins_word_path(from, {leg.to.x, leg.to.y, leg.arrival_heading}, radius, leg.word);
  }
  return dubins_to_point(from, leg.to, radius);
}

std::vector<DubinsPath> route_paths(const Pose& start, double radius,
                                    std::span<const FlownLeg> legs) {
  std::vector<DubinsPath> out;
  out.reserve(legs.size());
  Pose at = start;
  for (const FlownLeg& leg : legs) {
    out.push_back(leg_path(at, radius, leg));
    // Every leg ends exactly on its target (snap to target, as flown).
    at = {leg.to.x, leg.to.y, leg.arrival_heading};
  }
  return out;
}

Polyline sample_paths(std::span<const DubinsPath> paths, const SampleSpacing& spacing,
                      std::span<const Point> targets) {
  if (!targets.empty() && targets.size() != paths.size()) {
    throw Error(Errc::invalid_argument, "targets", "one target a path");
  }
  if (!(std::isfinite(spacing.arc) && spacing.arc > 0.0)) {
    throw Error(Errc::invalid_argument, "spacing", "must be a finite number of metres > 0");
  }
  if (!(spacing.straight > 0.0)) {
    throw Error(Errc::invalid_argument, "spacing", "the straight spacing must be > 0");
  }
  std::vector<std::vector<SegmentGeometry>> segs;
  segs.reserve(paths.size());
  for (const DubinsPath& p : paths)
    segs.push_back(path_segments(p));
  Polyline line;
  line.arc_spacing = spacing.arc;
  line.straight_spacing = spacing.straight;
  // Widen both spacings by one factor until the interior points fit.
  for (int round = 0; round < 64; ++round) {
    const std::size_t need = interior_needed(segs, line.arc_spacing, line.straight_spacing);
    if (need <= spacing.max_interior) break;
    const double f = 1.01 * static_cast<double>(need) /
                     static_cast<double>(std::max<std::size_t>(spacing.max_interior, 1));
    line.arc_spacing *= f;
    line.straight_spacing *= f;
    line.capped = true;
    if (spacing.max_interior == 0) {
      line.arc_spacing = line.straight_spacing = std::numeric_limits<double>::infinity();
    }
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Point first = paths[i].start().point();
    if (line.points.empty() || !(line.points.back() == first)) line.points.push_back(first);
    for (const SegmentGeometry& s : segs[i]) {
      const std::size_t n =
          pieces(s.length, s.kind == Segment::straight ? line.straight_spacing : line.arc_spacing);
      for (std::size_t k = 1; k < n; ++k)
        line.points.push_back(segment_point(s, s.length * static_cast<double>(k) / n));
      line.points.push_back(s.end.point());
    }
    if (!targets.empty()) line.points.back() = targets[i];
  }
  return line;
}

Polyline route_polyline(const Pose& start, double radius, std::span<const FlownLeg> legs,
                        const SampleSpacing& spacing) {
  const std::vector<DubinsPath> paths = route_paths(start, radius, legs);
  std::vector<Point> targets;
  targets.reserve(legs.size());
  for (const FlownLeg& l : legs)
    targets.push_back(l.to);
  return sample_paths(paths, spacing, targets);
}

}  // namespace uavroute
