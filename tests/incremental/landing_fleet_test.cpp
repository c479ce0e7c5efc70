// Landing sites together with the fleet's objective and ranges: the
// certificate stays CF's constrained forest (verified against a full solve
// after every change), while the plan minimises the makespan, keeps every
// route within its UAV's range as flown to its site, and leaves what fits
// nowhere unassigned.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>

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
