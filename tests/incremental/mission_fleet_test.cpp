// Live missions with the fleet's rules: objective, speeds, ranges and
// priorities. After every change of a random stream the state is checked
// against a recomputation from its public view: every served route flown
// again and within its range, every destination served once or unassigned,
// every unassigned one fitting nowhere (tried at every gap of every route),
// the bound below the served objective and, on small straight-leg
// missions, below the exact optimum.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/route_build.hpp"
#include "incremental/mission.hpp"
#include "tests/oracle/fleet_objective.hpp"

using namespace uavroute;

namespace {

struct View {
  Problem problem;
  std::map<std::string, Point> at;
  std::map<std::string, const Uav*> uav;
};

View view_of(const Mission& m) {
  View v{m.problem(), {}, {}};
  for (const Destination& d : v.problem.destinations)
    v.at[d.id] = d.at;
  for (const Uav& u : v.problem.uavs)
    v.uav[u.id] = &u;
  return v;
}

// The poses a route passes: the UAV's, then each stop with its arrival heading.
std::vector<Pose> poses(const View& v, const MissionRoute& r) {
  std::vector<Pose> out{v.uav.at(r.uav)->pose};
  for (std::size_t i = 0; i < r.sequence.size(); ++i) {
    const Point p = v.at.at(r.sequence[i]);
    out.push_back({p.x, p.y, r.legs[i].arrival_heading});
  }
  return out;
}

double way_home(const Uav& u) {
  Pose from = u.pose;
  return fly_leg(from, u.home_pose().point(), u.turn_radius).length;
}

// The route flown again from its order and headings.
double reflown(const View& v, const MissionRoute& r) {
  const Uav& u = *v.uav.at(r.uav);
  const std::vector<Pose> ps = poses(v, r);
  double len = 0.0;
  for (std::size_t i = 1; i < ps.size(); ++i) {
    Pose from = ps[i - 1];
    len += fly_leg(from, ps[i], u.turn_radius, 0).length;
  }
  Pose from = ps.back();
  return len + fly_leg(from, u.home_pose().point(), u.turn_radius).length;
}

// Whether z fits into some gap of r within the range, trying the arrival
// headings a repair tries: the free one, eight evenly spaced, and the
// direction of the next leg.
bool fits_in(const View& v, const MissionRoute& r, Point z) {
  const Uav& u = *v.uav.at(r.uav);
  if (!u.max_length) return true;
  const std::vector<Pose> ps = poses(v, r);
  for (std::size_t g = 0; g < ps.size(); ++g) {
    const bool last = g + 1 == ps.size();
    const Point next = last ? u.home_pose().point() : ps[g + 1].point();
    const auto out_from = [&](Pose at) {
      return last ? fly_leg(at, next, u.turn_radius).length
                  : fly_leg(at, ps[g + 1], u.turn_radius, 0).length;
    };
    std::vector<std::optional<Angle>> tries{std::nullopt};
    if (u.turn_radius > 0) {
      for (int k = 0; k < 8; ++k)
        tries.push_back(kTwoPi * k / 8);
      if (!(next == z)) tries.push_back(mod2pi(std::atan2(next.y - z.y, next.x - z.x)));
    }
    for (const auto& h : tries) {
      Pose from = ps[g];
      const double in = h ? fly_leg(from, Pose{z.x, z.y, *h}, u.turn_radius, 0).length
                          : fly_leg(from, z, u.turn_radius, 0).length;
      const double delta = in + out_from(from) - r.legs[g].length;
      if (r.length + delta <= *u.max_length) return true;
    }
  }
  return false;
}

void check_fleet_state(Mission& m) {
  const VerifyReport report = m.verify();
  INFO(report.detail);
  REQUIRE(report.ok);
  REQUIRE_FALSE(report.replaced);
  const View v = view_of(m);
  const std::vector<MissionRoute> routes = m.routes();
  std::map<std::string, int> served;
  double total = 0.0, longest = 0.0;
  for (const MissionRoute& r : routes) {
    const Uav& u = *v.uav.at(r.uav);
    for (const std::string& d : r.sequence)
      ++served[d];
    REQUIRE(reflown(v, r) == Approx(r.length).epsilon(1e-9).margin(1e-9));
    REQUIRE(r.time == Approx(r.length / u.speed));
    const bool short_range = u.max_length && way_home(u) > *u.max_length;
    REQUIRE(r.range_short == short_range);
    if (short_range) {
      REQUIRE(r.sequence.empty());  // the emergency: straight home
    } else if (u.max_length) {
      REQUIRE(r.length <= *u.max_length);
    }
    total += r.length;
    longest = std::max(longest, r.time);
  }
  std::set<std::string> left;
  for (const MissionUnassigned& x : m.unassigned()) {
    REQUIRE(x.reason == "range");
    REQUIRE(left.insert(x.id).second);
    REQUIRE(served.count(x.id) == 0);
    for (const MissionRoute& r : routes) {
      if (r.range_short) continue;
      INFO("unassigned " << x.id << " fits in the route of " << r.uav);
      REQUIRE_FALSE(fits_in(v, r, v.at.at(x.id)));
    }
  }
  for (const Destination& d : v.problem.destinations)
    REQUIRE(served[d.id] + static_cast<int>(left.count(d.id)) == 1);
  const double cost = m.objective() == ObjectiveKind::total ? total : longest;
  REQUIRE(m.objective_cost() == Approx(cost));
  REQUIRE(m.lower_bound() <= cost * (1 + 1e-9) + 1e-9);
  // Small straight-leg missions: the bound never above the exact optimum,
  // the priority served never above the most any plan serves.
  const bool straight = std::all_of(v.problem.uavs.begin(), v.problem.uavs.end(),
                                    [](const Uav& u) { return u.turn_radius == 0.0; });
  if (straight && v.problem.destinations.size() <= 8 && v.problem.uavs.size() <= 3) {
    const auto best = oracle::exact_fleet_objective(oracle::fleet_case(v.problem), m.objective());
    double priority = 0.0;
    for (const Destination& d : v.problem.destinations)
      priority += left.count(d.id) ? 0.0 : d.priority;
    REQUIRE(priority <= best.priority + 1e-9);
    if (left.empty()) REQUIRE(m.lower_bound() <= best.value * (1 + 1e-9) + 1e-9);
    if (priority == best.priority) REQUIRE(cost >= best.value * (1 - 1e-9) - 1e-9);
  }
}

std::string error_field(Mission& m, const Command& c) {
  const std::uint64_t version = m.version();
  const auto routes = m.routes();
  try {
    m.apply(c);
  } catch (const Error& e) {
    REQUIRE(m.version() == version);  // nothing changed
    REQUIRE(m.routes().size() == routes.size());
    return e.field();
  }
  return "none";
}

Uav uav(const std::string& id, Point p, double r, std::optional<double> range, double speed = 1) {
  Uav u{id, {p.x, p.y, 0.0}, r, 0.0, std::nullopt};
  u.speed = speed;
  u.max_length = range;
  return u;
}

}  // namespace

TEST_CASE("fleet mission: bad fields are errors naming the field, nothing changed",
          "[incremental][fleet]") {
  Mission m;
  m.apply(CreateMission{{uav("a", {0, 0}, 0, 1000)}, {{"d", {10, 0}}}, ObjectiveKind::makespan});
  const auto add = [](Uav u) { return AddUav{u}; };
  CHECK(error_field(m, add(uav("b", {0, 0}, 0, std::nullopt, 0.0))) == "uav.speed");
  CHECK(error_field(m, add(uav("b", {0, 0}, 0, std::nullopt, -2.0))) == "uav.speed");
  CHECK(error_field(m, add(uav("b", {0, 0}, 0, std::nullopt, std::nan("")))) == "uav.speed");
  CHECK(error_field(m, add(uav("b", {0, 0}, 0, -1.0))) == "uav.max_length");
  CHECK(error_field(m, add(uav("b", {0, 0}, 0, std::numeric_limits<double>::infinity()))) ==
        "uav.max_length");
  Destination d{"e", {1, 1}};
  d.priority = 2'000'000;
  CHECK(error_field(m, AddDestinations{{d}}) == "destinations[0].priority");
  CHECK(error_field(m, UpdateUav{"a", {1, 1, 0}, {}, -5.0}) == "uav.max_length");
  CHECK(error_field(m, UpdateUav{"a", {1, 1, 0}, {}, std::nan("")}) == "uav.max_length");
  Mission fresh;
  CHECK(error_field(fresh, CreateMission{{uav("a", {0, 0}, 0, std::nullopt, 1e9)}, {}, {}}) ==
        "uavs[0].speed");
  CHECK(fresh.uav_count() == 0);
  CHECK(m.objective() == ObjectiveKind::makespan);
}

TEST_CASE("fleet mission: a range shorter than the way home is the range_short emergency",
          "[incremental][fleet]") {
  Mission m;
  m.apply(CreateMission{{uav("a", {0, 0}, 0, 2000), uav("b", {500, 0}, 20, 5000)},
                        {{"d1", {100, 0}}, {"d2", {200, 50}}, {"d3", {50, -80}}},
                        ObjectiveKind::total});
  check_fleet_state(m);
  // b reports a range shorter than its way home (it is 500 m out).
  m.add_uav(uav("c", {0, 0}, 0, std::nullopt));
  m.set_home("b", {0, 0, 0});
  m.update_uav("b", {500, 0, 0}, {}, 300.0);
  check_fleet_state(m);
  const MissionRoute b = m.routes({"b"})[0];
  CHECK(b.range_short);
  CHECK(b.sequence.empty());
  CHECK(b.legs.size() == 1);
  // A range again: it can take work once more.
  m.update_uav("b", {500, 0, 0}, {}, 5000.0);
  check_fleet_state(m);
  CHECK_FALSE(m.routes({"b"})[0].range_short);
}

TEST_CASE("fleet mission: unassigned destinations are assigned as soon as room appears",
          "[incremental][fleet]") {
  Mission m;
  m.apply(CreateMission{{uav("a", {0, 0}, 0, 500)}, {}, ObjectiveKind::total});
  // Each alone is a 400 m round trip; both together are 683 m.
  m.add_destinations({{"east", {200, 0}}, {"north", {0, 200}}});
  check_fleet_state(m);
  REQUIRE(m.unassigned_count() == 1);
  const std::string left = m.unassigned()[0].id;
  // Cancelling the served one makes room for the other.
  m.remove_destinations({left == "east" ? "north" : "east"});
  check_fleet_state(m);
  CHECK(m.unassigned_count() == 0);
  // Out of reach (an 1,000 m round trip), until a UAV with range joins.
  m.add_destinations({{"far", {0, -500}}});
  check_fleet_state(m);
  CHECK(m.unassigned_count() == 1);
  m.add_uav(uav("b", {0, -450}, 0, 200));
  check_fleet_state(m);
  CHECK(m.unassigned_count() == 0);
  // A range that shrinks drops stops; a range raised takes them back.
  m.add_destinations({{"far2", {60, -450}}});
  check_fleet_state(m);
  m.update_uav("b", {0, -450, 0}, {}, 20.0);  // enough to reach "far" and back, no more
  check_fleet_state(m);
  CHECK(m.unassigned_count() >= 1);
  m.update_uav("b", {0, -450, 0}, {}, 1000.0);
  check_fleet_state(m);
  CHECK(m.unassigned_count() == 0);
}

TEST_CASE("fleet mission: makespan spreads the work over the fleet", "[incremental][fleet]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> c(-2000, 2000);
  std::vector<Uav> fleet;
  for (int i = 0; i < 4; ++i)
    fleet.push_back(uav("u" + std::to_string(i), {0, 0}, 0, std::nullopt));
  std::vector<Destination> ds;
  for (int i = 0; i < 40; ++i)
    ds.push_back({"d" + std::to_string(i), {c(rng), c(rng)}});
  Mission m;
  m.apply(CreateMission{fleet, ds, ObjectiveKind::total});
  const double total_makespan = m.makespan();
  m.set_objective(ObjectiveKind::makespan);
  check_fleet_state(m);
  std::size_t flying = 0;
  for (const MissionRoute& r : m.routes())
    flying += r.sequence.empty() ? 0 : 1;
  CHECK(flying == 4);
  CHECK(m.makespan() < 0.6 * total_makespan);
  m.improve(20.0);
  check_fleet_state(m);
  // Back to total: MVA's routes are the guarantee again.
  m.set_objective(ObjectiveKind::total);
  check_fleet_state(m);
  CHECK(m.cost() <= m.mva_cost() * (1 + 1e-9));
}

TEST_CASE("fleet mission: a stream of changes, checked after each against a recomputation",
          "[incremental][fleet]") {
  std::size_t unassigned_seen = 0, short_seen = 0;  // steps with any
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> c(0, 1000), unit(0, 1);
    const double radius = seed % 3 == 0 ? 25.0 : 0.0;
    const bool small = seed % 2 == 0;  // few destinations: the exact oracle checks too
    const auto kind = seed % 4 < 2 ? ObjectiveKind::makespan : ObjectiveKind::total;
    std::vector<Uav> fleet{uav("a", {c(rng), c(rng)}, radius, 700 + 1500 * unit(rng)),
                           uav("b", {c(rng), c(rng)}, 0, std::nullopt, 2.0)};
    if (seed % 3 != 1) fleet[1].max_length = 600.0 + 900.0 * unit(rng);
    Mission m;
    m.apply(CreateMission{fleet, {}, kind});
    int next = 0;
    std::set<std::string> live;
    for (int step = 0; step < 40; ++step) {
      INFO("seed " << seed << " step " << step);
      const double what = unit(rng);
      if (what < 0.35 && (!small || live.size() < 7)) {
        Destination d{"d" + std::to_string(next++), {c(rng), c(rng)}};
        d.priority = static_cast<std::uint32_t>(1 + rng() % 3);
        live.insert(d.id);
        m.add_destinations({d});
      } else if (what < 0.45 && !live.empty()) {
        const std::string id = *live.begin();
        live.erase(id);
        m.remove_destinations({id});
      } else if (what < 0.8) {
        // A UAV flies towards its first stop; its range shrinks by what it
        // flew (and sometimes more: a battery that sags).
        const std::vector<MissionRoute> routes = m.routes();
        const MissionRoute& r = routes[rng() % routes.size()];
        const Problem p = m.problem();
        const Uav& u = *std::find_if(p.uavs.begin(), p.uavs.end(),
                                     [&](const Uav& x) { return x.id == r.uav; });
        Point target = u.home_pose().point();
        for (const Destination& d : p.destinations) {
          if (!r.sequence.empty() && d.id == r.sequence[0]) target = d.at;
        }
        const double f = 0.3 + 0.7 * unit(rng);
        const Pose pose{u.pose.x + f * (target.x - u.pose.x), u.pose.y + f * (target.y - u.pose.y),
                        std::atan2(target.y - u.pose.y, target.x - u.pose.x)};
        std::vector<std::string> visited;
        if (f > 0.9 && !r.sequence.empty()) {
          visited.push_back(r.sequence[0]);
          live.erase(r.sequence[0]);
        }
        std::optional<double> range;
        if (u.max_length) {
          range = std::max(0.0, *u.max_length - distance(u.pose.point(), pose.point()) -
                                    (unit(rng) < 0.2 ? 300.0 : 0.0));
        }
        m.update_uav(u.id, pose, visited, range);
      } else if (what < 0.86) {
        m.add_uav(uav("n" + std::to_string(next++), {c(rng), c(rng)}, radius,
                      300 + 1200 * unit(rng), 1 + unit(rng)));
      } else if (what < 0.9) {
        m.set_objective(unit(rng) < 0.5 ? ObjectiveKind::makespan : ObjectiveKind::total);
      } else {
        m.improve(2.0);
      }
      check_fleet_state(m);
      unassigned_seen += m.unassigned_count() > 0 ? 1 : 0;
      for (const auto& r : m.routes())
        short_seen += r.range_short ? 1 : 0;
    }
  }
  // The stream reached the cases it is for.
  CHECK(unassigned_seen > 100);
  CHECK(short_seen > 20);
}
