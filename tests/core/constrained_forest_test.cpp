// The constrained forest at mission scale against the complete-graph
// matroid intersection (every instance where both run, up to 120 points,
// ties and duplicates included), against brute force on small instances,
// and its certificate against forests it must reject.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/constrained_forest.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/matroid_intersection.hpp"
#include "tests/oracle/fleet.hpp"

using namespace uavroute;

namespace {

// kind 0: uniform; 1: duplicates (destinations on depots, terminals and
// each other); 2: a coarse grid (ties everywhere); 3: clusters.
CfPoints instance(std::mt19937_64& rng, std::size_t m, std::size_t n, int kind) {
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::uniform_int_distribution<int> g(0, 6);
  std::normal_distribution<double> c(0.0, 2.0);
  std::vector<Point> centres{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
  auto draw = [&]() -> Point {
    if (kind == 2) return {10.0 * g(rng), 10.0 * g(rng)};
    if (kind == 3) {
      const Point& at = centres[std::uniform_int_distribution<std::size_t>(0, 2)(rng)];
      return {at.x + c(rng), at.y + c(rng)};
    }
    return {u(rng), u(rng)};
  };
  CfPoints p;
  for (std::size_t i = 0; i < m; ++i)
    p.depots.push_back(draw()), p.terminals.push_back(draw());
  for (std::size_t i = 0; i < n; ++i)
    p.destinations.push_back(draw());
  if (kind == 1 && n >= 3) {
    p.destinations[0] = p.depots[0];
    p.destinations[1] = p.terminals[0];
    p.destinations[2] = p.destinations[n - 1];
    p.terminals[m - 1] = p.depots[0];
  }
  return p;
}

// The complete graph and its integer weights, as constrained_forest weighs them.
struct Complete {
  std::vector<Edge> edges;
  std::vector<std::int64_t> units;
  GraphicMatroid m1, m2;
};

Complete complete_graph(const CfPoints& p) {
  const std::size_t m = p.depots.size(), nv = p.size();
  const double scale = cf_scale(p);
  Complete c{{},
             {},
             {std::vector<std::size_t>(nv), nv - m + 1},
             {std::vector<std::size_t>(nv), nv - m + 1}};
  for (std::size_t v = 0; v < nv; ++v) {
    c.m1.klass[v] = v < m ? 0 : v - m + 1;
    c.m2.klass[v] = (v >= m && v < 2 * m) ? 0 : (v < m ? v + 1 : v - m + 1);
  }
  for (VertexId a = 0; a < nv; ++a) {
    for (VertexId b = a + 1; b < nv; ++b) {
      if (c.m1.klass[a] == c.m1.klass[b] || c.m2.klass[a] == c.m2.klass[b]) continue;
      c.edges.push_back(Edge{a, b, distance(p.at(a), p.at(b))});
      c.units.push_back(cf_units(p.at(a), p.at(b), scale));
    }
  }
  return c;
}

std::int64_t complete_optimum(const CfPoints& p) {
  const Complete c = complete_graph(p);
  const auto chosen =
      min_weight_common_independent_set(c.edges, c.units, c.m1, c.m2, p.size() - p.depots.size());
  REQUIRE(chosen.has_value());
  std::int64_t total = 0;
  for (std::size_t i : *chosen)
    total += c.units[i];
  return total;
}

}  // namespace

TEST_CASE("cf_units: round(length · scale) half away from zero, as std::llround", "[cf]") {
  const auto reference = [](Point a, Point b, double scale) {
    return std::llround(std::sqrt(squared_distance(a, b)) * scale);
  };
  // Ties and the doubles either side of them, small and near 2⁴⁰.
  for (double at : {0.0, 0.5, 1.5, 2.5, 1e6 + 0.5, 1099511627775.5, 1099511627776.0}) {
    for (double x : {std::nextafter(at, 0.0), at, std::nextafter(at, 2.0 * at + 1.0)}) {
      INFO(x);
      CHECK(cf_units({0.0, 0.0}, {x, 0.0}, 1.0) == reference({0.0, 0.0}, {x, 0.0}, 1.0));
      CHECK(cf_units({x, 0.0}, {0.0, 0.0}, 1.0) == reference({x, 0.0}, {0.0, 0.0}, 1.0));
    }
  }
  // Every pair of random instances (20 points in a random box), at the
  // scale the solver gives them: values spread over [0, 2⁴⁰].
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-3.0, 7.0), unit(-1.0, 1.0);
  std::size_t below_half = 0, above_half = 0;
  for (int i = 0; i < 300; ++i) {
    const double side = std::pow(10.0, exponent(rng));
    CfPoints p;
    for (int k = 0; k < 5; ++k) {
      p.depots.push_back({side * unit(rng), side * unit(rng)});
      p.terminals.push_back({side * unit(rng), side * unit(rng)});
    }
    for (int k = 0; k < 10; ++k)
      p.destinations.push_back({side * unit(rng), side * unit(rng)});
    const double scale = cf_scale(p);
    for (VertexId u = 0; u < p.size(); ++u) {
      for (VertexId v = 0; v < p.size(); ++v) {
        const double x = std::sqrt(squared_distance(p.at(u), p.at(v))) * scale;
        const double fraction = x - std::floor(x);
        below_half += fraction < 0.5, above_half += fraction >= 0.5;
        REQUIRE(cf_units(p.at(u), p.at(v), scale) == reference(p.at(u), p.at(v), scale));
      }
    }
  }
  CHECK(below_half > 1000);  // both sides of every half were met
  CHECK(above_half > 1000);
  // Beyond an instance's range: from 2⁵² (integers only) past 9·10¹⁵ (where
  // llround itself is called), and negative scales: as llround.
  for (double x :
       {4503599627370496.0, 4503599627370497.0, 8999999999999999.0, 9.0e15, 1.0e16, 1.0e17}) {
    INFO(x);
    CHECK(cf_units({0.0, 0.0}, {x, 0.0}, 1.0) == reference({0.0, 0.0}, {x, 0.0}, 1.0));
  }
  for (double x : {0.5, 2.5, 2.7, 3.2}) {
    INFO(x);
    CHECK(cf_units({0.0, 0.0}, {x, 0.0}, -1.0) == reference({0.0, 0.0}, {x, 0.0}, -1.0));
  }
}

TEST_CASE("constrained forest: edge cases", "[cf]") {
  CfPoints one{{{0, 0}}, {{10, 0}}, {}};
  ConstrainedForest f = constrained_forest(one);
  REQUIRE(f.edges.size() == 1);
  CHECK(f.weight == Approx(10.0));
  CHECK(f.terminal_of == std::vector<std::size_t>{0});
  CHECK(check_constrained_forest(one, f).ok);
  // Two pairs, no destinations: each depot takes the nearer terminal.
  CfPoints two{{{0, 0}, {100, 0}}, {{99, 0}, {1, 0}}, {}};
  f = constrained_forest(two);
  CHECK(f.terminal_of == std::vector<std::size_t>{1, 0});
  CHECK(f.weight == Approx(2.0));
  // Everything on one spot.
  CfPoints same{{{5, 5}, {5, 5}}, {{5, 5}, {5, 5}}, {{5, 5}, {5, 5}, {5, 5}}};
  f = constrained_forest(same);
  CHECK(f.edges.size() == 5);
  CHECK(f.weight == 0.0);
  CHECK(check_constrained_forest(same, f).ok);
  CHECK_THROWS_WITH(constrained_forest(CfPoints{{{0, 0}}, {}, {}}), Catch::Contains("terminals"));
  CHECK_THROWS_WITH(constrained_forest(CfPoints{{}, {}, {{1, 1}}}), Catch::Contains("terminals"));
  CfPoints huge{{{0, 0}}, {{1, 1}}, std::vector<Point>(kCfMaxPoints, Point{2, 2})};
  try {
    constrained_forest(huge);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Errc::limit_exceeded);
  }
}

TEST_CASE("constrained forest: against brute force on small instances", "[cf][oracle]") {
  std::mt19937_64 rng(101);
  for (int trial = 0; trial < 150; ++trial) {
    const std::size_t m = 1 + trial % 3;
    const std::size_t n = 4 - 2 * (m - 1) + static_cast<std::size_t>(trial % 2);  // 6 or 7 points
    const CfPoints p = instance(rng, m, n, trial % 4);
    const Complete c = complete_graph(p);
    const std::int64_t brute = oracle::lightest_common_independent_set(c.edges, c.units, c.m1.klass,
                                                                       c.m2.klass, p.size() - m);
    const ConstrainedForest f = constrained_forest(p);
    INFO("trial " << trial << " m " << m << " n " << n);
    CHECK(f.units == brute);
    CHECK(check_constrained_forest(p, f).ok);
  }
}

TEST_CASE("constrained forest: equal to the complete-graph algorithm up to 120 points",
          "[cf][oracle]") {
  std::mt19937_64 rng(103);
  for (int trial = 0; trial < 48; ++trial) {
    const std::size_t m = 1 + static_cast<std::size_t>(trial) % 6;
    const std::size_t n = 4 + static_cast<std::size_t>(trial) * 2 % 100;
    const CfPoints p = instance(rng, m, std::min(n, 120 - 2 * m), trial % 4);
    CfStats st;
    const ConstrainedForest f = constrained_forest(p, {}, &st);
    INFO("trial " << trial << " m " << m << " points " << p.size() << " rounds " << st.rounds);
    CHECK(f.units == complete_optimum(p));
    CHECK(check_constrained_forest(p, f).ok);
    CHECK(f.terminal_of.size() == m);
  }
}

TEST_CASE("constrained forest: candidates too thin are enlarged by the certificate",
          "[cf][oracle]") {
  // Only the Delaunay edges and the pairs i–i to start from: optimal
  // forests need other pairs (an edge on a depot–terminal path can have a
  // point in its diametral disk), which the certificate must find.
  std::mt19937_64 rng(107);
  CfOptions thin;
  thin.neighbours = 0;
  thin.specials = 0;
  std::size_t enlarged = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t m = 2 + static_cast<std::size_t>(trial) % 5;
    const CfPoints p = instance(rng, m, 10 + static_cast<std::size_t>(trial) * 2, trial % 4);
    CfStats st;
    const ConstrainedForest f = constrained_forest(p, thin, &st);
    INFO("trial " << trial);
    CHECK(f.units == complete_optimum(p));
    CHECK(check_constrained_forest(p, f).ok);
    enlarged += st.added > 0 ? 1 : 0;
  }
  CHECK(enlarged > 0);
}

TEST_CASE("constrained forest: the certificate rejects what is not optimal", "[cf]") {
  std::mt19937_64 rng(109);
  std::size_t rejected = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const CfPoints p = instance(rng, 3, 30, 0);
    const ConstrainedForest best = constrained_forest(p);
    REQUIRE(check_constrained_forest(p, best).ok);
    ConstrainedForest tampered = best;
    tampered.units += 1;
    CHECK_FALSE(check_constrained_forest(p, tampered).ok);
    // A heavier constrained forest: cut a tree edge below which hang only
    // destinations, and hang them back by a longer pair. It is still a
    // constrained forest, so only the certificate can reject it.
    for (std::size_t i = 0; i < best.edges.size(); ++i) {
      std::vector<std::size_t> parent(p.size());
      std::iota(parent.begin(), parent.end(), std::size_t{0});
      auto find = [&](std::size_t v) {
        while (parent[v] != v)
          v = parent[v] = parent[parent[v]];
        return v;
      };
      for (std::size_t j = 0; j < best.edges.size(); ++j) {
        if (j != i) parent[find(best.edges[j].u)] = find(best.edges[j].v);
      }
      std::vector<char> special(p.size(), 0);
      for (VertexId v = 0; v < 6; ++v)
        special[find(v)] = 1;
      const std::size_t lo = find(best.edges[i].u), hi = find(best.edges[i].v);
      const std::size_t hanging = special[lo] ? (special[hi] ? p.size() : hi) : lo;
      if (hanging == p.size()) continue;
      VertexId a = p.size(), b = p.size();
      for (VertexId x = 0; x < p.size() && a == p.size(); ++x) {
        for (VertexId y = 0; y < p.size(); ++y) {
          if (find(x) == hanging && find(y) != hanging &&
              distance(p.at(x), p.at(y)) > best.edges[i].w + 1.0) {
            a = x, b = y;
            break;
          }
        }
      }
      if (a == p.size()) continue;
      ConstrainedForest worse = best;
      worse.edges.erase(worse.edges.begin() + static_cast<std::ptrdiff_t>(i));
      worse.w1.erase(worse.w1.begin() + static_cast<std::ptrdiff_t>(i));
      worse.edges.push_back(make_edge(a, b, distance(p.at(a), p.at(b))));
      worse.w1.push_back(0);
      worse.units = best.units -
                    cf_units(p.at(best.edges[i].u), p.at(best.edges[i].v), best.scale) +
                    cf_units(p.at(a), p.at(b), best.scale);
      const CfCheck check = check_constrained_forest(p, worse);
      CHECK_FALSE(check.ok);
      CHECK_FALSE(check.violations.empty());  // a constrained forest, rejected by its dual
      rejected += check.violations.empty() ? 0 : 1;
      break;
    }
  }
  CHECK(rejected > 10);
}

TEST_CASE("constrained forest: a mission-sized instance, certified", "[cf]") {
  std::mt19937_64 rng(113);
  std::uniform_real_distribution<double> u(0.0, 5000.0);
  CfPoints p;
  for (int i = 0; i < 10; ++i)
    p.depots.push_back({u(rng), u(rng)}), p.terminals.push_back({u(rng), u(rng)});
  for (int i = 0; i < 600; ++i)
    p.destinations.push_back({u(rng), u(rng)});
  CfStats st;
  const ConstrainedForest f = constrained_forest(p, {}, &st);
  INFO("candidates " << st.candidates << " greedy " << st.greedy << " augmentations "
                     << st.augmentations << " rounds " << st.rounds);
  CHECK(f.edges.size() == 610);
  CHECK(check_constrained_forest(p, f).ok);
  CHECK(st.pairs_checked > 0);
}

TEST_CASE("constrained forest: repaired after changes, equal to a solve from scratch", "[cf]") {
  std::mt19937_64 rng(127);
  std::uniform_real_distribution<double> u(0.0, 1000.0);
  std::size_t warm = 0, changes = 0;
  for (int trial = 0; trial < 12; ++trial) {
    CfPoints p;
    const std::size_t m = 2 + static_cast<std::size_t>(trial) % 4;
    for (std::size_t i = 0; i < m; ++i)
      p.depots.push_back({u(rng), u(rng)}), p.terminals.push_back({u(rng), u(rng)});
    for (int i = 0; i < 80; ++i)
      p.destinations.push_back({u(rng), u(rng)});
    ConstrainedForest f = constrained_forest(p);
    for (int step = 0; step < 12; ++step) {
      // previous_of: the identity on what stays; a destination appears,
      // disappears or moves.
      CfPoints q = p;
      std::vector<VertexId> previous(q.size());
      std::iota(previous.begin(), previous.end(), VertexId{0});
      const std::size_t d =
          std::uniform_int_distribution<std::size_t>(0, q.destinations.size() - 1)(rng);
      switch (step % 4) {
        case 0:  // nothing changes
          break;
        case 1:  // a new destination
          q.destinations.push_back({u(rng), u(rng)});
          previous.push_back(kNoVertex);
          break;
        case 2:  // one removed: the later ones shift down
          q.destinations.erase(q.destinations.begin() + static_cast<std::ptrdiff_t>(d));
          previous.erase(previous.begin() + static_cast<std::ptrdiff_t>(2 * m + d));
          break;
        default:  // one moved
          q.destinations[d] = {u(rng), u(rng)};
          previous[2 * m + d] = kNoVertex;
      }
      CfStats st;
      const ConstrainedForest g = constrained_forest_repair(q, f, previous, {}, &st);
      INFO("trial " << trial << " step " << step << " warm " << st.warm);
      CHECK(g.units == constrained_forest(q).units);
      CHECK(check_constrained_forest(q, g).ok);
      if (step % 4 == 0) CHECK(st.warm);  // unchanged: the previous forest and dual stand
      warm += st.warm ? 1 : 0;
      ++changes;
      p = q;
      f = g;
    }
  }
  INFO(warm << " of " << changes << " repairs kept the repaired forest");
  CHECK(warm >= changes / 4);
  // A map that names a vertex of another kind is an error.
  const CfPoints p{{{0, 0}}, {{1, 0}}, {{2, 0}}};
  const ConstrainedForest f = constrained_forest(p);
  CHECK_THROWS_WITH(constrained_forest_repair(p, f, {1, 0, 2}), Catch::Contains("previous_of"));
  CHECK_THROWS_WITH(constrained_forest_repair(p, f, {0, 1}), Catch::Contains("previous_of"));
}
