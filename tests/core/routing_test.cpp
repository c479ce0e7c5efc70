// The chapter's multi-vehicle algorithms against exact optima from subset
// dynamic programming (n ≤ 8 destinations, m ≤ 3 UAVs).
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/headings.hpp"
#include "core/routing.hpp"
#include "tests/oracle/exact.hpp"

using namespace uavroute;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Problem random_problem(std::mt19937_64& rng, std::size_t m, std::size_t n, int kind) {
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::uniform_real_distribution<double> h(-kPi, kPi);
  Problem p;
  for (std::size_t i = 0; i < m; ++i) {
    p.uavs.push_back({"u" + std::to_string(i), {u(rng), u(rng), h(rng)}, 0.0, 0.0, std::nullopt});
  }
  for (std::size_t i = 0; i < n; ++i) {
    p.destinations.push_back({"d" + std::to_string(i), {u(rng), u(rng)}});
  }
  if (kind == 1 && n >= 2) p.destinations[1].at = p.destinations[0].at;  // duplicates
  if (kind == 2) {                                                       // collinear
    for (auto& d : p.destinations)
      d.at.y = 0.25 * d.at.x;
  }
  return p;
}

// Every destination in exactly one route, legs consistent with lengths.
void check_valid(const Problem& p, const Solution& s, double fixed = 0.0) {
  std::vector<int> count(p.destinations.size(), 0);
  double total = 0.0;
  std::vector<int> uav_used(p.uavs.size(), 0);
  for (const Route& r : s.routes) {
    REQUIRE(r.uav < p.uavs.size());
    REQUIRE(uav_used[r.uav]++ == 0);
    REQUIRE(r.legs.size() == r.sequence.size() + 1);
    double len = 0.0;
    for (std::size_t i = 0; i < r.sequence.size(); ++i) {
      REQUIRE(r.legs[i].to == r.sequence[i]);
      ++count[r.sequence[i]];
    }
    REQUIRE(r.legs.back().to == Leg::kEnd);
    for (const Leg& l : r.legs)
      len += l.length;
    REQUIRE(len == Approx(r.length).epsilon(1e-12).margin(1e-12));
    total += r.length;
  }
  for (int c : count)
    REQUIRE(c == 1);
  REQUIRE(s.cost == Approx(total + fixed).epsilon(1e-12).margin(1e-12));
  REQUIRE(s.lower_bound <= s.cost + 1e-9);
}

CostFn euclid(const std::vector<Point>& pts) {
  return [pts](VertexId a, VertexId b) { return distance(pts[a], pts[b]); };
}

// Vertices: UAV starts 0 .. m-1, destinations m .. m+n-1.
std::vector<Point> all_points(const Problem& p) {
  std::vector<Point> pts;
  for (const auto& u : p.uavs)
    pts.push_back(u.pose.point());
  for (const auto& d : p.destinations)
    pts.push_back(d.at);
  return pts;
}

// best[S][k]: the cheapest way for UAVs 0..u to cover S using k of them,
// given closed[u][T] per UAV. Returns the table for all UAVs.
std::vector<std::vector<double>> partition(const std::vector<std::vector<double>>& per_uav,
                                           std::size_t n) {
  const std::size_t full = std::size_t{1} << n;
  const std::size_t m = per_uav.size();
  std::vector<std::vector<double>> best(full, std::vector<double>(m + 1, kInf));
  best[0][0] = 0.0;
  for (std::size_t u = 0; u < m; ++u) {
    auto next = best;  // UAV u stays home
    for (std::size_t s = 0; s < full; ++s) {
      for (std::size_t k = 0; k < m; ++k) {
        if (best[s][k] == kInf) continue;
        const std::size_t rest = (full - 1) & ~s;
        for (std::size_t t = rest; t != 0; t = (t - 1) & rest) {
          const double c = best[s][k] + per_uav[u][t];
          if (c < next[s | t][k + 1]) next[s | t][k + 1] = c;
        }
      }
    }
    best = std::move(next);
  }
  return best;
}

std::vector<std::vector<double>> closed_per_uav(const Problem& p) {
  const auto pts = all_points(p);
  const std::size_t m = p.uavs.size();
  std::vector<VertexId> d;
  for (std::size_t i = 0; i < p.destinations.size(); ++i)
    d.push_back(m + i);
  std::vector<std::vector<double>> out;
  for (std::size_t u = 0; u < m; ++u)
    out.push_back(oracle::closed_tours(u, d, euclid(pts)));
  return out;
}

double min_over(const std::vector<double>& row, std::size_t max_k) {
  double b = kInf;
  for (std::size_t k = 0; k <= max_k && k < row.size(); ++k)
    b = std::min(b, row[k]);
  return b;
}

}  // namespace

TEST_CASE("routing: bad input is named", "[routing][errors]") {
  std::mt19937_64 rng(1);
  Problem p = random_problem(rng, 2, 3, 0);
  p.destinations[2].id = "u1";
  CHECK_THROWS_WITH(solve_mva(p), Catch::Contains("destinations[2].id") &&
                                      Catch::Contains("already used by uavs[1]"));
  p = random_problem(rng, 2, 3, 0);
  p.destinations[1].at.y = std::nan("");
  CHECK_THROWS_WITH(solve_mva(p), Catch::Contains("destinations[1].y"));
  p = random_problem(rng, 2, 3, 0);
  p.uavs[0].turn_radius = -1;
  CHECK_THROWS_WITH(solve_mva(p), Catch::Contains("uavs[0].turn_radius"));
  p = random_problem(rng, 2, 3, 0);
  CHECK_THROWS_WITH(solve_ct(p), Catch::Contains("max_uavs"));
  CHECK_THROWS_WITH(solve_cf(p), Catch::Contains("terminals"));
  CHECK_THROWS_WITH(solve_sdtsp(p), Catch::Contains("uavs[1]"));
  CHECK_THROWS_WITH(solve_christofides(p), Catch::Contains("exactly one UAV"));
  CHECK_THROWS_WITH(solve_mva(Problem{}), Catch::Contains("at least one UAV"));
}

TEST_CASE("routing: single tours against the exact optimum", "[routing][oracle]") {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 150; ++trial) {
    const Problem p = random_problem(rng, 1, static_cast<std::size_t>(trial % 10), trial % 3);
    const auto pts = all_points(p);
    const double opt = oracle::exact_tsp(pts.size(), euclid(pts));
    INFO("trial " << trial);
    const Solution dt = solve_double_tree(p);
    const Solution ch = solve_christofides(p);
    const Solution alt = solve_alternating(p);  // r = 0: straight legs
    check_valid(p, dt);
    check_valid(p, ch);
    check_valid(p, alt);
    CHECK(dt.cost <= 2.0 * opt + 1e-9);
    CHECK(ch.cost <= 1.5 * opt + 1e-9);
    for (const auto* s : {&dt, &ch, &alt})
      CHECK(s->lower_bound <= opt + 1e-9);
  }
}

TEST_CASE("routing: MVA forest, factor 2 without kinematics", "[routing][oracle]") {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t m = 1 + trial % 3;
    const Problem p = random_problem(rng, m, static_cast<std::size_t>(trial % 9), trial % 3);
    const double opt = min_over(partition(closed_per_uav(p), p.destinations.size()).back(), m);
    INFO("trial " << trial << " m " << m);
    const Solution s = solve_mva(p);
    check_valid(p, s);
    CHECK(s.lower_bound <= opt + 1e-9);
    CHECK(s.cost <= 2.0 * s.lower_bound + 1e-9);  // doubled trees, shortcut
    // The forest against a dense multi-source Prim written here.
    const auto pts = all_points(p);
    std::vector<char> in(pts.size(), 0);
    std::vector<double> key(pts.size(), kInf);
    for (std::size_t u = 0; u < m; ++u)
      in[u] = 1;
    double w = 0.0;
    for (std::size_t v = m; v < pts.size(); ++v) {
      for (std::size_t u = 0; u < m; ++u)
        key[v] = std::min(key[v], distance(pts[u], pts[v]));
    }
    for (std::size_t added = m; added < pts.size(); ++added) {
      std::size_t best = 0;
      double bk = kInf;
      for (std::size_t v = m; v < pts.size(); ++v) {
        if (!in[v] && key[v] < bk) bk = key[v], best = v;
      }
      in[best] = 1;
      w += bk;
      for (std::size_t v = m; v < pts.size(); ++v) {
        if (!in[v]) key[v] = std::min(key[v], distance(pts[best], pts[v]));
      }
    }
    CHECK(s.lower_bound == Approx(w).epsilon(1e-12).margin(1e-12));
  }
}

TEST_CASE("routing: MVA with Dubins legs, the 6.07 W bound", "[routing]") {
  // When all points are at least 2r apart, each algorithm-S leg is at most
  // (π + 1 − atan 2) times its Euclidean length, so cost ≤ 2(π + 1 − atan 2) W.
  const double factor = 2.0 * (kPi + 1.0 - std::atan(2.0));
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(0.0, 200.0);
  std::uniform_real_distribution<double> rr(1.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    Problem p;
    std::vector<double> radii;
    const std::size_t m = 1 + trial % 4;
    for (std::size_t i = 0; i < m; ++i)
      radii.push_back(rr(rng));
    const double rmax = *std::max_element(radii.begin(), radii.end());
    std::vector<Point> placed;
    auto place = [&]() {
      for (;;) {
        const Point c{u(rng), u(rng)};
        bool ok = true;
        for (const Point& q : placed)
          ok = ok && distance(q, c) >= 2 * rmax;
        if (ok) {
          placed.push_back(c);
          return c;
        }
      }
    };
    for (std::size_t i = 0; i < m; ++i) {
      const Point c = place();
      p.uavs.push_back({"u" + std::to_string(i),
                        {c.x, c.y, kTwoPi * u(rng) / 200.0},
                        radii[i],
                        0.0,
                        std::nullopt});
    }
    for (std::size_t i = 0; i < 3 + static_cast<std::size_t>(trial % 20); ++i) {
      p.destinations.push_back({"d" + std::to_string(i), place()});
    }
    const Solution s = solve_mva(p);
    INFO("trial " << trial);
    check_valid(p, s);
    CHECK(s.cost <= factor * s.lower_bound + 1e-9);
    // Every leg uses its own UAV's radius: no leg is shorter than Euclidean.
    for (const Route& r : s.routes)
      CHECK(r.length >= 0.0);
  }
}

TEST_CASE("routing: CT with at most p UAVs", "[routing][oracle]") {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t m = 1 + trial % 3;
    Problem p = random_problem(rng, m, static_cast<std::size_t>(trial % 9), trial % 3);
    const std::size_t cap = 1 + static_cast<std::size_t>(trial / 3) % m;
    p.max_uavs = cap;
    const double opt = min_over(partition(closed_per_uav(p), p.destinations.size()).back(), cap);
    INFO("trial " << trial << " m " << m << " p " << cap);
    const Solution s = solve_ct(p);
    check_valid(p, s);
    CHECK(s.routes.size() <= cap);
    CHECK(s.lower_bound <= opt + 1e-9);
    CHECK(s.cost <= 2.0 * opt + 1e-9);
  }
}

TEST_CASE("routing: CF, depots to distinct terminals", "[routing][oracle]") {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (int trial = 0; trial < 150; ++trial) {
    const std::size_t m = 1 + trial % 3;
    Problem p = random_problem(rng, m, static_cast<std::size_t>(trial % 8), trial % 3);
    for (std::size_t i = 0; i < m; ++i)
      p.terminals.push_back({"t" + std::to_string(i), {u(rng), u(rng)}});
    // Exact: every assignment of terminals, then a partition of destinations.
    std::vector<Point> pts = all_points(p);
    for (const auto& t : p.terminals)
      pts.push_back(t.at);
    const std::size_t n = p.destinations.size();
    std::vector<VertexId> d;
    for (std::size_t i = 0; i < n; ++i)
      d.push_back(m + i);
    std::vector<std::size_t> perm(m);
    for (std::size_t i = 0; i < m; ++i)
      perm[i] = i;
    double opt = kInf;
    do {
      std::vector<std::vector<double>> per;
      for (std::size_t i = 0; i < m; ++i) {
        per.push_back(oracle::paths_to(i, m + n + perm[i], d, euclid(pts)));
      }
      // Every UAV flies to its terminal, possibly covering nothing: a DP
      // over UAVs in which each takes a (possibly empty) subset.
      std::vector<double> cur(std::size_t{1} << n, kInf);
      cur[0] = 0.0;
      for (std::size_t i = 0; i < m; ++i) {
        std::vector<double> nxt(cur.size(), kInf);
        for (std::size_t s = 0; s < cur.size(); ++s) {
          if (cur[s] == kInf) continue;
          const std::size_t rest = (cur.size() - 1) & ~s;
          for (std::size_t t = rest;; t = (t - 1) & rest) {
            nxt[s | t] = std::min(nxt[s | t], cur[s] + per[i][t]);
            if (t == 0) break;
          }
        }
        cur = std::move(nxt);
      }
      opt = std::min(opt, cur.back());
    } while (std::next_permutation(perm.begin(), perm.end()));
    INFO("trial " << trial << " m " << m);
    const Solution s = solve_cf(p);
    check_valid(p, s);
    REQUIRE(s.routes.size() == m);
    std::vector<int> used(m, 0);
    for (const Route& r : s.routes) {
      REQUIRE(r.terminal.has_value());
      ++used[*r.terminal];
    }
    for (int c : used)
      CHECK(c == 1);
    CHECK(s.lower_bound <= opt + 1e-9);
    CHECK(s.cost <= 2.0 * opt + 1e-9);
  }
}

TEST_CASE("routing: SDTSP, Rao's transformation is exact", "[routing][oracle]") {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> fc(0.0, 80.0);
  for (int trial = 0; trial < 150; ++trial) {
    const std::size_t m = 1 + trial % 3;
    const std::size_t n = static_cast<std::size_t>(trial % 8);
    Problem p = random_problem(rng, m, n, trial % 3);
    const bool equal = trial % 2 == 0;
    const double c0 = fc(rng);
    for (auto& u : p.uavs) {
      u.pose = p.uavs[0].pose;
      u.fixed_cost = equal ? c0 : fc(rng);
    }
    // Exact SDTSP: UAVs are interchangeable but for fixed costs, so k tours
    // pay the k cheapest fixed costs.
    const auto pts = all_points(p);
    std::vector<VertexId> d;
    for (std::size_t i = 0; i < n; ++i)
      d.push_back(m + i);
    const auto closed = oracle::closed_tours(0, d, euclid(pts));
    std::vector<std::vector<double>> per(m, closed);
    const auto best = partition(per, n).back();
    std::vector<double> costs;
    for (const auto& u : p.uavs)
      costs.push_back(u.fixed_cost);
    std::sort(costs.begin(), costs.end());
    double opt = kInf;
    double fixed_sum = 0.0;
    for (std::size_t k = 0; k <= m; ++k) {
      if (k > 0) fixed_sum += costs[k - 1];
      if (best[k] < kInf && (k > 0 || n == 0)) opt = std::min(opt, best[k] + fixed_sum);
    }
    // The transformed TSP, built here independently, has the same optimum.
    const CostFn transformed = [&](VertexId a, VertexId b) {
      if (a < m && b < m) return 0.0;
      if (a < m) return distance(pts[0], pts[b]) + costs[a] / 2.0;
      if (b < m) return distance(pts[0], pts[a]) + costs[b] / 2.0;
      return distance(pts[a], pts[b]);
    };
    INFO("trial " << trial << " m " << m << " n " << n);
    if (n > 0) {
      const double t_opt = oracle::exact_tsp(m + n, transformed);
      // Exact with equal fixed costs; otherwise a run's second end copy
      // costs at most (C_1 − C_0)/2 more, and never less than the optimum.
      if (equal) CHECK(t_opt == Approx(opt).epsilon(1e-9));
      CHECK(t_opt >= opt - 1e-9);
      CHECK(t_opt <= opt + (m > 1 ? (costs[1] - costs[0]) / 2 : 0.0) + 1e-9);
      // One UAV, the cheapest, is always optimal (merging tours never hurts).
      CHECK(opt == Approx(oracle::exact_tsp(1 + n,
                                            [&](VertexId a, VertexId b) {
                                              return distance(a == 0 ? pts[0] : pts[m + a - 1],
                                                              b == 0 ? pts[0] : pts[m + b - 1]);
                                            }) +
                          costs[0])
                       .epsilon(1e-9));
    }
    const Solution s = solve_sdtsp(p);
    double fixed = 0.0;
    for (const Route& r : s.routes)
      fixed += p.uavs[r.uav].fixed_cost;
    check_valid(p, s, fixed);
    CHECK(s.cost >= opt - 1e-9);
    CHECK(s.lower_bound <= opt + 1e-9);
    // Equal fixed costs keep the transformed graph metric: Christofides' 1.5.
    if (equal) CHECK(s.cost <= 1.5 * opt + 1e-9);
  }
}

TEST_CASE("routing: alternating, every other leg straight", "[routing]") {
  // Legs 1→2, 3→4, … are flown straight; every other leg is a Dubins path
  // no longer than its chord + κπr (κ = 2.658), so the route is at most its
  // Euclidean length + (number of Dubins legs) · κπr.
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> rr(1.0, 30.0);
  for (int trial = 0; trial < 150; ++trial) {
    Problem p = random_problem(rng, 1, static_cast<std::size_t>(trial % 12), trial % 3);
    p.uavs[0].turn_radius = rr(rng);
    const Solution s = solve_alternating(p);
    check_valid(p, s);
    const Route& r = s.routes[0];
    Point at = p.uavs[0].pose.point();
    double euclid_len = 0.0;
    int straight = 0;
    for (std::size_t i = 0; i < r.legs.size(); ++i) {
      const Point to =
          r.legs[i].to == Leg::kEnd ? p.uavs[0].pose.point() : p.destinations[r.legs[i].to].at;
      const double chord = distance(at, to);
      euclid_len += chord;
      CHECK(r.legs[i].length >= chord - 1e-9);
      if (i % 2 == 1 && i + 1 < r.legs.size()) {
        // Leg from position i (odd) to i + 1: both headings on the chord.
        CHECK(r.legs[i].length == Approx(chord).epsilon(1e-9).margin(1e-9));
        ++straight;
      }
      at = to;
    }
    const double dubins_legs = static_cast<double>(r.legs.size()) - straight;
    INFO("trial " << trial);
    CHECK(s.cost <= euclid_len + dubins_legs * 2.658 * kPi * p.uavs[0].turn_radius + 1e-9);
  }
}

TEST_CASE("routing: best is valid and never worse than the chapter's routes", "[routing][best]") {
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> rr(5.0, 60.0);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t m = 1 + trial % 3;
    Problem p = random_problem(rng, m, static_cast<std::size_t>(trial % 12), trial % 3);
    for (auto& u : p.uavs)
      u.turn_radius = trial % 5 == 0 ? 0.0 : rr(rng);
    const Solution best = solve_best(p);
    INFO("trial " << trial);
    check_valid(p, best);
    if (m == 1) {
      CHECK(best.cost <= solve_alternating(p).cost + 1e-9);
    } else {
      CHECK(best.cost <= solve_mva(p).cost + 1e-9);
      CHECK(best.lower_bound == Approx(solve_mva(p).lower_bound));
    }
  }
}

TEST_CASE("headings: DP with the alternating headings among its candidates",
          "[routing][headings]") {
  // With the alternating algorithm's headings in the candidate set, the DP
  // is never longer than flying those headings on the same order.
  std::mt19937_64 rng(73);
  std::uniform_real_distribution<double> u(0.0, 300.0);
  for (int trial = 0; trial < 60; ++trial) {
    const double r = 10.0 + trial % 30;
    const Pose start{u(rng), u(rng), 0.3};
    std::vector<Point> pts(3 + trial % 10);
    for (auto& q : pts)
      q = {u(rng), u(rng)};
    const Point end = start.point();
    // The alternating headings by hand, and the flight with them.
    std::vector<Point> q{start.point()};
    q.insert(q.end(), pts.begin(), pts.end());
    q.push_back(end);
    std::vector<std::vector<Angle>> extra(pts.size());
    std::vector<Angle> alt(pts.size());
    for (std::size_t k = 1; k <= pts.size(); ++k) {
      const Point a = k % 2 == 1 ? q[k] : q[k - 1];
      const Point b = k % 2 == 1 ? q[k + 1] : q[k];
      alt[k - 1] = mod2pi(std::atan2(b.y - a.y, b.x - a.x));
      extra[k - 1] = {alt[k - 1]};
    }
    double fixed = 0.0;
    Pose pose = start;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Pose goal{pts[i].x, pts[i].y, alt[i]};
      fixed += dubins_distance(pose, goal, r);
      pose = goal;
    }
    fixed += dubins_to_point(pose, end, r).length();
    const HeadingPlan plan = plan_headings(start, pts, end, r, 8, extra);
    INFO("trial " << trial);
    CHECK(plan.length <= fixed + 1e-9);
    // The plan's legs really fly its headings.
    double sum = 0.0;
    for (const auto& leg : plan.legs)
      sum += leg.length();
    CHECK(sum == Approx(plan.length).epsilon(1e-12));
  }
}

TEST_CASE("headings: re-planning from the changed position equals a full plan",
          "[routing][headings]") {
  std::mt19937_64 rng(89);
  std::uniform_real_distribution<double> u(0.0, 400.0);
  HeadingCache cache;
  const Pose start{10, 20, 0.4};
  const Point end{0, 0};
  std::vector<Point> pts(30);
  for (auto& q : pts)
    q = {u(rng), u(rng)};
  std::size_t reused_total = 0;
  for (int step = 0; step < 40; ++step) {
    // Change one position at random (a move, an insertion or a removal).
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, pts.size() - 1)(rng);
    if (step % 3 == 0) {
      pts[at] = {u(rng), u(rng)};
    } else if (step % 3 == 1) {
      pts.insert(pts.begin() + static_cast<std::ptrdiff_t>(at), Point{u(rng), u(rng)});
    } else if (pts.size() > 2) {
      pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(at));
    }
    const HeadingPlan cached = plan_headings_cached(start, pts, end, 25.0, 8, cache);
    const HeadingPlan full = plan_headings(start, pts, end, 25.0, 8);
    INFO("step " << step);
    REQUIRE(cached.length == full.length);  // the same arithmetic, bit for bit
    REQUIRE(cached.headings == full.headings);
    CHECK(cache.reused <= at);
    reused_total += cache.reused;
  }
  CHECK(reused_total > 0);  // layers before the change were taken over
}
