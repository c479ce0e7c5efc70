// The incremental MVA forest against a from-scratch recomputation
// (core's mva_forest: Delaunay + Kruskal) after every change.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>

#include "core/error.hpp"
#include "core/routing.hpp"
#include "incremental/forest.hpp"
#include "tests/stream_length.hpp"

using namespace uavroute;
using uavroute::test::stream_length;

namespace {

// Recomputes the forest from scratch and compares: weight always; the edge
// set too when `edges` (no ties among weights).
void verify(const IncrementalForest& f, std::size_t slots, bool edges) {
  std::vector<Point> uavs, dests;
  std::vector<VertexId> id_of;  // index in mva_forest's numbering → slot
  for (VertexId v = 1; v < slots; ++v) {
    if (f.alive(v) && f.is_uav(v)) uavs.push_back(f.position(v)), id_of.push_back(v);
  }
  for (VertexId v = 1; v < slots; ++v) {
    if (f.alive(v) && !f.is_uav(v)) dests.push_back(f.position(v)), id_of.push_back(v);
  }
  const SpanningTree fresh = mva_forest(uavs, dests);
  const SpanningTree mine = f.forest();
  REQUIRE(mine.edges.size() == dests.size());
  REQUIRE(mine.weight == Approx(fresh.weight).epsilon(1e-9).margin(1e-9));
  if (!edges) return;
  std::vector<std::pair<VertexId, VertexId>> a, b;
  for (const Edge& e : fresh.edges) {
    a.emplace_back(std::min(id_of[e.u], id_of[e.v]), std::max(id_of[e.u], id_of[e.v]));
  }
  for (const Edge& e : mine.edges)
    b.emplace_back(e.u, e.v);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  REQUIRE(a == b);
}

struct Run {
  IncrementalForest f;
  std::vector<VertexId> alive;
  std::size_t slots = 1;
};

}  // namespace

TEST_CASE("forest: edge cases", "[incremental][forest]") {
  IncrementalForest f;
  CHECK_THROWS_AS(f.insert({0, 0}, false), Error);  // no UAV yet
  const VertexId u = f.insert({0, 0}, true);
  CHECK(f.forest().edges.empty());
  const VertexId d = f.insert({3, 4}, false);
  REQUIRE(f.forest().edges.size() == 1);
  CHECK(f.forest().weight == Approx(5.0));
  CHECK_THROWS_AS(f.remove(u), Error);  // the last UAV holds a destination
  CHECK_THROWS_AS(f.remove(IncrementalForest::kRoot), Error);
  f.remove(d);
  CHECK_THROWS_AS(f.remove(d), Error);  // already gone
  f.remove(u);
  CHECK(f.uav_count() == 0);
  CHECK_THROWS_AS(f.insert({std::nan(""), 0}, true), Error);
}

TEST_CASE("forest: 10,000 mixed changes, verified after each", "[incremental][forest]") {
  for (int variant = 0; variant < 4; ++variant) {
    std::mt19937_64 rng(100 + variant);
    std::uniform_real_distribution<double> u(0.0, 1000.0);
    std::uniform_int_distribution<int> op(0, 99);
    Run r;
    auto point = [&]() -> Point {
      switch (variant) {
        case 1:  // many duplicates: a coarse grid
          return {std::floor(u(rng) / 100) * 100, std::floor(u(rng) / 100) * 100};
        case 2: {  // collinear
          const double x = u(rng);
          return {x, 0.5 * x + 7};
        }
        case 3: {  // on a circle
          const double a = u(rng) / 1000.0 * kTwoPi;
          return {500 + 300 * std::cos(a), 500 + 300 * std::sin(a)};
        }
        default:
          return {u(rng), u(rng)};
      }
    };
    const bool exact_edges = variant == 0 || variant == 3;
    const int steps = stream_length(variant == 0 ? 4000 : 2000);
    for (int step = 0; step < steps; ++step) {
      const int o = op(rng);
      INFO("variant " << variant << " step " << step << " op " << o);
      if (r.f.uav_count() == 0 || o < 5) {
        r.alive.push_back(r.f.insert(point(), true));
        r.slots = r.alive.back() + 1;
      } else if (o < 55 || r.alive.size() < 3) {
        r.alive.push_back(r.f.insert(point(), false));
        r.slots = r.alive.back() + 1;
      } else {
        // Remove: hubs, leaves and UAVs alike, but never the last UAV
        // while it holds destinations.
        const std::size_t k =
            std::uniform_int_distribution<std::size_t>(0, r.alive.size() - 1)(rng);
        const VertexId v = r.alive[k];
        if (r.f.is_uav(v) && r.f.uav_count() == 1 && r.f.destination_count() > 0) continue;
        r.f.remove(v);
        r.alive.erase(r.alive.begin() + static_cast<std::ptrdiff_t>(k));
      }
      verify(r.f, r.slots, exact_edges);
    }
  }
}

TEST_CASE("forest: removing a whole cluster and its UAV", "[incremental][forest]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 10.0);
  IncrementalForest f;
  std::vector<VertexId> cluster;
  const VertexId far_uav = f.insert({1000, 1000}, true);
  const VertexId near_uav = f.insert({0, 0}, true);
  for (int i = 0; i < 60; ++i)
    cluster.push_back(f.insert({g(rng), g(rng)}, false));
  for (int i = 0; i < 60; ++i)
    f.insert({1000 + g(rng), 1000 + g(rng)}, false);
  verify(f, 123, true);
  f.remove(near_uav);  // the cluster must move to the far UAV's tree
  verify(f, 123, true);
  for (VertexId v : cluster) {
    f.remove(v);
    verify(f, 123, true);
  }
  CHECK(f.destination_count() == 60);
  (void)far_uav;
}
