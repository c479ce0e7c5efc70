// The moves of FleetSearch that change two routes at once by exchange
// (cross-exchange, 2-opt*) and 2-opt inside a route.
#include <algorithm>

#include "core/fleet_search.hpp"

namespace uavroute {

namespace {

using Node = FleetPlan::Node;

// stops[from-1 .. to-1] (slots from .. to), reversed when asked.
std::vector<Node> piece(const FleetPlan& plan, std::size_t r, std::size_t from, std::size_t to,
                        bool reversed = false) {
  std::vector<Node> out;
  if (from > to) return out;
  const auto& s = plan.stops(r);
  out.assign(s.begin() + static_cast<std::ptrdiff_t>(from - 1),
             s.begin() + static_cast<std::ptrdiff_t>(to));
  if (reversed) std::reverse(out.begin(), out.end());
  return out;
}

void append(std::vector<Node>& to, const std::vector<Node>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

}  // namespace

// Segments of 1–2 destinations from u and from a neighbour v of another
// route swap places, each put in the better way round.
bool FleetSearch::exchange(Node u) {
  const std::size_t a = plan_.route_of(u), i = plan_.slot_of(u), ka = plan_.size(a);
  const auto d = [&](Node x, Node y) { return plan_.cost_of(x, y); };
  for (const Node v : inst_.neighbours(u)) {
    const std::size_t b = plan_.route_of(v);
    if (b == a || b == FleetPlan::kUnassigned) continue;
    const std::size_t s = plan_.slot_of(v), kb = plan_.size(b);
    for (std::size_t l1 = 1; l1 <= 2 && i + l1 - 1 <= ka; ++l1) {
      for (std::size_t l2 = 1; l2 <= 2 && s + l2 - 1 <= kb; ++l2) {
        const std::size_t j1 = i + l1 - 1, j2 = s + l2 - 1;
        const Node pa = plan_.at(a, i - 1), na = plan_.at(a, j1 + 1);
        const Node pb = plan_.at(b, s - 1), nb = plan_.at(b, j2 + 1);
        const Node f1 = plan_.at(a, i), e1 = plan_.at(a, j1);
        const Node f2 = plan_.at(b, s), e2 = plan_.at(b, j2);
        const double a_plain = d(pa, f2) + d(e2, na), a_rev = d(pa, e2) + d(f2, na);
        const double b_plain = d(pb, f1) + d(e1, nb), b_rev = d(pb, e1) + d(f1, nb);
        const double new_a = plan_.prefix(a, i - 1) + std::min(a_plain, a_rev) +
                             (plan_.prefix(b, j2) - plan_.prefix(b, s)) +
                             (plan_.length(a) - plan_.prefix(a, j1 + 1));
        const double new_b = plan_.prefix(b, s - 1) + std::min(b_plain, b_rev) +
                             (plan_.prefix(a, j1) - plan_.prefix(a, i)) +
                             (plan_.length(b) - plan_.prefix(b, j2 + 1));
        if (!better(a, new_a, b, new_b)) continue;
        const double predicted = inst_.objective().delta(plan_.lengths(), a, new_a, b, new_b);
        std::vector<Node> ra = piece(plan_, a, 1, i - 1), rb = piece(plan_, b, 1, s - 1);
        append(ra, piece(plan_, b, s, j2, a_rev < a_plain));
        append(rb, piece(plan_, a, i, j1, b_rev < b_plain));
        append(ra, piece(plan_, a, j1 + 1, ka));
        append(rb, piece(plan_, b, j2 + 1, kb));
        plan_.set_route(a, std::move(ra));
        plan_.set_route(b, std::move(rb));
        notify(predicted);
        for (const Node t : {pa, na, pb, nb, f1, e1, f2, e2})
          enqueue(t);
        return true;
      }
    }
  }
  return false;
}

// 2-opt* with the new edge (u, v), v a neighbour of u in another route.
// With i, j the slots of u and v, the four ways to cut both routes once and
// join them so that u and v become adjacent:
//  A: a[..i] + b[j..]          b[..j-1] + a[i+1..]
//  B: a[..i-1] + b[j+1..]      b[..j] + a[i..]
//  C: a[..i] + rev b[..j]      rev a[i+1..] + b[j+1..]
//  D: a[..i-1] + rev b[..j-1]  rev a[i..] + b[j..]
// (each route keeps its own start and end).
bool FleetSearch::two_opt_star(Node u) {
  const std::size_t a = plan_.route_of(u), i = plan_.slot_of(u), ka = plan_.size(a);
  const auto d = [&](Node x, Node y) { return plan_.cost_of(x, y); };
  const Node ea = plan_.at(a, ka + 1);
  for (const Node v : inst_.neighbours(u)) {
    const std::size_t b = plan_.route_of(v);
    if (b == a || b == FleetPlan::kUnassigned) continue;
    const std::size_t j = plan_.slot_of(v), kb = plan_.size(b);
    const Node sb = plan_.at(b, 0), eb = plan_.at(b, kb + 1);
    const double lb = plan_.length(b);
    const auto inner = [&](std::size_t r, std::size_t x, std::size_t y) {
      return x > y ? 0.0 : plan_.prefix(r, y) - plan_.prefix(r, x);
    };
    // A path from node x through route r's slots lo .. hi (either way) to y.
    const auto through = [&](Node x, std::size_t r, std::size_t lo, std::size_t hi, bool rev,
                             Node y) {
      if (lo > hi) return d(x, y);
      const Node first = plan_.at(r, rev ? hi : lo), last = plan_.at(r, rev ? lo : hi);
      return d(x, first) + inner(r, lo, hi) + d(last, y);
    };
    const double ta = through(u, b, j, kb, false, ea);
    const double new_a[4] = {
        plan_.prefix(a, i) + ta,
        plan_.prefix(a, i - 1) + through(plan_.at(a, i - 1), b, j + 1, kb, false, ea),
        plan_.prefix(a, i) + through(u, b, 1, j, true, ea),
        plan_.prefix(a, i - 1) + through(plan_.at(a, i - 1), b, 1, j - 1, true, ea)};
    const double new_b[4] = {
        plan_.prefix(b, j - 1) + through(plan_.at(b, j - 1), a, i + 1, ka, false, eb),
        plan_.prefix(b, j) + through(v, a, i, ka, false, eb),
        through(sb, a, i + 1, ka, true, plan_.at(b, j + 1)) + (lb - plan_.prefix(b, j + 1)),
        through(sb, a, i, ka, true, v) + (lb - plan_.prefix(b, j))};
    for (int k = 0; k < 4; ++k) {
      if (!better(a, new_a[k], b, new_b[k])) continue;
      const double predicted = inst_.objective().delta(plan_.lengths(), a, new_a[k], b, new_b[k]);
      std::vector<Node> ra, rb;
      switch (k) {
        case 0:
          ra = piece(plan_, a, 1, i), append(ra, piece(plan_, b, j, kb));
          rb = piece(plan_, b, 1, j - 1), append(rb, piece(plan_, a, i + 1, ka));
          break;
        case 1:
          ra = piece(plan_, a, 1, i - 1), append(ra, piece(plan_, b, j + 1, kb));
          rb = piece(plan_, b, 1, j), append(rb, piece(plan_, a, i, ka));
          break;
        case 2:
          ra = piece(plan_, a, 1, i), append(ra, piece(plan_, b, 1, j, true));
          rb = piece(plan_, a, i + 1, ka, true), append(rb, piece(plan_, b, j + 1, kb));
          break;
        default:
          ra = piece(plan_, a, 1, i - 1), append(ra, piece(plan_, b, 1, j - 1, true));
          rb = piece(plan_, a, i, ka, true), append(rb, piece(plan_, b, j, kb));
          break;
      }
      const Node touched[] = {
          u, v, plan_.at(a, i - 1), plan_.at(a, i + 1), plan_.at(b, j - 1), plan_.at(b, j + 1)};
      plan_.set_route(a, std::move(ra));
      plan_.set_route(b, std::move(rb));
      notify(predicted);
      for (const Node t : touched)
        enqueue(t);
      return true;
    }
  }
  return false;
}

// 2-opt in u's route with the new edge (u, v): reverse the stretch after u
// up to v, or before u down to v.
bool FleetSearch::two_opt(Node u) {
  const std::size_t a = plan_.route_of(u);
  const auto d = [&](Node x, Node y) { return plan_.cost_of(x, y); };
  for (const Node v : inst_.neighbours(u)) {
    if (plan_.route_of(v) != a) continue;
    const std::size_t lo = std::min(plan_.slot_of(u), plan_.slot_of(v));
    const std::size_t hi = std::max(plan_.slot_of(u), plan_.slot_of(v));
    if (hi < lo + 2) continue;
    const Node x = plan_.at(a, lo), y = plan_.at(a, hi);
    for (int k = 0; k < 2; ++k) {
      // k 0: edges (x, x+) and (y, y+) become (x, y), (x+, y+): reverse lo+1 .. hi.
      // k 1: edges (x-, x) and (y-, y) become (x, y), (x-, y-): reverse lo .. hi-1.
      const Node xo = plan_.at(a, k == 0 ? lo + 1 : lo - 1);
      const Node yo = plan_.at(a, k == 0 ? hi + 1 : hi - 1);
      const double delta = d(x, y) + d(xo, yo) - d(x, xo) - d(y, yo);
      const double new_a = plan_.length(a) + delta;
      if (!better(a, new_a)) continue;
      const double predicted = inst_.objective().delta(plan_.lengths(), a, new_a);
      std::vector<Node> ra = plan_.stops(a);
      const std::size_t from = k == 0 ? lo : lo - 1,
                        to = k == 0 ? hi : hi - 1;  // 0-based [from, to)
      std::reverse(ra.begin() + static_cast<std::ptrdiff_t>(from),
                   ra.begin() + static_cast<std::ptrdiff_t>(to));
      plan_.set_route(a, std::move(ra));
      notify(predicted);
      for (const Node t : {x, y, xo, yo})
        enqueue(t);
      return true;
    }
  }
  return false;
}

}  // namespace uavroute
