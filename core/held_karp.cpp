#include "core/held_karp.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <limits>

#include "core/error.hpp"

namespace uavroute {

namespace {

struct OneTree {
  Length weight;  // under the modified costs
  Eigen::VectorXd degree;
};

OneTree lightest_one_tree(std::size_t n, const CostFn& cost, const Eigen::VectorXd& pi) {
  auto modified = [&](VertexId a, VertexId b) { return cost(a, b) + pi[a] + pi[b]; };
  // Spanning tree on 1 .. n-1 (shift indices by one for Prim).
  const auto tree = prim_mst(n - 1, [&](VertexId a, VertexId b) { return modified(a + 1, b + 1); });
  OneTree t{tree.weight, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n))};
  for (const Edge& e : tree.edges) {
    t.degree[static_cast<Eigen::Index>(e.u + 1)] += 1;
    t.degree[static_cast<Eigen::Index>(e.v + 1)] += 1;
  }
  // The two cheapest edges at vertex 0.
  Length best1 = std::numeric_limits<Length>::infinity();
  Length best2 = best1;
  VertexId v1 = kNoVertex;
  VertexId v2 = kNoVertex;
  for (VertexId v = 1; v < n; ++v) {
    const Length w = modified(0, v);
    if (w < best1) {
      best2 = best1, v2 = v1;
      best1 = w, v1 = v;
    } else if (w < best2) {
      best2 = w, v2 = v;
    }
  }
  t.weight += best1 + best2;
  t.degree[0] = 2;
  t.degree[static_cast<Eigen::Index>(v1)] += 1;
  t.degree[static_cast<Eigen::Index>(v2)] += 1;
  return t;
}

}  // namespace

HeldKarpBound held_karp_bound(std::size_t n, const CostFn& cost, Length upper_bound,
                              int max_iterations) {
  HeldKarpBound out;
  if (n <= 1) return out;
  if (n == 2) {
    out.bound = 2.0 * cost(0, 1);
    out.tour_found = true;
    return out;
  }
  if (!(upper_bound >= 0.0)) {
    throw Error(Errc::invalid_argument, "upper_bound", "must be a tour length >= 0");
  }
  if (max_iterations <= 0) max_iterations = static_cast<int>(std::min<std::size_t>(1000, 20 * n));
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  out.pi.assign(n, 0.0);
  out.bound = -std::numeric_limits<Length>::infinity();
  double lambda = 2.0;
  const int period = static_cast<int>(std::clamp<std::size_t>(n / 2, 10, 100));
  int since_improvement = 0;
  for (int it = 0; it < max_iterations; ++it) {
    const OneTree t = lightest_one_tree(n, cost, pi);
    const Length w = t.weight - 2.0 * pi.sum();
    out.iterations = it + 1;
    if (w > out.bound + 1e-12 * std::max(1.0, std::abs(w))) {
      out.bound = w;
      out.pi.assign(pi.data(), pi.data() + pi.size());
      since_improvement = 0;
    } else if (++since_improvement >= period) {
      lambda /= 2.0;
      since_improvement = 0;
    }
    const Eigen::VectorXd g = t.degree.array() - 2.0;
    const double norm2 = g.squaredNorm();
    if (norm2 == 0.0) {  // the 1-tree is a tour: no tour is shorter
      out.tour_found = true;
      break;
    }
    if (lambda < 1e-6) break;
    const double gap = std::max(upper_bound - w, 1e-9 * std::max(1.0, upper_bound));
    pi += (lambda * gap / norm2) * g;
  }
  return out;
}

}  // namespace uavroute
