// Landing sites together with the fleet's objective and ranges: the
// certificate stays CF's constrained forest (verified against a full solve
// after every change), while the plan minimises the makespan, keeps every
// route within its UAV's range as flown to its site, and leaves what fits
// nowhere unassigned.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "core/geometry.hpp"
#include "incremental/mission.hpp"

using namespace uavroute;

namespace {

Uav ranged(const std::string& id, double x, double y, double speed, double range) {
  Uav u;
  u.id = id;
  u.pose = {x, y, 0.3};
  u.turn_radius = 20.0;
  u.speed = speed;
  u.max_length = range;
  return u;
}

// verify (CF's forest, the plan's flight, ranges, each destination served
// once or unassigned), and every route ending at a distinct site in use no
// longer than its UAV's range.
void check(Mission& m, const std::map<std::string, double>& ranges) {
  const VerifyReport r = m.verify();
  INFO(r.detail);
  REQUIRE(r.ok);
  REQUIRE(r.landing);
  REQUIRE(r.within_ranges);
  std::set<std::string> ends;
  std::size_t served = 0;
  for (const MissionRoute& route : m.routes()) {
    REQUIRE(m.terminal_in_use(route.end));
    REQUIRE(ends.insert(route.end).second);
    if (!route.range_short) REQUIRE(route.length <= ranges.at(route.uav) * (1 + 1e-9));
    served += route.sequence.size();
  }
  REQUIRE(served + m.unassigned().size() == m.destination_count());
}

}  // namespace

TEST_CASE("landing mission with makespan and ranges: verified after every change",
          "[landing][fleet]") {
  Mission m;
  CreateMission c;
  c.objective = ObjectiveKind::makespan;
  c.uavs = {ranged("a", 0, 0, 2.0, 4000), ranged("b", 800, 0, 1.0, 2500),
            ranged("c", 400, 700, 1.5, 3000)};
  c.terminals = {{"t1", {100, 100}}, {"t2", {700, 100}}, {"t3", {400, 600}}, {"t4", {1500, 1500}}};
  for (int i = 0; i < 24; ++i)
    c.destinations.push_back({"d" + std::to_string(i), {41.0 * i, 500.0 - 37.0 * (i % 6)}});
  c.destinations.push_back({"far", {5000, 5000}});  // out of every range
  std::map<std::string, double> ranges = {{"a", 4000}, {"b", 2500}, {"c", 3000}};
  m.apply(c);
  check(m, ranges);
  REQUIRE(m.unassigned().size() >= 1);  // "far" fits nowhere

  std::mt19937 rng(13);
  std::uniform_real_distribution<double> coord(-100.0, 1100.0);
  int next = 0;
  for (int step = 0; step < 80; ++step) {
    const std::vector<MissionRoute> routes = m.routes();
    const MissionRoute& r = routes[rng() % routes.size()];
    switch (rng() % 6) {
      case 0:
        m.add_destinations({{"n" + std::to_string(next++), {coord(rng), coord(rng)}}});
        break;
      case 1:
        if (!r.sequence.empty()) m.remove_destinations({r.sequence.back()});
        break;
      case 2: {
        // The UAV flies on and reports its battery: the range shrinks.
        std::vector<std::string> visited;
        if (!r.sequence.empty()) visited.push_back(r.sequence.front());
        ranges[r.uav] *= 0.9;
        m.update_uav(r.uav, {coord(rng), coord(rng), 1.0}, visited, ranges[r.uav]);
        break;
      }
      case 3:
        m.add_terminals({{"s" + std::to_string(next++), {coord(rng), coord(rng)}}});
        break;
      case 4:
        if (m.free_terminals() > 0) m.remove_terminals({r.end});
        break;
      default:
        m.set_objective(step % 2 ? ObjectiveKind::total : ObjectiveKind::makespan);
        break;
    }
    check(m, ranges);
  }
}

TEST_CASE("landing mission: the makespan bound holds over every pairing of UAVs and sites",
          "[landing][fleet]") {
  // Straight legs (r = 0), so the optimum is a brute force over which UAV
  // ends at which site in use, who serves which destination, and in what
  // order; the bound must stay below it whichever pairing the certificate
  // chose.
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> coord(-100.0, 100.0);
  std::uniform_real_distribution<double> speed(0.5, 50.0);
  for (int instance = 0; instance < 60; ++instance) {
    CreateMission c;
    c.objective = ObjectiveKind::makespan;
    for (const char* id : {"a", "b"}) {
      Uav u = ranged(id, coord(rng), coord(rng), speed(rng), 1e9);
      u.turn_radius = 0.0;
      u.max_length.reset();
      c.uavs.push_back(u);
    }
    const int n = 1 + instance % 3;
    for (int i = 0; i < n; ++i)
      c.destinations.push_back({"d" + std::to_string(i), {coord(rng), coord(rng)}});
    c.terminals = {{"s1", {coord(rng), coord(rng)}}, {"s2", {coord(rng), coord(rng)}}};
    if (instance % 2) c.terminals.push_back({"s3", {coord(rng), coord(rng)}});
    Mission m;
    m.apply(c);
    std::vector<Point> in_use;
    for (const Terminal& t : c.terminals) {
      if (m.terminal_in_use(t.id)) in_use.push_back(t.at);
    }
    REQUIRE(in_use.size() == 2);
    double optimum = std::numeric_limits<double>::infinity();
    for (int pairing = 0; pairing < 2; ++pairing) {
      for (int split = 0; split < (1 << n); ++split) {
        double makespan = 0.0;
        for (int k = 0; k < 2; ++k) {
          const Uav& u = c.uavs[k];
          const Point end = in_use[(k + pairing) % 2];
          std::vector<int> mine;
          for (int i = 0; i < n; ++i) {
            if (((split >> i) & 1) == k) mine.push_back(i);
          }
          double best = std::numeric_limits<double>::infinity();
          do {
            Point at = u.pose.point();
            double length = 0.0;
            for (int i : mine) {
              length += distance(at, c.destinations[i].at);
              at = c.destinations[i].at;
            }
            best = std::min(best, length + distance(at, end));
          } while (std::next_permutation(mine.begin(), mine.end()));
          makespan = std::max(makespan, best / u.speed);
        }
        optimum = std::min(optimum, makespan);
      }
    }
    INFO("instance " << instance);
    CHECK(m.lower_bound() <= optimum * (1 + 1e-9));
    CHECK(m.objective_cost() >= m.lower_bound() * (1 - 1e-9));
  }
}

TEST_CASE("landing mission: a UAV that joins takes over nearby stops within its range",
          "[landing][fleet]") {
  // CF's routes would give the newcomer both eastern stops (360 m, more
  // than its 150 m), so they are no fallback here: what it serves comes
  // from taking over stops (e1: 80 m), which needs its CF route at once.
  Mission m;
  CreateMission c;
  c.uavs = {ranged("a", 0, 0, 1.0, 1e6)};
  c.uavs[0].turn_radius = 0.0;
  c.destinations = {{"near", {10, 10}}, {"e1", {1000, 40}}, {"e2", {1000, -140}}};
  c.terminals = {{"west", {0, 0}}, {"east", {1000, 0}}};
  m.apply(c);
  Uav b = ranged("b", 1000, 0, 1.0, 150.0);
  b.turn_radius = 0.0;
  m.add_uav(b);
  std::map<std::string, double> ranges = {{"a", 1e6}, {"b", 150.0}};
  check(m, ranges);
  std::size_t b_stops = 0;
  for (const MissionRoute& r : m.routes()) {
    if (r.uav != "b") continue;
    b_stops = r.sequence.size();
    CHECK(r.end == "east");
  }
  CHECK(b_stops >= 1);
}
