// Internal to core/cf_local_certificate.cpp: the system of difference
// constraints the pairs a local step checks put on its new edges' splits,
// and its exact solution. Not a public API.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace uavroute::detail {

using Mask = std::uint16_t;                                  // a set of new edges, by bit
inline constexpr std::int64_t kFar = std::int64_t{1} << 61;  // beyond any weight or split

// The constraints on the new edges' splits α_i: lo_i ≤ α_i ≤ hi_i and
// α_i − α_j ≤ diff_ij (from a pair whose M1 path holds i and M2 path j).
struct Splits {
  std::size_t k;
  std::vector<std::int64_t> lo, hi, diff;  // diff: k × k
  explicit Splits(std::size_t n) : k(n), lo(n, -kFar), hi(n, kFar), diff(n * n, kFar) {}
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
  // term by term. False when a term is violated whatever the splits.
  bool add(std::int64_t w, std::int64_t a1, std::int64_t a2, Mask x1, Mask x2,
           const std::vector<std::int64_t>& wr) {
    if (w < a1 + a2) return false;
    for (Mask s1 = x1; s1; s1 = static_cast<Mask>(s1 & (s1 - 1))) {
      const auto i = static_cast<std::size_t>(std::countr_zero(s1));
      hi[i] = std::min(hi[i], w - a2);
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
      lo[j] = std::max(lo[j], a1 + wr[j] - w);
    }
    return true;
  }
  // A solution near `target` (Floyd–Warshall on the k splits and a zero
  // node): the largest one at or below each split's target clamped into
  // its range of solutions. False when the system has none (a negative
  // cycle).
  bool solve(const std::vector<std::int64_t>& target, std::vector<std::int64_t>& alpha) const {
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
    auto close = [&] {
      for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t a = 0; a < n; ++a) {
          for (std::size_t b = 0; b < n; ++b) {
            if (d[a * n + c] < kFar && d[c * n + b] < kFar)
              d[a * n + b] = std::min(d[a * n + b], d[a * n + c] + d[c * n + b]);
          }
        }
      }
      for (std::size_t a = 0; a < n; ++a) {
        if (d[a * n + a] < 0) return false;
      }
      return true;
    };
    if (!close()) return false;
    // Cap each split at its target clamped into [least, greatest] solution:
    // still solvable (the least solution meets every cap); its greatest
    // solution.
    for (std::size_t i = 0; i < k; ++i) {
      const std::int64_t least = -d[i * n + z], greatest = d[z * n + i];
      const std::int64_t cap = std::clamp<std::int64_t>(target[i], least, greatest);
      d[z * n + i] = std::min(d[z * n + i], cap);
    }
    if (!close()) return false;
    alpha.resize(k);
    for (std::size_t i = 0; i < k; ++i)
      alpha[i] = d[z * n + i];
    return true;
  }
};

}  // namespace uavroute::detail
