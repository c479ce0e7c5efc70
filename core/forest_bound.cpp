#include "core/forest_bound.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/error.hpp"
#include "core/mst.hpp"
#include "core/nearest.hpp"
#include "core/subgradient.hpp"

namespace uavroute {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNoVia = static_cast<std::uint32_t>(-1);

double dist(const Point& a, const Point& b) {
  return std::sqrt(squared_distance(a, b));
}

// The position of (x, y) in [0, 2¹⁶)² along a Hilbert curve.
std::uint64_t hilbert(std::uint32_t x, std::uint32_t y) {
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) x = s - 1 - x, y = s - 1 - y;
      std::swap(x, y);
    }
  }
  return d;
}

// The tree's vertices: destinations 0 .. n-1, ends n .. n+m-1 (vehicle v's
// end is n + v), and the root n + m standing for every start. A root edge
// remembers the vehicle whose start it leaves from. Inside, vertices are
// numbered along a Hilbert curve through their points, so that a vertex's
// neighbours sit near it in memory (the spanning tree's inner loop is bound
// by memory access).
class ForestGraph {
 public:
  struct Arc {
    std::uint32_t to;
    std::uint32_t via;  // the vehicle of a root edge, else kNoVia
    double cost;
  };

  ForestGraph(const SearchInstance& inst, std::size_t k) : inst_(inst) {
    n_ = inst.destinations();
    m_ = inst.vehicles();
    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> edges;  // (a, b, via)
    const auto dest_edge = [&](std::uint32_t a, std::uint32_t b) {
      edges.emplace_back(std::min(a, b), std::max(a, b), kNoVia);
    };
    std::vector<Point> dests(inst.points().begin(),
                             inst.points().begin() + static_cast<std::ptrdiff_t>(n_));
    const auto near = nearest_neighbours(dests, k);
    for (std::uint32_t d = 0; d < n_; ++d) {
      for (std::uint32_t e : near[d])
        dest_edge(d, e);
    }
    if (n_ >= 3) {
      for (const Edge& e : delaunay_edges(dests))
        dest_edge(static_cast<std::uint32_t>(e.u), static_cast<std::uint32_t>(e.v));
    }
    const std::uint32_t root = root_vertex();
    for (std::uint32_t d = 0; d < n_; ++d) {
      for (std::uint32_t v : inst.near_vehicles(d)) {
        edges.emplace_back(d, root, v);                                     // start v – d
        edges.emplace_back(d, static_cast<std::uint32_t>(n_ + v), kNoVia);  // d – end v
      }
    }
    const PointGrid grid(dests);
    for (std::uint32_t v = 0; v < m_; ++v) {
      for (std::uint32_t d : grid.nearest(inst.vehicle(v).start.point(), k))
        edges.emplace_back(d, root, v);
      for (std::uint32_t d : grid.nearest(inst.vehicle(v).end, k))
        edges.emplace_back(d, static_cast<std::uint32_t>(n_ + v), kNoVia);
      edges.emplace_back(static_cast<std::uint32_t>(n_ + v), root, v);  // start v – end v
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const std::size_t nv = vertices();
    relabel();
    start_.assign(nv + 1, 0);
    for (const auto& [a, b, via] : edges)
      ++start_[label_[a] + 1], ++start_[label_[b] + 1];
    for (std::size_t i = 1; i <= nv; ++i)
      start_[i] += start_[i - 1];
    arcs_.resize(start_[nv]);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (const auto& [a, b, via] : edges) {
      const double c = dist(position(a, via), position(b, via));
      arcs_[fill[label_[a]]++] = {label_[b], via, c};
      arcs_[fill[label_[b]]++] = {label_[a], via, c};
    }
  }

  // label_[x]: the inner number of vertex x; node_of_[i]: the instance node
  // pricing inner vertex i (the root last, priced 0).
  void relabel() {
    const std::size_t nv = vertices();
    double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 1.0;
    for (std::uint32_t x = 0; x + 1 < nv; ++x) {
      const Point p = position(x, 0);
      if (x == 0) x0 = x1 = p.x, y0 = y1 = p.y;
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
      y1 = std::max(y1, p.y);
    }
    const double scale = 65535.0 / std::max({x1 - x0, y1 - y0, 1e-300});
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
    for (std::uint32_t x = 0; x + 1 < nv; ++x) {
      const Point p = position(x, 0);
      keyed.emplace_back(hilbert(static_cast<std::uint32_t>((p.x - x0) * scale),
                                 static_cast<std::uint32_t>((p.y - y0) * scale)),
                         x);
    }
    std::sort(keyed.begin(), keyed.end());
    label_.assign(nv, 0);
    node_of_.assign(nv, 0);
    for (std::uint32_t i = 0; i < keyed.size(); ++i) {
      label_[keyed[i].second] = i;
      node_of_[i] = node(keyed[i].second);
    }
    label_[nv - 1] = static_cast<std::uint32_t>(nv - 1);
    node_of_[nv - 1] = kNoVia;
  }

  std::size_t vertices() const { return n_ + m_ + 1; }
  std::uint32_t root_vertex() const { return static_cast<std::uint32_t>(n_ + m_); }
  std::size_t destinations() const { return n_; }
  std::size_t vehicles() const { return m_; }

  /// The point of a tree vertex (the root's is the start of vehicle `via`).
  Point position(std::uint32_t x, std::uint32_t via) const {
    if (x < n_) return inst_.point(x);
    if (x < n_ + m_) return inst_.vehicle(x - n_).end;
    return inst_.vehicle(via).start.point();
  }
  /// The node id (in the instance) whose π prices vertex x.
  std::uint32_t node(std::uint32_t x) const {
    return x < n_ ? x : inst_.end_node(x - static_cast<std::uint32_t>(n_));
  }

  /// w(π) on the candidate graph; g = degree − target per node. Prim from
  /// the root with an indexed binary heap (decrease-key): O(E + N log N).
  double evaluate(const std::vector<double>& pi, std::vector<double>& g) const {
    const std::size_t nv = vertices();
    const std::uint32_t root = static_cast<std::uint32_t>(nv - 1);  // inner numbering
    std::fill(g.begin(), g.end(), 0.0);
    price_.resize(nv);
    for (std::uint32_t x = 0; x + 1 < nv; ++x)
      price_[x] = pi[node_of_[x]];
    price_[root] = 0.0;
    key_.assign(nv, kInf);
    from_.assign(nv, root);
    via_.assign(nv, kNoVia);
    heap_.clear();
    where_.assign(nv, kAbsent);
    double weight = 0.0;
    std::uint32_t x = root;
    where_[root] = kJoined;
    for (std::size_t joined = 1;; ++joined) {
      for (std::size_t a = start_[x]; a < start_[x + 1]; ++a) {
        const Arc& arc = arcs_[a];
        if (where_[arc.to] == kJoined) continue;
        const double ps = arc.via == kNoVia ? 0.0 : pi[inst_.start_node(arc.via)];
        const double w = arc.cost + price_[x] + ps + price_[arc.to];
        if (w < key_[arc.to]) {
          key_[arc.to] = w, from_[arc.to] = x, via_[arc.to] = arc.via;
          heap_update(arc.to);
        }
      }
      if (joined == nv) break;
      if (heap_.empty()) {
        throw Error(Errc::infeasible, "destinations", "candidate graph not connected");
      }
      x = heap_pop();
      weight += key_[x];
      g[node_of_[x]] += 1.0;
      if (from_[x] != root) g[node_of_[from_[x]]] += 1.0;
      if (via_[x] != kNoVia) g[inst_.start_node(via_[x])] += 1.0;
    }
    return weight - subtract_targets(pi, g);
  }

  /// Σ target · π, and g -= target.
  double subtract_targets(const std::vector<double>& pi, std::vector<double>& g) const {
    double s = 0.0;
    for (std::uint32_t d = 0; d < n_; ++d)
      s += 2.0 * pi[d], g[d] -= 2.0;
    for (std::uint32_t v = 0; v < m_; ++v) {
      s += pi[inst_.start_node(v)] + pi[inst_.end_node(v)];
      g[inst_.start_node(v)] -= 1.0;
      g[inst_.end_node(v)] -= 1.0;
    }
    return s;
  }

 private:
  static constexpr std::uint32_t kAbsent = static_cast<std::uint32_t>(-1);
  static constexpr std::uint32_t kJoined = static_cast<std::uint32_t>(-2);

  // A binary min-heap of vertices by key_, where_[x] its slot.
  void heap_update(std::uint32_t x) const {
    std::size_t i = where_[x];
    if (i == kAbsent) {
      i = heap_.size();
      heap_.push_back(x);
    }
    while (i > 0) {
      const std::size_t up = (i - 1) / 2;
      if (key_[heap_[up]] <= key_[x]) break;
      heap_[i] = heap_[up];
      where_[heap_[i]] = static_cast<std::uint32_t>(i);
      i = up;
    }
    heap_[i] = x;
    where_[x] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t heap_pop() const {
    const std::uint32_t top = heap_[0];
    const std::uint32_t last = heap_.back();
    heap_.pop_back();
    where_[top] = kJoined;
    if (heap_.empty()) return top;
    std::size_t i = 0;
    const std::size_t size = heap_.size();
    for (;;) {
      std::size_t c = 2 * i + 1;
      if (c >= size) break;
      if (c + 1 < size && key_[heap_[c + 1]] < key_[heap_[c]]) ++c;
      if (key_[heap_[c]] >= key_[last]) break;
      heap_[i] = heap_[c];
      where_[heap_[i]] = static_cast<std::uint32_t>(i);
      i = c;
    }
    heap_[i] = last;
    where_[last] = static_cast<std::uint32_t>(i);
    return top;
  }

  const SearchInstance& inst_;
  std::size_t n_ = 0, m_ = 0;
  std::vector<std::size_t> start_;
  std::vector<Arc> arcs_;
  std::vector<std::uint32_t> label_, node_of_;
  // Scratch space of evaluate (one ascent runs on one thread).
  mutable std::vector<double> price_, key_;
  mutable std::vector<std::uint32_t> from_, via_, heap_, where_;
};

// A deadline that cuts the schedule short leaves the ascent in its first
// phase, far from converged; a shorter schedule that ends in time gives a
// better bound (5,000 destinations, 0.2 s: 0.2–4.9% below the full
// schedule's by the CPU share, against 4.9% in every run; docs/algorithms.md).
// One evaluation is timed and
// the period set so that the schedule (about four periods with the stall
// rule) fits the time left, never below 5. Only the bound depends on the
// clock, never a route.
void fit_period(const ForestGraph& graph, const std::vector<double>& pi0,
                const SearchBudget& budget, AscentSchedule& schedule) {
  const double left = budget.seconds_left();
  if (!std::isfinite(left)) return;
  std::vector<double> g(pi0.size(), 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  graph.evaluate(pi0, g);
  const double each = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!(each > 0.0)) return;
  const double affordable = left / each;
  if (affordable < 4.0 * schedule.period) {
    schedule.period = std::max(5, static_cast<int>(affordable / 4.0));
  }
}

}  // namespace

double forest_bound_at(const SearchInstance& inst, const std::vector<double>& pi) {
  const std::size_t n = inst.destinations(), m = inst.vehicles();
  if (m == 0) throw Error(Errc::invalid_argument, "vehicles", "the forest bound needs a vehicle");
  if (pi.size() != inst.nodes()) throw Error(Errc::invalid_argument, "pi", "one entry per node");
  for (double x : pi) {
    if (!std::isfinite(x)) throw Error(Errc::non_finite, "pi", "π must be finite");
  }
  // Dense Prim from the root over destinations and ends: key[x] is the
  // cheapest priced edge from the tree to x.
  const std::size_t nv = n + m;
  std::vector<double> key(nv, kInf);
  std::vector<std::uint32_t> open(nv);
  const auto pos = [&](std::uint32_t x) { return x < n ? inst.point(x) : inst.vehicle(x - n).end; };
  const auto price = [&](std::uint32_t x) { return x < n ? pi[x] : pi[inst.end_node(x - n)]; };
  for (std::uint32_t x = 0; x < nv; ++x) {
    open[x] = x;
    if (x < n) {
      for (std::uint32_t v = 0; v < m; ++v) {
        key[x] = std::min(
            key[x], dist(inst.vehicle(v).start.point(), pos(x)) + pi[inst.start_node(v)] + pi[x]);
      }
    } else {
      const std::uint32_t v = x - static_cast<std::uint32_t>(n);
      key[x] = dist(inst.vehicle(v).start.point(), pos(x)) + pi[inst.start_node(v)] + price(x);
    }
  }
  double weight = 0.0;
  std::vector<double> open_key(key);
  std::vector<Point> open_pos(nv);
  std::vector<double> open_price(nv);
  for (std::uint32_t x = 0; x < nv; ++x)
    open_pos[x] = pos(x), open_price[x] = price(x);
  std::size_t left = nv;
  while (left > 0) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < left; ++k) {
      if (open_key[k] < open_key[best]) best = k;
    }
    const std::uint32_t y = open[best];
    weight += open_key[best];
    const Point py = open_pos[best];
    const double qy = open_price[best];
    const bool y_end = y >= n;
    --left;
    open[best] = open[left], open_key[best] = open_key[left];
    open_pos[best] = open_pos[left], open_price[best] = open_price[left];
    for (std::size_t k = 0; k < left; ++k) {
      if (y_end && open[k] >= n) continue;  // no end–end edges
      const double c = dist(py, open_pos[k]) + qy + open_price[k];
      if (c < open_key[k]) open_key[k] = c;
    }
  }
  double s = 0.0;
  for (std::uint32_t d = 0; d < n; ++d)
    s += 2.0 * pi[d];
  for (std::uint32_t v = 0; v < m; ++v)
    s += pi[inst.start_node(v)] + pi[inst.end_node(v)];
  return weight - s;
}

ForestBound forest_bound(const SearchInstance& inst, const SearchBudget& budget,
                         const ForestBoundOptions& options) {
  if (inst.vehicles() == 0) {
    throw Error(Errc::invalid_argument, "vehicles", "the forest bound needs a vehicle");
  }
  ForestBound out;
  const std::size_t nodes = inst.nodes();
  const ForestGraph graph(inst, options.neighbours);
  std::vector<double> pi0(nodes, 0.0);
  if (options.warm.size() == nodes) {
    for (double x : options.warm) {
      if (!std::isfinite(x)) throw Error(Errc::non_finite, "warm", "π must be finite");
    }
    pi0 = options.warm;
  }
  AscentSchedule schedule;
  schedule.step = 0.05 * inst.scale();
  schedule.min_step = 1e-7 * inst.scale();
  // LKH's initial period is N/2 (at least 100). 50 for every size gives
  // bounds within 0.1% of that on TSPLIB's instances (pr1002: 0.91% below
  // the optimum against 0.89%) in a fifth of the iterations at 1,000 cities
  // and a tenth at 4,461 (measured; docs/algorithms.md).
  schedule.period = options.period > 0 ? options.period : 50;
  schedule.max_iterations = options.max_iterations;
  schedule.stall = options.stall;
  if (options.period <= 0) fit_period(graph, pi0, budget, schedule);
  const AscentResult r = subgradient_ascent(
      pi0,
      [&](const std::vector<double>& pi, std::vector<double>& g) { return graph.evaluate(pi, g); },
      schedule, budget);
  out.sparse = r.bound;
  out.pi = r.pi;
  out.iterations = r.iterations;
  if (graph.vertices() <= options.dense_limit) {
    const double dense = forest_bound_at(inst, r.pi);
    out.bound = std::max(0.0, dense - 1e-9 * std::abs(dense));
    out.optimal = r.optimal && dense >= r.bound - 1e-9 * std::abs(r.bound);
  }
  return out;
}

}  // namespace uavroute
