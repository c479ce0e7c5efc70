// The local certificate's system of difference constraints on the new
// edges' splits (core/cf_local_splits.hpp): its solution against a brute
// force over every integer assignment in a box, and the tags it blames when
// there is none (the bounds on the contradiction, never a cycle of
// differences alone).
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "core/cf_local_splits.hpp"

using namespace uavroute::detail;

namespace {

// Every constraint of the system holds for alpha.
bool satisfies(const Splits& s, const std::vector<std::int64_t>& alpha) {
  for (std::size_t i = 0; i < s.k; ++i) {
    if (alpha[i] < s.lo[i] || alpha[i] > s.hi[i]) return false;
    for (std::size_t j = 0; j < s.k; ++j) {
      if (i != j && alpha[i] - alpha[j] > s.diff[i * s.k + j]) return false;
    }
  }
  return true;
}

// Some integer assignment in [-r, r]^k satisfies the system.
bool brute_feasible(const Splits& s, std::int64_t r) {
  std::vector<std::int64_t> a(s.k, -r);
  while (true) {
    if (satisfies(s, a)) return true;
    std::size_t i = 0;
    while (i < s.k && a[i] == r)
      a[i++] = -r;
    if (i == s.k) return false;
    ++a[i];
  }
}

}  // namespace

TEST_CASE("Splits::solve: feasible exactly when a brute force finds a solution, and then one",
          "[cf][oracle]") {
  std::mt19937_64 rng(7);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::size_t k = 1 + rng() % 3;
    Splits s(k);
    std::uniform_int_distribution<std::int64_t> v(-6, 6);
    // Bounds within [-6, 6] (so any solution has one in [-6, 6]^k) and a
    // few differences, each set with a tag.
    for (std::size_t i = 0; i < k; ++i) {
      if (rng() % 2) s.lo[i] = v(rng), s.lo_tag[i] = static_cast<std::uint32_t>(2 * i);
      if (rng() % 2) s.hi[i] = v(rng), s.hi_tag[i] = static_cast<std::uint32_t>(2 * i + 1);
      if (s.lo[i] == -kFar) s.lo[i] = -6;
      if (s.hi[i] == kFar) s.hi[i] = 6;
      for (std::size_t j = 0; j < k; ++j) {
        if (i != j && rng() % 3 == 0) s.diff[i * k + j] = v(rng);
      }
    }
    std::vector<std::int64_t> target(k), alpha;
    for (std::int64_t& t : target)
      t = v(rng);
    std::vector<std::uint32_t> blamed;
    const bool ok = s.solve(target, alpha, &blamed);
    INFO("trial " << trial);
    REQUIRE(ok == brute_feasible(s, 6));
    if (ok) {
      ++feasible;
      REQUIRE(satisfies(s, alpha));
      REQUIRE(blamed.empty());
    } else {
      ++infeasible;
      // Every tag blamed is a bound's, of a split on the contradiction.
      for (std::uint32_t t : blamed) {
        const std::size_t i = t / 2;
        REQUIRE(i < k);
        REQUIRE((t % 2 == 0 ? s.lo_tag[i] : s.hi_tag[i]) == t);
      }
    }
  }
  CHECK(feasible > 100);
  CHECK(infeasible > 100);
}

TEST_CASE("Splits: a split's bounds that cross blame both pairs that set them", "[cf]") {
  Splits s(1);
  const std::vector<std::int64_t> wr{10};
  // A pair whose M1 path holds the new edge (x1): α ≤ w − a2 = 20 − 15 = 5.
  REQUIRE(s.add(20, 0, 15, 1, 0, wr, 100, 101));
  // A pair whose M2 path holds it (x2): α ≥ a1 + W − w = 12 + 10 − 14 = 8.
  REQUIRE(s.add(14, 12, 0, 0, 1, wr, 200, 201));
  CHECK(s.hi[0] == 5);
  CHECK(s.hi_tag[0] == 101);  // the M2 maximum's carrier
  CHECK(s.lo[0] == 8);
  CHECK(s.lo_tag[0] == 200);  // the M1 maximum's carrier
  std::vector<std::int64_t> alpha;
  std::vector<std::uint32_t> blamed;
  CHECK_FALSE(s.solve({0}, alpha, &blamed));
  std::sort(blamed.begin(), blamed.end());
  CHECK(blamed == std::vector<std::uint32_t>{101, 200});
  // A looser pair later keeps the tighter bound and its tag.
  REQUIRE(s.add(30, 0, 15, 1, 0, wr, 300, 301));
  CHECK(s.hi_tag[0] == 101);
}

TEST_CASE("Splits: a contradiction of differences alone blames nothing", "[cf]") {
  Splits s(2);
  // α0 − α1 ≤ −1 and α1 − α0 ≤ −1: no old split takes part.
  s.diff[0 * 2 + 1] = -1;
  s.diff[1 * 2 + 0] = -1;
  std::vector<std::int64_t> alpha;
  std::vector<std::uint32_t> blamed;
  CHECK_FALSE(s.solve({0, 0}, alpha, &blamed));
  CHECK(blamed.empty());
}
