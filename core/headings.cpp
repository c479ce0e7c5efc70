#include "core/headings.hpp"

#include <limits>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace uavroute {

namespace {

// Follows the DP's back pointers from heading `best` at the last point, then
// flies the chosen headings: the plan both planners return.
void trace_and_fly(HeadingPlan& plan, const std::vector<std::vector<Angle>>& cand,
                   const std::vector<std::vector<std::size_t>>& from, std::size_t best,
                   const Pose& start, const std::vector<Point>& points, Point end, double radius) {
  const std::size_t n = points.size();
  plan.headings.assign(n, 0.0);
  for (std::size_t i = n; i-- > 0;) {
    plan.headings[i] = cand[i][best];
    best = from[i][best];
  }
  Pose pose = start;
  for (std::size_t i = 0; i < n; ++i) {
    const Pose goal{points[i].x, points[i].y, plan.headings[i]};
    plan.legs.push_back(dubins_shortest(pose, goal, radius));
    plan.length += plan.legs.back().length();
    pose = goal;
  }
  plan.legs.push_back(dubins_to_point(pose, end, radius));
  plan.length += plan.legs.back().length();
}

}  // namespace

HeadingPlan plan_headings(const Pose& start, const std::vector<Point>& points, Point end,
                          double radius, int k, const std::vector<std::vector<Angle>>& extra) {
  require_radius(radius, "turn_radius");
  if (k < 1) throw Error(Errc::invalid_argument, "k", "at least one heading per point");
  if (!extra.empty() && extra.size() != points.size()) {
    throw Error(Errc::invalid_argument, "extra", "one list per point");
  }
  const std::size_t n = points.size();
  HeadingPlan plan;
  if (n == 0) {
    const DubinsPath home = dubins_to_point(start, end, radius);
    plan.legs.push_back(home);
    plan.length = home.length();
    return plan;
  }
  // Candidate headings per layer.
  std::vector<std::vector<Angle>> cand(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < k; ++j)
      cand[i].push_back(kTwoPi * j / k);
    if (!extra.empty()) cand[i].insert(cand[i].end(), extra[i].begin(), extra[i].end());
  }
  const double inf = std::numeric_limits<double>::infinity();
  // cost[i][h]: the shortest flight from start to point i arriving with
  // cand[i][h]; from[i][h]: the heading index at point i-1 it came from.
  std::vector<std::vector<double>> cost(n);
  std::vector<std::vector<std::size_t>> from(n);
  for (std::size_t h = 0; h < cand[0].size(); ++h) {
    cost[0].push_back(dubins_distance(start, {points[0].x, points[0].y, cand[0][h]}, radius));
    from[0].push_back(0);
  }
  for (std::size_t i = 1; i < n; ++i) {
    cost[i].assign(cand[i].size(), inf);
    from[i].assign(cand[i].size(), 0);
    for (std::size_t g = 0; g < cand[i - 1].size(); ++g) {
      const Pose a{points[i - 1].x, points[i - 1].y, cand[i - 1][g]};
      const double base = cost[i - 1][g];
      for (std::size_t h = 0; h < cand[i].size(); ++h) {
        const double c = base + dubins_distance(a, {points[i].x, points[i].y, cand[i][h]}, radius);
        if (c < cost[i][h]) cost[i][h] = c, from[i][h] = g;
      }
    }
  }
  // The way home has a free heading.
  std::size_t best = 0;
  double best_cost = inf;
  for (std::size_t h = 0; h < cand[n - 1].size(); ++h) {
    const Pose a{points[n - 1].x, points[n - 1].y, cand[n - 1][h]};
    const double c = cost[n - 1][h] + dubins_to_point(a, end, radius).length();
    if (c < best_cost) best_cost = c, best = h;
  }
  trace_and_fly(plan, cand, from, best, start, points, end, radius);
  return plan;
}

std::size_t reusable_layers(const HeadingCache& c, const Pose& start,
                            const std::vector<Point>& points, double radius, int k) {
  std::size_t keep = 0;
  if (c.start == start && c.radius == radius && c.k == k) {
    while (keep < points.size() && keep < c.points.size() && c.points[keep] == points[keep])
      ++keep;
  }
  return keep;
}

HeadingPlan plan_headings_cached(const Pose& start, const std::vector<Point>& points, Point end,
                                 double radius, int k, HeadingCache& c) {
  require_radius(radius, "turn_radius");
  if (k < 1) throw Error(Errc::invalid_argument, "k", "at least one heading per point");
  const std::size_t n = points.size();
  const std::size_t keep = reusable_layers(c, start, points, radius, k);
  c.reused = keep;
  c.start = start;
  c.radius = radius;
  c.k = k;
  c.points = points;
  c.cand.resize(n);
  c.cost.resize(n);
  c.from.resize(n);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = keep; i < n; ++i) {
    c.cand[i].clear();
    for (int j = 0; j < k; ++j)
      c.cand[i].push_back(kTwoPi * j / k);
    c.cost[i].assign(c.cand[i].size(), inf);
    c.from[i].assign(c.cand[i].size(), 0);
    for (std::size_t h = 0; h < c.cand[i].size(); ++h) {
      const Pose goal{points[i].x, points[i].y, c.cand[i][h]};
      if (i == 0) {
        c.cost[0][h] = dubins_distance(start, goal, radius);
        continue;
      }
      for (std::size_t g = 0; g < c.cand[i - 1].size(); ++g) {
        const double v =
            c.cost[i - 1][g] +
            dubins_distance({points[i - 1].x, points[i - 1].y, c.cand[i - 1][g]}, goal, radius);
        if (v < c.cost[i][h]) c.cost[i][h] = v, c.from[i][h] = g;
      }
    }
  }
  HeadingPlan plan;
  if (n == 0) {
    plan.legs.push_back(dubins_to_point(start, end, radius));
    plan.length = plan.legs.back().length();
    return plan;
  }
  std::size_t best = 0;
  double best_cost = inf;
  for (std::size_t h = 0; h < c.cand[n - 1].size(); ++h) {
    const Pose a{points[n - 1].x, points[n - 1].y, c.cand[n - 1][h]};
    const double v = c.cost[n - 1][h] + dubins_to_point(a, end, radius).length();
    if (v < best_cost) best_cost = v, best = h;
  }
  trace_and_fly(plan, c.cand, c.from, best, start, points, end, radius);
  return plan;
}

}  // namespace uavroute
