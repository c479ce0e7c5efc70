// Dubins paths: shortest paths of bounded curvature in the plane.
//
// A path is a plain value: a start pose, a turning radius r, a word naming its
// segments (L = left arc, S = straight, R = right arc) and up to three segment
// lengths in metres. Pose-to-pose paths use the six words LSL, LSR, RSL, RSR,
// RLR, LRL (Dubins, 1957). Pose-to-point paths with a free arrival heading use
// LS, RS, LR and RL (Bui, Souères, Boissonnat, Laumond, 1994): the shortest is
// CS when it exists, and otherwise, when the point lies inside a turning
// circle, CC with a second arc longer than π. Every radius is the caller's:
// nothing assumes one radius for a fleet.
//
// Errors (all uavroute::Error): bad_radius (r not finite or ≤ 0), non_finite
// (NaN or infinite pose), no_path (a word with no path for these poses),
// out_of_range (a distance outside [0, length]).
//
// Usage:
//   DubinsPath p = dubins_shortest({0, 0, 0}, {10, 5, kPi / 2}, 2.0);
//   Length l = p.length();               // metres
//   Pose mid = p.pose_at(l / 2);         // the pose half way
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace uavroute {

enum class Segment : std::uint8_t { left, straight, right };

enum class DubinsWord : std::uint8_t { LSL, LSR, RSL, RSR, RLR, LRL, LS, RS, LR, RL, S };

/// The six pose-to-pose words, in a fixed order.
inline constexpr std::array<DubinsWord, 6> kPoseWords = {DubinsWord::LSL, DubinsWord::LSR,
                                                         DubinsWord::RSL, DubinsWord::RSR,
                                                         DubinsWord::RLR, DubinsWord::LRL};

std::string_view word_name(DubinsWord word);
/// The number of segments the word has (1, 2 or 3).
int segment_count(DubinsWord word);
Segment segment_type(DubinsWord word, int i);

class DubinsPath {
 public:
  /// A path from `start` with turning radius r > 0 whose i-th segment is
  /// `lengths[i]` metres long (unused segments must be 0).
  DubinsPath(Pose start, double radius, DubinsWord word, std::array<Length, 3> lengths);

  const Pose& start() const { return start_; }
  double radius() const { return radius_; }
  DubinsWord word() const { return word_; }
  Length segment_length(int i) const { return lengths_[static_cast<std::size_t>(i)]; }
  Length length() const { return lengths_[0] + lengths_[1] + lengths_[2]; }

  /// The pose after flying t metres; out_of_range unless 0 ≤ t ≤ length().
  Pose pose_at(Length t) const;
  Pose end() const;

  /// Calls `visit(pose, t)` at t = 0, step, 2·step, … and at the end; stops
  /// early when visit returns false. bad step (≤ 0 or not finite) is
  /// invalid_argument.
  void sample(Length step, const std::function<bool(const Pose&, Length)>& visit) const;
  std::vector<Pose> sample(Length step) const;

 private:
  friend struct DubinsPathAccess;
  struct Unchecked {};
  // For the solvers in dubins.cpp, whose outputs are valid by construction.
  DubinsPath(Unchecked, Pose start, double radius, DubinsWord word, std::array<Length, 3> lengths)
      : start_(start), radius_(radius), word_(word), lengths_(lengths) {}

  Pose start_;
  double radius_;
  DubinsWord word_;
  std::array<Length, 3> lengths_;
};

/// The shortest pose-to-pose path: the six words with shared trigonometry
/// and table-driven sincos/arctangent (see docs/dubins.md). Agrees with
/// dubins_shortest_all_words to 1e-9.
DubinsPath dubins_shortest(const Pose& from, const Pose& to, double radius);

/// The length of dubins_shortest(from, to, radius), without building the path.
Length dubins_distance(const Pose& from, const Pose& to, double radius);

/// The straightforward shortest path: evaluate all six words, keep the least.
/// The baseline the fast method is measured and checked against.
DubinsPath dubins_shortest_all_words(const Pose& from, const Pose& to, double radius);

/// The path of one pose-to-pose word, or nullopt when the word has none.
std::optional<DubinsPath> dubins_word_path_if(const Pose& from, const Pose& to, double radius,
                                              DubinsWord word);
/// As above, but no_path when the word has none.
DubinsPath dubins_word_path(const Pose& from, const Pose& to, double radius, DubinsWord word);

/// The shortest path from a pose to a point with a free arrival heading
/// (algorithm S of the routing chapter, completed with CC paths for points
/// inside a turning circle). Its end() heading is the arrival heading. A
/// target within 1e-12 × (r + |x| + |y|) of the start counts as the start
/// (length 0): closer than rounding, a loop to it would be an artefact.
DubinsPath dubins_to_point(const Pose& from, Point to, double radius);

}  // namespace uavroute
