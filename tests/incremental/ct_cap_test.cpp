// CtForest, a capped mission's CT tree, against trees from scratch: after
// every change of random streams (weight, and orders wherever no two trees
// tie), the update path each change takes (skipped, the moved anchors'
// root costs alone, every root cost when a UAV came or went, the MST read
// again), and the bulk build against n insertions.
#include <catch2/catch.hpp>

#include <random>

#include "incremental/ct_forest.hpp"
#include "tests/incremental/cap_stream.hpp"

using namespace uavroute;
using namespace uavroute::cap_test;

TEST_CASE("capped mission: CT's incremental tree equals one from scratch after every change",
          "[cap][oracle]") {
  // Streams with and without destinations at a point already used: the
  // weight always, the orders wherever no two trees tie; and each change
  // took the update path its effect on CT's inputs calls for.
  CtForest::Stats total;
  for (const bool twins : {false, true}) {
    for (const std::size_t p : {1, 2, 4}) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        INFO("twins " << twins << " p " << p << " seed " << seed);
        std::vector<std::string> ds, us;
        Mission m = capped_mission(p, 5, 30, seed * 17 + p, ds, us);
        check_ct_differential(m, p);
        std::mt19937_64 rng(seed + 100);
        int next_id = 1000;
        for (int step = 0; step < 80; ++step) {
          INFO("step " << step);
          const CtInputs before = ct_inputs(m);
          const CtForest::Stats was = m.ct_forest().stats();
          random_change(m, rng, next_id, ds, us, twins);
          check_ct_path(m, before, was);
          check_ct_differential(m, p);
        }
        const CtForest::Stats& st = m.ct_forest().stats();
        total.skipped += st.skipped;
        total.moved_costs += st.moved_costs;
        total.fleet_costs += st.fleet_costs;
        total.tree_reads += st.tree_reads;
      }
    }
  }
  // Every path was taken somewhere in the streams.
  CHECK(total.skipped > 0);
  CHECK(total.moved_costs > 0);
  CHECK(total.fleet_costs > 0);
  CHECK(total.tree_reads > 0);
}

TEST_CASE("CtForest: the bulk build equals n insertions in key order", "[cap][oracle]") {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> xy(0.0, 3000.0);
  for (const std::size_t n : {0, 1, 2, 7, 60, 400}) {
    INFO("n " << n);
    std::vector<std::pair<VertexId, Point>> dests;
    for (std::size_t i = 0; i < n; ++i) {
      const bool twin = i > 0 && rng() % 6 == 0;  // a point already used: ties broken alike
      const Point at = twin ? dests[rng() % i].second : Point{xy(rng), xy(rng)};
      dests.emplace_back(static_cast<VertexId>(3 * i + 5), at);
    }
    CtForest inserted;
    for (const auto& [key, at] : dests)
      inserted.add(key, at);
    CtForest built = CtForest::build(dests);
    REQUIRE(built.destination_count() == n);
    // The same tree; its weight summed in another order.
    REQUIRE(built.mst_weight() == Approx(inserted.mst_weight()).epsilon(1e-12));
    const std::vector<Point> uavs{{0, 0}, {3000, 0}, {1500, 3000}, {1500, 1500}};
    for (const std::size_t p : {1, 2, 4}) {
      inserted.update(uavs, p);
      built.update(uavs, p);
      REQUIRE(built.weight() == Approx(inserted.weight()).epsilon(1e-12));
      for (std::size_t u = 0; u < uavs.size(); ++u)
        REQUIRE(built.order(u) == inserted.order(u));
    }
    // Both go on alike: a removal (the anchor's, the first key) and an add.
    if (n > 1) {
      for (CtForest* f : {&inserted, &built}) {
        f->remove(dests.front().first);
        f->add(1, {10.0, 20.0});
        f->update(uavs, 2);
      }
      REQUIRE(built.weight() == Approx(inserted.weight()).epsilon(1e-12));
      REQUIRE(built.mst_weight() == Approx(inserted.mst_weight()).epsilon(1e-12));
    }
  }
}

TEST_CASE("CtForest: a cap change meets a tree from scratch, and a failed update caches nothing",
          "[cap][oracle]") {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> xy(0.0, 3000.0);
  std::vector<std::pair<VertexId, Point>> dests;
  for (VertexId k = 1; k <= 80; ++k)
    dests.emplace_back(k, Point{xy(rng), xy(rng)});
  const std::vector<Point> uavs{{0, 0}, {3000, 0}, {1500, 3000}, {1500, 1500}, {0, 3000}};
  CtForest live = CtForest::build(dests);
  for (const std::size_t p : {5, 1, 3, 2, 4, 1}) {
    INFO("p " << p);
    live.update(uavs, p);  // only the cap changed since the last update
    CtForest fresh = CtForest::build(dests);
    fresh.update(uavs, p);
    REQUIRE(live.weight() == fresh.weight());
    for (std::size_t u = 0; u < uavs.size(); ++u)
      REQUIRE(live.order(u) == fresh.order(u));
  }
  // No UAV may fly: CT's tree cannot exist. The same call again must fail
  // again (not be skipped as unchanged), and a good cap then gives the tree.
  REQUIRE_THROWS(live.update(uavs, 0));
  REQUIRE_THROWS(live.update(uavs, 0));
  live.update(uavs, 2);
  CtForest fresh = CtForest::build(dests);
  fresh.update(uavs, 2);
  REQUIRE(live.weight() == fresh.weight());
  REQUIRE(live.weight() > 0.0);
}
