#include "core/local_search.hpp"

#include <algorithm>
#include <chrono>
#include <deque>

#include "core/geometry.hpp"

namespace uavroute {

namespace {

std::vector<std::vector<VertexId>> neighbour_lists(const std::vector<Point>& pts, std::size_t k) {
  const std::size_t n = pts.size();
  std::vector<std::vector<VertexId>> nb(n);
  if (n <= 5000) {
    std::vector<std::pair<double, VertexId>> d;
    for (VertexId i = 0; i < n; ++i) {
      d.clear();
      for (VertexId j = 0; j < n; ++j) {
        if (j != i) d.emplace_back(squared_distance(pts[i], pts[j]), j);
      }
      const std::size_t keep = std::min(k, d.size());
      std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(keep), d.end());
      for (std::size_t t = 0; t < keep; ++t)
        nb[i].push_back(d[t].second);
    }
  } else {
    for (const Edge& e : delaunay_edges(pts)) {
      nb[e.u].push_back(e.v);
      nb[e.v].push_back(e.u);
    }
  }
  return nb;
}

// The search on a cyclic order (closed: rotations and mirror images are the
// same tour; the start is rotated back to the front at the end) or a path
// with fixed ends.
class Search {
 public:
  Search(const std::vector<Point>& pts, Tour& t, bool closed, const LocalSearchOptions& o)
      : p_(pts), t_(t), closed_(closed), n_(t.size()), pos_(pts.size()), opt_(o) {
    reindex();
    nb_ = neighbour_lists(pts, o.neighbours);
  }

  void run() {
    if (n_ < 5) return;
    const auto start = std::chrono::steady_clock::now();
    std::vector<char> queued(p_.size(), 0);
    std::deque<VertexId> queue;
    for (std::size_t i : opt_.first) {
      if (i < n_ && !queued[t_[i]]) queued[t_[i]] = 1, queue.push_back(t_[i]);
    }
    for (VertexId v : t_) {
      if (!queued[v]) queued[v] = 1, queue.push_back(v);
    }
    std::size_t steps = 0;
    while (!queue.empty()) {
      if ((++steps & 63) == 0 &&
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count() > opt_.time_limit_ms) {
        return;
      }
      const VertexId a = queue.front();
      queue.pop_front();
      queued[a] = 0;
      touched_.clear();
      if (two_opt(a) || or_opt(a)) {
        touched_.push_back(a);
        for (VertexId v : touched_) {
          if (!queued[v]) queued[v] = 1, queue.push_back(v);
        }
      }
    }
  }

 private:
  double d(VertexId a, VertexId b) const { return distance(p_[a], p_[b]); }
  void reindex() {
    for (std::size_t i = 0; i < n_; ++i)
      pos_[t_[i]] = i;
  }
  // Reverses positions from..to (from ≤ to), or for a closed tour the
  // complement when that is shorter (the same tour, mirrored).
  void reverse(std::size_t from, std::size_t to) {
    if (closed_ && 2 * (to - from + 1) > n_) {
      // The complement: to+1 .. from-1, cyclically.
      const std::size_t len = n_ - (to - from + 1);
      for (std::size_t k = 0; k < len / 2; ++k) {
        const std::size_t x = (to + 1 + k) % n_;
        const std::size_t y = (from + n_ - 1 - k) % n_;
        std::swap(t_[x], t_[y]);
        pos_[t_[x]] = x;
        pos_[t_[y]] = y;
      }
      return;
    }
    for (; from < to; ++from, --to) {
      std::swap(t_[from], t_[to]);
      pos_[t_[from]] = from;
      pos_[t_[to]] = to;
    }
  }
  bool has_succ(std::size_t i) const { return closed_ || i + 1 < n_; }
  bool has_pred(std::size_t i) const { return closed_ || i > 0; }
  VertexId succ(std::size_t i) const { return t_[(i + 1) % n_]; }
  VertexId pred(std::size_t i) const { return t_[(i + n_ - 1) % n_]; }

  // 2-opt: new edge (a, c) for a neighbour c, closing with the edges after
  // (or before) a and c.
  bool two_opt(VertexId a) {
    for (int dir = 0; dir < 2; ++dir) {
      const std::size_t i = pos_[a];
      if (dir == 0 ? !has_succ(i) : !has_pred(i)) continue;
      const VertexId an = dir == 0 ? succ(i) : pred(i);
      const double old1 = d(a, an);
      for (VertexId c : nb_[a]) {
        const double new1 = d(a, c);
        if (new1 >= old1) break;  // nearest first: no later c can gain
        const std::size_t j = pos_[c];
        if (dir == 0 ? !has_succ(j) : !has_pred(j)) continue;
        const VertexId cn = dir == 0 ? succ(j) : pred(j);
        if (c == an || cn == a) continue;
        const double delta = new1 + d(an, cn) - old1 - d(c, cn);
        if (delta >= -1e-10) continue;
        // dir 0: edges (t[i], t[i+1]) and (t[j], t[j+1]): reverse the part
        // strictly between them, t[min+1 .. max]. dir 1: edges (t[i-1], t[i])
        // and (t[j-1], t[j]): reverse t[min .. max-1].
        const std::size_t lo = std::min(i, j), hi = std::max(i, j);
        if (dir == 0) {
          reverse(lo + 1, hi);
        } else {
          if (lo == 0 && !closed_) continue;
          reverse(lo, hi - 1);
        }
        touched_ = {a, an, c, cn};
        return true;
      }
    }
    return false;
  }

  // Or-opt: move the segment of 1 to 3 vertices starting at a between a
  // neighbour c and the vertex after it, as it is or reversed.
  bool or_opt(VertexId a) {
    for (std::size_t len = 1; len <= 3 && len + 3 <= n_; ++len) {
      if (closed_) {
        // Rotate so that the segment starts at position 1 (its predecessor
        // at 0): then no index wraps. The tour is the same cycle.
        const std::size_t s0 = pos_[a];
        std::rotate(t_.begin(), t_.begin() + static_cast<std::ptrdiff_t>((s0 + n_ - 1) % n_),
                    t_.end());
        reindex();
      }
      const std::size_t s = pos_[a], e = s + len - 1;
      if (s == 0 || e + 1 >= n_) continue;  // a path's fixed ends never move
      const VertexId p = t_[s - 1], first = t_[s], last = t_[e], q = t_[e + 1];
      const double removed = d(p, first) + d(last, q) - d(p, q);
      for (VertexId c : nb_[a]) {
        const std::size_t j = pos_[c];
        if (j + 1 >= n_ || (j + 1 >= s && j <= e))
          continue;  // needs an edge (c, next) off the segment
        const VertexId v = t_[j + 1];
        const double plain = d(c, first) + d(last, v) - d(c, v);
        const double flipped = d(c, last) + d(first, v) - d(c, v);
        if (std::min(plain, flipped) - removed >= -1e-10) continue;
        std::vector<VertexId> seg(t_.begin() + static_cast<std::ptrdiff_t>(s),
                                  t_.begin() + static_cast<std::ptrdiff_t>(e + 1));
        if (flipped < plain) std::reverse(seg.begin(), seg.end());
        t_.erase(t_.begin() + static_cast<std::ptrdiff_t>(s),
                 t_.begin() + static_cast<std::ptrdiff_t>(e + 1));
        const std::size_t where = (j < s ? j : j - len) + 1;
        t_.insert(t_.begin() + static_cast<std::ptrdiff_t>(where), seg.begin(), seg.end());
        reindex();
        touched_ = {p, q, c, v, first, last};
        return true;
      }
    }
    return false;
  }

  const std::vector<Point>& p_;
  Tour& t_;
  bool closed_;
  std::size_t n_;
  std::vector<std::size_t> pos_;
  std::vector<std::vector<VertexId>> nb_;
  LocalSearchOptions opt_;
  std::vector<VertexId> touched_;
};

}  // namespace

Tour improve_tour(const std::vector<Point>& points, Tour tour, const LocalSearchOptions& options) {
  if (tour.empty()) return tour;
  const VertexId start = tour.front();
  Search(points, tour, true, options).run();
  std::rotate(tour.begin(), std::find(tour.begin(), tour.end(), start), tour.end());
  return tour;
}

Tour improve_path(const std::vector<Point>& points, Tour path, const LocalSearchOptions& options) {
  Search(points, path, false, options).run();
  return path;
}

}  // namespace uavroute

namespace uavroute {

std::vector<std::size_t> improve_order(Point start, const std::vector<Point>& stops, Point end,
                                       const LocalSearchOptions& options) {
  std::vector<Point> pts{start};
  pts.insert(pts.end(), stops.begin(), stops.end());
  pts.push_back(end);
  Tour path(pts.size());
  for (std::size_t i = 0; i < path.size(); ++i)
    path[i] = i;
  path = improve_path(pts, path, options);
  std::vector<std::size_t> order;
  for (std::size_t i = 1; i + 1 < path.size(); ++i)
    order.push_back(path[i] - 1);
  return order;
}

Length free_heading_flight(const Pose& start, const std::vector<Point>& stops,
                           const std::vector<std::size_t>& order, Point end, double radius) {
  Pose pose = start;
  Length total = 0.0;
  auto fly = [&](Point target) {
    const DubinsPath p = dubins_to_point(pose, target, radius);
    total += p.length();
    pose = {target.x, target.y, p.end().heading};
  };
  for (std::size_t i : order)
    fly(stops[i]);
  fly(end);
  return total;
}

std::vector<std::size_t> improve_order_dubins(const Pose& start, const std::vector<Point>& stops,
                                              Point end, double radius,
                                              const LocalSearchOptions& options) {
  const std::size_t n = stops.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[i] = i;
  if (n < 2) return order;
  const auto t0 = std::chrono::steady_clock::now();
  const auto nb = neighbour_lists(stops, std::min<std::size_t>(options.neighbours, 6));
  double best = free_heading_flight(start, stops, order, end, radius);
  bool improved = true;
  while (improved) {
    improved = false;
    for (std::size_t s = 0; s < n && !improved; ++s) {
      const std::size_t i =
          static_cast<std::size_t>(std::find(order.begin(), order.end(), s) - order.begin());
      for (std::size_t w : nb[s]) {
        const std::size_t j =
            static_cast<std::size_t>(std::find(order.begin(), order.end(), w) - order.begin());
        for (const std::size_t target : {j, j + 1}) {  // before or after its neighbour
          if (target == i || target == i + 1) continue;
          if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                  .count() > options.time_limit_ms) {
            return order;
          }
          std::vector<std::size_t> trial = order;
          trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(i));
          const std::size_t at = target > i ? target - 1 : target;
          trial.insert(trial.begin() + static_cast<std::ptrdiff_t>(at), s);
          const double len = free_heading_flight(start, stops, trial, end, radius);
          if (len < best - 1e-9 * best) {
            best = len;
            order = std::move(trial);
            improved = true;
            break;
          }
        }
        if (improved) break;
      }
    }
  }
  return order;
}

std::vector<std::vector<std::size_t>> relocate_between_routes(
    const std::vector<Point>& points, const std::vector<Point>& starts,
    const std::vector<Point>& ends, std::vector<std::vector<std::size_t>> routes,
    const LocalSearchOptions& options) {
  const std::size_t m = routes.size();
  if (m < 2 || points.empty()) return routes;
  const auto start_time = std::chrono::steady_clock::now();
  const auto nb = neighbour_lists(points, options.neighbours);
  std::vector<std::size_t> route_of(points.size(), m), index_of(points.size(), 0);
  auto reindex = [&](std::size_t r) {
    for (std::size_t i = 0; i < routes[r].size(); ++i) {
      route_of[routes[r][i]] = r;
      index_of[routes[r][i]] = i;
    }
  };
  for (std::size_t r = 0; r < m; ++r)
    reindex(r);
  // The point before / after position i of route r (its start or end at the ends).
  auto before = [&](std::size_t r, std::size_t i) {
    return i == 0 ? starts[r] : points[routes[r][i - 1]];
  };
  auto after = [&](std::size_t r, std::size_t i) {
    return i + 1 >= routes[r].size() ? ends[r] : points[routes[r][i + 1]];
  };
  bool improved = true;
  while (improved) {
    improved = false;
    for (std::size_t v = 0; v < points.size(); ++v) {
      if (route_of[v] == m) continue;  // not in any route
      if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_time)
              .count() > options.time_limit_ms) {
        return routes;
      }
      const std::size_t a = route_of[v], i = index_of[v];
      const Point p = before(a, i), q = after(a, i), x = points[v];
      const double gain = distance(p, x) + distance(x, q) - distance(p, q);
      double best = gain - 1e-9;
      std::size_t best_route = m, best_pos = 0;
      for (std::size_t w : nb[v]) {
        const std::size_t b = route_of[w];
        if (b == a || b == m) continue;
        const std::size_t j = index_of[w];
        // Between w and what follows it, or between what precedes it and w.
        const double c1 =
            distance(points[w], x) + distance(x, after(b, j)) - distance(points[w], after(b, j));
        if (c1 < best) best = c1, best_route = b, best_pos = j + 1;
        const double c2 =
            distance(before(b, j), x) + distance(x, points[w]) - distance(before(b, j), points[w]);
        if (c2 < best) best = c2, best_route = b, best_pos = j;
      }
      if (best_route == m) {
        // Exchange: v and a neighbour w of another route swap places.
        for (VertexId w : nb[v]) {
          const std::size_t b = route_of[w];
          if (b == a || b == m) continue;
          const std::size_t j = index_of[w];
          const Point pb = before(b, j), qb = after(b, j), y = points[w];
          const double delta = distance(p, y) + distance(y, q) - distance(p, x) - distance(x, q) +
                               distance(pb, x) + distance(x, qb) - distance(pb, y) -
                               distance(y, qb);
          if (delta >= -1e-9) continue;
          std::swap(routes[a][i], routes[b][j]);
          reindex(a);
          reindex(b);
          improved = true;
          break;
        }
        continue;
      }
      routes[a].erase(routes[a].begin() + static_cast<std::ptrdiff_t>(i));
      routes[best_route].insert(routes[best_route].begin() + static_cast<std::ptrdiff_t>(best_pos),
                                v);
      reindex(a);
      reindex(best_route);
      improved = true;
    }
  }
  return routes;
}

}  // namespace uavroute
