// The mission state against a from-scratch recomputation after every change,
// and failed changes that must leave everything as it was.
#include <catch2/catch.hpp>

#include <map>
#include <random>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "incremental/mission.hpp"
#include "tests/stream_length.hpp"

using namespace uavroute;
using uavroute::test::stream_length;

namespace {

struct Snapshot {
  std::uint64_t version;
  double cost, bound;
  std::vector<std::string> lines;
};

Snapshot snapshot(const Mission& m) {
  Snapshot s{m.version(), m.cost(), m.lower_bound(), {}};
  for (const auto& r : m.routes()) {
    std::string line = r.uav + ":";
    for (const auto& d : r.sequence)
      line += " " + d;
    for (const auto& l : r.legs)
      line += " " + std::to_string(l.length);
    s.lines.push_back(line);
  }
  return s;
}

bool same(const Snapshot& a, const Snapshot& b) {
  return a.version == b.version && a.cost == b.cost && a.bound == b.bound && a.lines == b.lines;
}

void check_state(Mission& m) {
  const VerifyReport r = m.verify();
  INFO(r.detail);
  REQUIRE(r.ok);
  REQUIRE_FALSE(r.replaced);
  double total = 0.0;
  std::size_t covered = 0;
  for (const auto& route : m.routes()) {
    double len = 0.0;
    for (const auto& l : route.legs)
      len += l.length;
    REQUIRE(len == Approx(route.length).epsilon(1e-12).margin(1e-12));
    REQUIRE(route.legs.size() == route.sequence.size() + 1);
    REQUIRE(route.legs.back().to == "home");
    total += route.length;
    covered += route.sequence.size();
  }
  REQUIRE(covered == m.destination_count());
  REQUIRE(total == Approx(m.cost()).epsilon(1e-12).margin(1e-12));
  REQUIRE(m.lower_bound() <= m.cost() + 1e-9);
}

}  // namespace

TEST_CASE("mission: an empty mission and the first changes", "[incremental][mission]") {
  Mission m;
  CHECK(m.routes().empty());
  CHECK(m.cost() == 0.0);
  check_state(m);
  // Destinations before any UAV: named, nothing changes.
  CHECK_THROWS_WITH(m.add_destinations({{"d1", {1, 1}}}), Catch::Contains("needs a UAV"));
  CHECK(m.version() == 0);
  auto r = m.add_uav({"u1", {0, 0, 0}, 10.0, 0.0, std::nullopt});
  CHECK(r.version == 1);
  CHECK(r.changed_uavs == std::vector<std::string>{"u1"});
  r = m.add_destinations({{"d1", {100, 0}}, {"d2", {100, 100}}});
  CHECK(r.version == 2);
  CHECK(r.changed_uavs == std::vector<std::string>{"u1"});
  check_state(m);
  const auto routes = m.routes();
  REQUIRE(routes.size() == 1);
  CHECK(routes[0].sequence.size() == 2);
  CHECK(m.lower_bound() == Approx(200.0));  // 0→d1→d2: 100 + 100
}

TEST_CASE("mission: failed changes leave the state exactly as it was", "[incremental][mission]") {
  Mission m;
  m.add_uav({"u1", {0, 0, 0}, 5.0, 0.0, std::nullopt});
  m.add_uav({"u2", {500, 0, 1}, 20.0, 0.0, std::nullopt});
  m.add_destinations({{"a", {10, 10}}, {"b", {400, 50}}, {"c", {250, -80}}});
  const Snapshot before = snapshot(m);
  const double nan = std::nan("");
  auto expect = [&](auto&& change, const char* field) {
    try {
      change();
      FAIL("no error");
    } catch (const Error& e) {
      CHECK_THAT(e.what(), Catch::Contains(field));
    }
    CHECK(same(before, snapshot(m)));
  };
  // A batch whose last member is bad adds nothing.
  expect([&] { m.add_destinations({{"x", {1, 1}}, {"y", {nan, 1}}}); }, "destinations[1].x");
  expect([&] { m.add_destinations({{"x", {1, 1}}, {"x", {2, 2}}}); }, "destinations[1].id");
  expect([&] { m.add_destinations({{"u1", {1, 1}}}); }, "destinations[0].id");
  expect([&] { m.add_destinations({{"home", {1, 1}}}); }, "reserved");
  expect([&] { m.remove_destinations({"a", "nope"}); }, "ids[1]");
  expect([&] { m.remove_destinations({"a", "a"}); }, "ids[1]");
  expect([&] { m.add_uav({"u3", {0, 0, 0}, -1.0, 0.0, std::nullopt}); }, "uav.turn_radius");
  expect([&] { m.add_uav({"a", {0, 0, 0}, 1.0, 0.0, std::nullopt}); }, "uav.id");
  expect([&] { m.remove_uav("zz"); }, "id");
  expect([&] { m.update_uav("u1", {0, 0, nan}); }, "uav.heading");
  expect([&] { m.update_uav("u1", {5, 5, 0}, {"a", "ghost"}); }, "visited[1]");
  expect([&] { m.update_uav("ghost", {5, 5, 0}); }, "uav.id");
  expect([&] { m.set_home("u1", {nan, 0, 0}); }, "home.x");
  expect([&] { m.routes({"u1", "ghost"}); }, "uavs[1]");
  m.remove_uav("u2");
  const Snapshot one = snapshot(m);
  try {
    m.remove_uav("u1");  // the last UAV holds destinations
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Errc::infeasible);
  }
  CHECK(same(one, snapshot(m)));
  check_state(m);
}

namespace {

// 2,000 random changes of every kind on a small mission, verified after each.
class MixedStream {
 public:
  explicit MixedStream(int variant) : variant_(variant), rng_(500 + variant) {}

  void run(bool improving) {
    const int steps = stream_length(2000);
    for (int step = 0; step < steps; ++step) {
      const int o = op_(rng_);
      INFO("variant " << variant_ << " step " << step << " op " << o);
      change(step, o);
      check_state(m_);
      if (improving && step % 40 == 0) {
        // The optimiser, which may move destinations between UAVs; every
        // later change repairs that plan, which must stay consistent.
        const double before = m_.cost();
        m_.improve(4.0, 6);
        CHECK(m_.cost() <= before + 1e-9);
        check_state(m_);
      }
    }
  }

 private:
  Point point() {
    switch (variant_) {
      case 1:  // duplicates: a coarse grid
        return {std::floor(u_(rng_) / 250) * 250, std::floor(u_(rng_) / 250) * 250};
      case 2: {  // collinear
        const double x = u_(rng_);
        return {x, 0.3 * x - 40};
      }
      case 3: {  // on a circle
        const double a = u_(rng_) / 2000.0 * kTwoPi;
        return {1000 + 700 * std::cos(a), 1000 + 700 * std::sin(a)};
      }
      default:
        return {u_(rng_), u_(rng_)};
    }
  }

  std::size_t any(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  void change(int step, int o) {
    // Variant 4: one UAV only; variant 5: more UAVs than destinations.
    const int max_uavs = variant_ == 4 ? 1 : 8;
    const int max_dests = variant_ == 5 ? 4 : 60;
    if (uavs_.empty() || (o < 6 && static_cast<int>(uavs_.size()) < max_uavs)) {
      add_uav(step);
    } else if (o < 40 && static_cast<int>(dests_.size()) < max_dests) {
      std::vector<Destination> batch;
      for (int i = 0; i < (o < 10 ? 5 : 1); ++i) {
        batch.push_back({"d" + std::to_string(next_id_++), point()});
        dests_.push_back(batch.back().id);
      }
      m_.add_destinations(batch);
    } else if (o < 65 && !dests_.empty()) {
      // Remove one, or a whole cluster of several at once.
      std::vector<std::string> gone;
      const std::size_t k = o < 50 ? 1 : std::min<std::size_t>(dests_.size(), 4);
      for (std::size_t i = 0; i < k; ++i) {
        const std::size_t j = any(dests_.size());
        gone.push_back(dests_[j]);
        dests_.erase(dests_.begin() + static_cast<std::ptrdiff_t>(j));
      }
      m_.remove_destinations(gone);
    } else if (o < 85) {
      report_pose(o);
    } else if (o < 92 && uavs_.size() > 1) {
      const std::size_t j = any(uavs_.size());
      m_.remove_uav(uavs_[j]);
      uavs_.erase(uavs_.begin() + static_cast<std::ptrdiff_t>(j));
    } else {
      const Point p = point();
      m_.set_home(uavs_[0], {p.x, p.y, h_(rng_)});
    }
  }

  void add_uav(int step) {
    const Point p = point();
    const std::string id = "u" + std::to_string(next_id_++);
    const double r = std::uniform_real_distribution<double>(0.0, 40.0)(rng_);
    m_.add_uav({id, {p.x, p.y, h_(rng_)}, step % 7 == 0 ? 0.0 : r, 0.0, std::nullopt});
    uavs_.push_back(id);
  }

  // A pose report: near (coalesced) or far, sometimes with visits.
  void report_pose(int o) {
    const std::string id = uavs_[any(uavs_.size())];
    const Point p = o < 75 ? point() : Point{0.1 * u_(rng_) / 2000.0, 0.1};
    std::vector<std::string> visited;
    if (o % 3 == 0 && !dests_.empty()) {
      visited.push_back(dests_.back());
      dests_.pop_back();
    }
    m_.update_uav(id, {p.x, p.y, h_(rng_)}, visited);
  }

  int variant_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u_{0.0, 2000.0};
  std::uniform_real_distribution<double> h_{-kPi, kPi};
  std::uniform_int_distribution<int> op_{0, 99};
  Mission m_;
  int next_id_ = 0;
  std::vector<std::string> dests_;
  std::vector<std::string> uavs_;
};

void mixed_changes(int variant, bool improving) {
  MixedStream(variant).run(improving);
}

}  // namespace

TEST_CASE("mission: 12,000 mixed changes, verified after each", "[incremental][mission]") {
  for (int variant = 0; variant < 6; ++variant)
    mixed_changes(variant, false);
}

TEST_CASE("mission: an improved plan repaired by every later change, never above MVA",
          "[incremental][mission]") {
  for (int variant : {0, 1, 2, 4, 5})
    mixed_changes(variant, true);
}

TEST_CASE("mission: a longer improvement with heading DP", "[incremental][mission]") {
  std::mt19937_64 rng(79);
  std::uniform_real_distribution<double> u(0.0, 1500.0);
  Mission m;
  m.add_uav({"a", {0, 0, 0}, 40, 0, {}});
  m.add_uav({"b", {1500, 1500, 2}, 90, 0, {}});
  std::vector<Destination> batch;
  for (int i = 0; i < 150; ++i)
    batch.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
  m.add_destinations(batch);
  check_state(m);
  const double before = m.cost();
  const auto version = m.version();
  const ChangeResult r = m.improve(200.0, 16);
  CHECK(m.cost() <= before);
  if (!r.changed_uavs.empty()) CHECK(r.version == version + 1);
  check_state(m);  // served still ≤ MVA, every destination once
}

TEST_CASE("mission: a large mission, verified periodically", "[incremental][mission]") {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0.0, 50000.0);
  Mission m;
  for (int i = 0; i < 12; ++i)
    m.add_uav({"u" + std::to_string(i), {u(rng), u(rng), 0}, 50, 0, {}});
  std::vector<Destination> batch;
  for (int i = 0; i < 3000; ++i)
    batch.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
  m.add_destinations(batch);
  check_state(m);
  int next = 3000;
  const int steps = stream_length(2000);
  for (int step = 0; step < steps; ++step) {
    if (step % 2 == 0) {
      m.add_destinations({{"d" + std::to_string(next++), {u(rng), u(rng)}}});
    } else {
      m.remove_destinations({"d" + std::to_string(next - 1 - 2 * (step % 50))});
    }
    if (step % 200 == 0) check_state(m);
  }
  check_state(m);
}

TEST_CASE("mission: the plan persists: destinations moved across trees stay where they are",
          "[incremental][mission]") {
  // Two UAVs flying home across each other's area: MVA's allocation (by
  // starts) wastes the way home; the optimiser moves destinations across,
  // and later changes repair that plan instead of falling back to MVA's.
  int moved_somewhere = 0;  // missions whose plan beats MVA's routes
  for (int t = 0; t < 10; ++t) {
    std::mt19937_64 rng(400 + t);
    std::uniform_real_distribution<double> u(0.0, 2000.0);
    Mission m;
    m.add_uav({"a", {0, 0, 0}, 30, 0, Pose{2000, 2000, 0}});
    m.add_uav({"b", {2000, 2000, 0}, 30, 0, Pose{0, 0, 0}});
    std::vector<Destination> batch;
    for (int i = 0; i < 60; ++i)
      batch.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
    m.add_destinations(batch);
    const double before = m.cost();
    m.improve(50.0, 8);
    CHECK(m.cost() <= before);
    check_state(m);
    std::map<std::string, std::string> owner;
    for (const auto& r : m.routes()) {
      for (const auto& d : r.sequence)
        owner[d] = r.uav;
    }
    const double improved = m.cost();
    // A removal splices one route; every other destination keeps its UAV.
    const ChangeResult c = m.remove_destinations({"d7"});
    CHECK(c.changed_uavs.size() == 1);
    check_state(m);
    m.add_destinations({{"late", {1000, 1000}}});
    check_state(m);
    for (const auto& r : m.routes()) {
      for (const auto& d : r.sequence) {
        if (d != "late") CHECK(owner[d] == r.uav);
      }
    }
    moved_somewhere += m.cost() < m.mva_cost();
    CHECK(m.cost() <= m.mva_cost());
    CHECK(m.cost() <= improved + 2 * 2000.0 * std::sqrt(2.0));  // one insertion, bounded
  }
  CHECK(moved_somewhere >= 8);
}
