// The live plan's objective over its routes' lengths, judged as core's
// Objective judges a plan (core/search_instance.hpp), so that the repairs
// and the optimiser agree on what is better.
//
// Routes are numbered by the plan's slots (a removed UAV's slot holds an
// empty route of length 0). total: the sum of the lengths. makespan: the
// longest route time in "metres at the fastest speed" (max_v L_v · s_max /
// s_v) plus Objective::kTieBreak times the total, which breaks ties between
// plans of the same makespan. delta() is O(1): the three longest weighted
// routes are kept, so a change of one or two routes knows the longest of
// the others.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "core/search_instance.hpp"
#include "core/types.hpp"

namespace uavroute {

class PlanObjective {
 public:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  /// lengths[s] and speeds[s] of the route in slot s (speeds > 0).
  PlanObjective(ObjectiveKind kind, std::vector<Length> lengths, const std::vector<double>& speeds)
      : kind_(kind), lengths_(std::move(lengths)), weights_(speeds.size(), 1.0) {
    double fastest = 0.0;
    for (double s : speeds)
      fastest = std::max(fastest, s);
    for (std::size_t s = 0; s < speeds.size(); ++s) {
      weights_[s] = fastest / speeds[s];
      total_ += lengths_[s];
      consider(s, lengths_[s] * weights_[s]);
    }
  }

  ObjectiveKind kind() const { return kind_; }
  /// The plan's value as it is.
  double value() const {
    return kind_ == ObjectiveKind::total ? total_ : top_[0].w + Objective::kTieBreak * total_;
  }
  /// The change in value when route a becomes new_a long (and route b,
  /// unless kNone, new_b), the others staying as they are.
  double delta(std::size_t a, Length new_a, std::size_t b = kNone, Length new_b = 0.0) const {
    const double sum = (new_a - lengths_[a]) + (b == kNone ? 0.0 : new_b - lengths_[b]);
    if (kind_ == ObjectiveKind::total) return sum;
    double others = 0.0;
    for (const Top& t : top_) {
      if (t.slot != a && t.slot != b) {
        others = t.w;
        break;
      }
    }
    double after = std::max(others, new_a * weights_[a]);
    if (b != kNone) after = std::max(after, new_b * weights_[b]);
    return (after - top_[0].w) + Objective::kTieBreak * sum;
  }

 private:
  struct Top {
    std::size_t slot = kNone;
    double w = 0.0;
  };
  void consider(std::size_t slot, double w) {
    for (std::size_t i = 0; i < top_.size(); ++i) {
      if (top_[i].slot == kNone || w > top_[i].w) {
        for (std::size_t j = top_.size() - 1; j > i; --j)
          top_[j] = top_[j - 1];
        top_[i] = {slot, w};
        return;
      }
    }
  }
  ObjectiveKind kind_;
  std::vector<Length> lengths_;
  std::vector<double> weights_;
  std::array<Top, 3> top_{};
  double total_ = 0.0;
};

}  // namespace uavroute
