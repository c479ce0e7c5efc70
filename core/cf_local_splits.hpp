// Internal to core/cf_local_certificate.cpp: the system of difference
// constraints the pairs a local step checks put on its new edges' splits,
// and its exact solution. Not a public API.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace uavroute::detail {

using Mask = std::uint32_t;                                  // a set of new edges, by bit
inline constexpr std::int64_t kFar = std::int64_t{1} << 61;  // beyond any weight or split

// The constraints on the new edges' splits α_i: lo_i ≤ α_i ≤ hi_i and
// α_i − α_j ≤ diff_ij (from a pair whose M1 path holds i and M2 path j).
// Each bound keeps what set it last: an opaque tag of the caller's (the old
// edge carrying the pair's other maximum, which a later round may free).
struct Splits {
  static constexpr std::uint32_t kNoTag = static_cast<std::uint32_t>(-1);
  std::size_t k;
  std::vector<std::int64_t> lo, hi, diff;  // diff: k × k
  std::vector<std::uint32_t> lo_tag, hi_tag;
  explicit Splits(std::size_t n)
      : k(n), lo(n, -kFar), hi(n, kFar), diff(n * n, kFar), lo_tag(n, kNoTag), hi_tag(n, kNoTag) {}
  // The weight below which a pair with these maxima and crossings bounds
  // some split further (or fails); at or above it, it does not.
  std::int64_t matters(std::int64_t a1, std::int64_t a2, Mask x1, Mask x2,
                       const std::vector<std::int64_t>& wr) const {
    std::int64_t t = a1 + a2;
    for (Mask s1 = x1; s1; s1 = static_cast<Mask>(s1 & (s1 - 1))) {
      const auto i = static_cast<std::size_t>(std::countr_zero(s1));
      t = std::max(t, hi[i] + a2);
      for (Mask s2 = x2; s2; s2 = static_cast<Mask>(s2 & (s2 - 1))) {
        const auto j = static_cast<std::size_t>(std::countr_zero(s2));
        t = std::max(t, i == j ? wr[i] : diff[i * k + j] + wr[j]);
      }
    }
    for (Mask s2 = x2; s2; s2 = static_cast<Mask>(s2 & (s2 - 1))) {
      const auto j = static_cast<std::size_t>(std::countr_zero(s2));
      t = std::max(t, wr[j] + a1 - lo[j]);
    }
    return t;
  }
  // max(a1, α_i on the M1 path) + max(a2, W_j − α_j on the M2 path) ≤ w,
  // term by term. False when a term is violated whatever the splits. A hi
  // bound set here is tagged tag2 (it moves with a2), a lo bound tag1;
  // *tagged tells whether either tag was kept.
  bool add(std::int64_t w, std::int64_t a1, std::int64_t a2, Mask x1, Mask x2,
           const std::vector<std::int64_t>& wr, std::uint32_t tag1 = kNoTag,
           std::uint32_t tag2 = kNoTag, bool* tagged = nullptr) {
    if (w < a1 + a2) return false;
    for (Mask s1 = x1; s1; s1 = static_cast<Mask>(s1 & (s1 - 1))) {
      const auto i = static_cast<std::size_t>(std::countr_zero(s1));
      if (w - a2 < hi[i]) {
        hi[i] = w - a2, hi_tag[i] = tag2;
        if (tagged) *tagged = true;
      }
      for (Mask s2 = x2; s2; s2 = static_cast<Mask>(s2 & (s2 - 1))) {
        const auto j = static_cast<std::size_t>(std::countr_zero(s2));
        if (i == j) {
          if (w < wr[i]) return false;
        } else {
          diff[i * k + j] = std::min(diff[i * k + j], w - wr[j]);
        }
      }
    }
    for (Mask s2 = x2; s2; s2 = static_cast<Mask>(s2 & (s2 - 1))) {
      const auto j = static_cast<std::size_t>(std::countr_zero(s2));
      if (a1 + wr[j] - w > lo[j]) {
        lo[j] = a1 + wr[j] - w, lo_tag[j] = tag1;
        if (tagged) *tagged = true;
      }
    }
    return true;
  }
  // A solution near `target` (Floyd–Warshall on the k splits and a zero
  // node): the largest one at or below each split's target clamped into
  // its range of solutions. False when the system has none (a negative
  // cycle; then the tags of the bounds on it go to `blamed`).
  bool solve(const std::vector<std::int64_t>& target, std::vector<std::int64_t>& alpha,
             std::vector<std::uint32_t>* blamed = nullptr) const {
    const std::size_t n = k + 1, z = k;  // d[a][b]: α_b − α_a ≤ d[a][b]
    std::vector<std::int64_t> d(n * n, kFar);
    for (std::size_t i = 0; i < n; ++i)
      d[i * n + i] = 0;
    for (std::size_t i = 0; i < k; ++i) {
      d[z * n + i] = std::min(d[z * n + i], hi[i]);   // α_i − 0 ≤ hi
      d[i * n + z] = std::min(d[i * n + z], -lo[i]);  // 0 − α_i ≤ −lo
      for (std::size_t j = 0; j < k; ++j) {
        if (i != j) d[j * n + i] = std::min(d[j * n + i], diff[i * k + j]);  // α_i − α_j
      }
    }
    if (!closure(d, n)) {
      if (blamed && !differences_contradict()) {
        // Every negative cycle passes the zero node, through a hi bound
        // and a lo bound of splits on it (d[i][i] < 0 after the closure):
        // the tags of those splits' bounds. Freed, no negative cycle is
        // left (one would be a negative cycle here too, through bounds of
        // splits blamed here). A cycle of differences alone names none
        // (no old split takes part in it).
        for (std::size_t i = 0; i < k; ++i) {
          if (d[i * n + i] >= 0) continue;
          for (std::uint32_t t : {lo_tag[i], hi_tag[i]}) {
            if (t != kNoTag) blamed->push_back(t);
          }
        }
      }
      return false;
    }
    // Cap each split at its target clamped into [least, greatest] solution:
    // still solvable (the least solution meets every cap); its greatest
    // solution.
    for (std::size_t i = 0; i < k; ++i) {
      const std::int64_t least = -d[i * n + z], greatest = d[z * n + i];
      const std::int64_t cap = std::clamp<std::int64_t>(target[i], least, greatest);
      d[z * n + i] = std::min(d[z * n + i], cap);
    }
    if (!closure(d, n)) return false;
    alpha.resize(k);
    for (std::size_t i = 0; i < k; ++i)
      alpha[i] = d[z * n + i];
    return true;
  }

  // Floyd–Warshall on the n × n matrix d (kFar: no arc), sums saturated at
  // −kFar (with a negative cycle they would otherwise grow without bound);
  // false when a negative cycle is left (some d[a][a] < 0).
  static bool closure(std::vector<std::int64_t>& d, std::size_t n) {
    for (std::size_t c = 0; c < n; ++c) {
      for (std::size_t a = 0; a < n; ++a) {
        if (d[a * n + c] >= kFar) continue;
        for (std::size_t b = 0; b < n; ++b) {
          if (d[c * n + b] < kFar)
            d[a * n + b] = std::min(d[a * n + b], std::max(-kFar, d[a * n + c] + d[c * n + b]));
        }
      }
    }
    for (std::size_t a = 0; a < n; ++a) {
      if (d[a * n + a] < 0) return false;
    }
    return true;
  }

  // The differences alone have no solution (a negative cycle without the
  // zero node).
  bool differences_contradict() const {
    std::vector<std::int64_t> d(k * k, kFar);
    for (std::size_t i = 0; i < k; ++i) {
      d[i * k + i] = 0;
      for (std::size_t j = 0; j < k; ++j) {
        if (i != j) d[j * k + i] = std::min(d[j * k + i], diff[i * k + j]);
      }
    }
    return !closure(d, k);
  }
};

}  // namespace uavroute::detail
