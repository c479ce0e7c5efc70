// The local certificate (detail::cf_split_new_edges) against an oracle
// that builds the whole system over every pair of points: for a forest
// and a set of edges free to change, the same answer (a solution or none)
// and, when there is one, the same splits. The local check visits only the
// pairs that can bound the free edges (a grid query about each point
// below them, walks that pass over subtrees out of reach); the oracle
// walks every pair's paths. Also the grid of CfLocalGeometry (a disk's
// points, and the rings about a point) against a scan of every point.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <random>

#include "core/cf_internal.hpp"
#include "core/cf_local_splits.hpp"
#include "core/geometry.hpp"

using namespace uavroute;
using namespace uavroute::detail;

namespace {

// Path maxima beside the free edges from one point, in a matroid: the
// forest with its roots (depots for M1, terminals for M2) merged into one
// node, walked in full.
struct Walked {
  std::vector<std::int64_t> value;
  std::vector<Mask> crossed;
};

Walked walk_merged(const CfPoints& p, const std::vector<Edge>& forest,
                   const std::vector<std::int64_t>& w1, const std::vector<Mask>& bits, double scale,
                   VertexId from, bool second) {
  const std::size_t nv = p.size(), m = p.depots.size();
  const auto node = [&](VertexId v) -> VertexId {
    const bool root = second ? (v >= m && v < 2 * m) : v < m;
    return root ? (second ? m : 0) : v;
  };
  std::vector<std::vector<std::pair<VertexId, std::size_t>>> adj(nv);
  for (std::size_t i = 0; i < forest.size(); ++i) {
    adj[node(forest[i].u)].emplace_back(node(forest[i].v), i);
    adj[node(forest[i].v)].emplace_back(node(forest[i].u), i);
  }
  Walked out{std::vector<std::int64_t>(nv, kCfEmptyPath), std::vector<Mask>(nv, 0)};
  std::vector<char> seen(nv, 0);
  std::vector<VertexId> stack{node(from)};
  seen[node(from)] = 1;
  while (!stack.empty()) {
    const VertexId k = stack.back();
    stack.pop_back();
    for (const auto& [c, id] : adj[k]) {
      if (seen[c]) continue;
      seen[c] = 1;
      const std::int64_t units = cf_units(p.at(forest[id].u), p.at(forest[id].v), scale);
      const std::int64_t s = second ? units - w1[id] : w1[id];
      out.value[c] = bits[id] ? out.value[k] : std::max(out.value[k], s);
      out.crossed[c] = static_cast<Mask>(out.crossed[k] | bits[id]);
      stack.push_back(c);
    }
  }
  for (VertexId v = 0; v < nv; ++v) {  // a root reads the merged node
    out.value[v] = out.value[node(v)], out.crossed[v] = out.crossed[node(v)];
  }
  return out;
}

// The free edges' splits from every pair's constraint; false when a pair
// fails whatever the splits or the system has no solution.
bool oracle(const CfPoints& p, const std::vector<Edge>& forest, const std::vector<std::int64_t>& w1,
            const std::vector<std::size_t>& fresh, double scale, std::vector<std::int64_t>& alpha) {
  const std::size_t k = fresh.size();
  std::vector<Mask> bits(forest.size(), 0);
  std::vector<std::int64_t> wr(k), target(k);
  for (std::size_t i = 0; i < k; ++i) {
    bits[fresh[i]] = static_cast<Mask>(1u << i);
    wr[i] = cf_units(p.at(forest[fresh[i]].u), p.at(forest[fresh[i]].v), scale);
    target[i] = w1[fresh[i]];
  }
  // (On the heap: GCC 12 misreads the inlined vectors of a local one.)
  const auto splits = std::make_unique<Splits>(k);
  for (VertexId a = 0; a < p.size(); ++a) {
    const Walked one = walk_merged(p, forest, w1, bits, scale, a, false);
    const Walked two = walk_merged(p, forest, w1, bits, scale, a, true);
    for (VertexId b = a + 1; b < p.size(); ++b) {
      if (cf_loop(p, a, b) || (!one.crossed[b] && !two.crossed[b])) continue;
      const std::int64_t w = cf_units(p.at(a), p.at(b), scale);
      if (!splits->add(w, one.value[b], two.value[b], one.crossed[b], two.crossed[b], wr)) {
        return false;
      }
    }
  }
  return splits->solve(target, alpha);
}

CfPoints random_points(std::mt19937_64& rng, std::size_t m, std::size_t n, bool clustered) {
  const double side = 100.0 * std::sqrt(static_cast<double>(n));
  std::uniform_real_distribution<double> c(0.0, side);
  std::normal_distribution<double> spread(0.0, side / 20.0);
  CfPoints p;
  for (std::size_t i = 0; i < m; ++i) {
    p.depots.push_back({c(rng), c(rng)});
    p.terminals.push_back({c(rng), c(rng)});
  }
  std::vector<Point> centres;
  for (int i = 0; i < 4; ++i)
    centres.push_back({c(rng), c(rng)});
  for (std::size_t i = 0; i < n; ++i) {
    if (clustered) {
      const Point o = centres[rng() % centres.size()];
      p.destinations.push_back({o.x + spread(rng), o.y + spread(rng)});
    } else {
      p.destinations.push_back({c(rng), c(rng)});
    }
  }
  return p;
}

// The two sides of forest edge `cut` (labels 0 and 1 over the points of
// its tree; -1 elsewhere).
std::vector<int> sides_of(const CfPoints& p, const std::vector<Edge>& forest, std::size_t cut) {
  std::vector<int> label(p.size(), -1);
  for (int s = 0; s < 2; ++s) {
    std::vector<VertexId> stack{s == 0 ? forest[cut].u : forest[cut].v};
    label[stack.back()] = s;
    while (!stack.empty()) {
      const VertexId v = stack.back();
      stack.pop_back();
      for (std::size_t i = 0; i < forest.size(); ++i) {
        if (i == cut || (forest[i].u != v && forest[i].v != v)) continue;
        const VertexId w = forest[i].u == v ? forest[i].v : forest[i].u;
        if (label[w] < 0) label[w] = s, stack.push_back(w);
      }
    }
  }
  return label;
}

}  // namespace

TEST_CASE("cf local certificate: the same splits as every pair's system", "[cf][landing]") {
  int solved = 0, refused = 0;
  CfLocalCounts all;  // summed over the checks
  // Seeds 41-44: 600 points and one free edge, where the distance bound is
  // tight from the first pairs on, so the grid and the pruned walks do
  // most of the work.
  for (unsigned seed = 1; seed <= 44; ++seed) {
    std::mt19937_64 rng(seed);
    const bool large = seed > 40;
    const std::size_t m = large ? 6 : 1 + seed % 4, n = large ? 600 : 30 + 20 * (seed % 9);
    const CfPoints p = random_points(rng, m, n, seed % 3 == 0);
    const ConstrainedForest best = constrained_forest(p);
    const double scale = best.scale;
    const CfLocalGeometry geometry(p);
    for (int trial = 0; trial < (large ? 2 : 6); ++trial) {
      std::vector<Edge> forest = best.edges;
      std::vector<std::int64_t> w1 = best.w1;
      std::vector<std::size_t> fresh;
      if (trial % 2 == 1) {
        // An edge swapped for another pair across its cut (the trees keep
        // their depot and terminal): often no longer optimal.
        const std::size_t cut = rng() % forest.size();
        const std::vector<int> label = sides_of(p, forest, cut);
        std::vector<std::pair<VertexId, VertexId>> across;
        for (VertexId a = 0; a < p.size(); ++a) {
          for (VertexId b = a + 1; b < p.size(); ++b) {
            if (label[a] >= 0 && label[b] >= 0 && label[a] != label[b] && !cf_loop(p, a, b))
              across.emplace_back(a, b);
          }
        }
        const auto [a, b] = across[rng() % across.size()];
        forest[cut] = make_edge(a, b, distance(p.at(a), p.at(b)));
        w1[cut] = 0;
        fresh.push_back(cut);
      }
      // A few more edges free, their splits moved off the proven ones.
      const std::size_t more = large ? 1 - fresh.size() : 1 + rng() % 4;
      for (std::size_t i = 0; i < more && fresh.size() < forest.size(); ++i) {
        const std::size_t e = rng() % forest.size();
        if (std::find(fresh.begin(), fresh.end(), e) != fresh.end()) continue;
        fresh.push_back(e);
        w1[e] += static_cast<std::int64_t>(rng() % 2001) - 1000;
      }
      INFO("seed " << seed << " trial " << trial << " free " << fresh.size());
      std::vector<std::int64_t> expected;
      const bool feasible = oracle(p, forest, w1, fresh, scale, expected);
      std::vector<std::int64_t> got = w1;
      std::size_t checked = 0;
      CfLocalIndex index;  // none kept: every tree indexed
      std::vector<std::size_t> blame;
      bool infeasible = false;
      CfLocalCounts counts;
      const bool local =
          cf_split_new_edges(p, geometry, forest, got, fresh, scale, 1u << 20, checked, index,
                             CfLocalIndex::kNoTree, &blame, &infeasible, &counts);
      all.by_grid += counts.by_grid, all.pruned += counts.pruned;
      REQUIRE(local == feasible);
      if (!local) {
        ++refused;
        // What it blames are old edges of the forest, none of them free.
        for (std::size_t id : blame) {
          REQUIRE(id < forest.size());
          REQUIRE(std::find(fresh.begin(), fresh.end(), id) == fresh.end());
        }
        continue;
      }
      REQUIRE(!infeasible);
      ++solved;
      for (std::size_t i = 0; i < fresh.size(); ++i)
        REQUIRE(got[fresh[i]] == expected[i]);
      // The index left is the forest's with its new splits.
      ConstrainedForest now;
      now.edges = forest, now.w1 = got, now.scale = scale;
      const CfLocalIndex fresh_index = cf_local_index(p, now);
      REQUIRE(index.valid);
      REQUIRE(index.max1 == fresh_index.max1);
      REQUIRE(index.max2 == fresh_index.max2);
      REQUIRE(index.tree == fresh_index.tree);
    }
  }
  CHECK(solved > 0);
  CHECK(refused > 0);
  CHECK(all.by_grid > 0);  // both ways of finding the pairs, and pruned walks, were tested
  CHECK(all.pruned > 0);
}

TEST_CASE("cf local geometry: the grid finds every point within reach", "[cf]") {
  {
    const CfLocalGeometry none{CfPoints{}};  // no point: one empty cell
    int seen = 0;
    none.each_near({0.0, 0.0}, 1e9, [&](VertexId) { return ++seen > 0; });
    none.each_by_rings(
        {0.0, 0.0}, [&](VertexId) { ++seen; }, [](double) { return false; });
    REQUIRE(seen == 0);
  }
  std::mt19937_64 rng(7);
  for (int layout = 0; layout < 5; ++layout) {
    CfPoints p;
    p.depots.push_back(layout == 3 ? Point{2.0, 2.0} : Point{0.0, 0.0});
    p.terminals.push_back(layout == 3 ? Point{2.0, 2.0} : Point{1.0, 1.0});
    std::uniform_real_distribution<double> c(-1.0, 1.0);
    for (int i = 0; i < 300; ++i) {
      const double x = c(rng), y = c(rng);
      switch (layout) {
        case 0:
          p.destinations.push_back({1e3 * x, 1e3 * y});
          break;  // uniform
        case 1:
          p.destinations.push_back({5.0, 1e3 * y});
          break;  // one x
        case 2:
          p.destinations.push_back({1e7 * x, 1e-3 * y});
          break;  // a line, far out
        case 3:
          p.destinations.push_back({2.0, 2.0});
          break;  // every point at one place
        default:
          p.destinations.push_back({1e7 + x, -1e7 + y});
          break;  // a tight cluster, far off
      }
    }
    const CfLocalGeometry g(p);
    REQUIRE(g.by_cell.size() == p.size());
    for (int q = 0; q < 200; ++q) {
      const Point at = q % 2 ? g.at[rng() % p.size()] : Point{1e3 * c(rng), 1e3 * c(rng)};
      const double r = q % 5 == 0 ? 0.0 : std::pow(10.0, 4.0 * c(rng));
      std::vector<int> seen(p.size(), 0);
      g.each_near(at, r, [&](VertexId v) {
        ++seen[v];
        return true;
      });
      for (VertexId v = 0; v < p.size(); ++v) {
        INFO("layout " << layout << " query " << q << " vertex " << v);
        REQUIRE(seen[v] <= 1);
        if (squared_distance(at, g.at[v]) <= r * r) REQUIRE(seen[v] == 1);
      }
      // Ring by ring: each point once, and when the rings stop at d, every
      // point left is at least d away.
      std::vector<int> ringed(p.size(), 0);
      double stopped = -1.0;
      g.each_by_rings(
          at, [&](VertexId v) { ++ringed[v]; },
          [&](double d) {
            if (d < r) return false;
            stopped = d;
            return true;
          });
      for (VertexId v = 0; v < p.size(); ++v) {
        INFO("layout " << layout << " query " << q << " vertex " << v << " stopped " << stopped);
        REQUIRE(ringed[v] <= 1);
        if (stopped < 0.0) REQUIRE(ringed[v] == 1);
        if (ringed[v] == 0) REQUIRE(distance(at, g.at[v]) >= stopped);
      }
    }
  }
}
