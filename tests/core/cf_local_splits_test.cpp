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

// The system with the bounds whose tags are in `freed` lifted.
Splits lifted(const Splits& s, const std::vector<std::uint32_t>& freed) {
  Splits out = s;
  for (std::size_t i = 0; i < s.k; ++i) {
    if (std::count(freed.begin(), freed.end(), s.lo_tag[i])) out.lo[i] = -kFar;
    if (std::count(freed.begin(), freed.end(), s.hi_tag[i])) out.hi[i] = kFar;
  }
  return out;
}

// The differences alone have a solution: they are invariant under a shift,
// so with split 0 at 0 and, for at most 3 splits and differences in
// [-6, 6], every other within [-12, 12] when there is one.
bool differences_feasible(const Splits& s) {
  Splits d(s.k);
  d.diff = s.diff;
  std::vector<std::int64_t> a(s.k, -12);
  a[0] = 0;
  while (true) {
    if (satisfies(d, a)) return true;
    std::size_t i = 1;
    while (i < s.k && a[i] == 12)
      a[i++] = -12;
    if (i == s.k) return false;
    ++a[i];
  }
}

}  // namespace

TEST_CASE("Splits::solve: feasible exactly when a brute force finds a solution, and then one",
          "[cf][oracle]") {
  std::mt19937_64 rng(7);
  int feasible = 0, freed_to_feasible = 0, differences_alone = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::size_t k = 1 + rng() % 3;
    Splits s(k);
    std::uniform_int_distribution<std::int64_t> v(-6, 6);
    // Every bound within [-6, 6] (so any solution has one in [-6, 6]^k),
    // each with a tag of its own, and a few differences.
    for (std::size_t i = 0; i < k; ++i) {
      s.lo[i] = rng() % 2 ? v(rng) : -6;
      s.hi[i] = rng() % 2 ? v(rng) : 6;
      s.lo_tag[i] = static_cast<std::uint32_t>(2 * i);
      s.hi_tag[i] = static_cast<std::uint32_t>(2 * i + 1);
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
    } else if (!differences_feasible(s)) {
      // A contradiction of the differences alone: freeing no bound helps.
      ++differences_alone;
      REQUIRE(blamed.empty());
    } else {
      // The bounds take part: what is blamed, lifted, leaves a system
      // with a solution (the bounds left are within [-6, 6] and the
      // differences too, so one within [-18, 18] when there is one).
      REQUIRE_FALSE(blamed.empty());
      REQUIRE(brute_feasible(lifted(s, blamed), 18));
      ++freed_to_feasible;
    }
  }
  CHECK(feasible > 100);
  CHECK(freed_to_feasible > 100);
  CHECK(differences_alone > 10);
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
  // α0 − α1 ≤ −1 and α1 − α0 ≤ −1: no old split takes part, though both
  // splits have tagged bounds (reached through the zero node, the cycle
  // makes every walk through them negative).
  s.diff[0 * 2 + 1] = -1;
  s.diff[1 * 2 + 0] = -1;
  s.lo = {-5, -5}, s.hi = {5, 5};
  s.lo_tag = {1, 2}, s.hi_tag = {3, 4};
  std::vector<std::int64_t> alpha;
  std::vector<std::uint32_t> blamed;
  CHECK_FALSE(s.solve({0, 0}, alpha, &blamed));
  CHECK(blamed.empty());
}
