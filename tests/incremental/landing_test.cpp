// Missions with landing sites: the constrained forest repaired change by
// change against a full CF solve after every change, CF's routes as the
// fallback, the sites in use, restarts, and the changes that must fail
// naming their field with nothing changed.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/mdmtsp.hpp"
#include "incremental/mission.hpp"

using namespace uavroute;

namespace {

Uav uav(const std::string& id, double x, double y, double h = 0.0) {
  Uav u;
  u.id = id;
  u.pose = {x, y, h};
  u.turn_radius = 20.0;
  return u;
}

std::string lines(const Mission& m) {
  std::string out = std::to_string(m.version()) + " " + std::to_string(m.cost()) + " " +
                    std::to_string(m.lower_bound()) + "\n";
  for (const auto& r : m.routes()) {
    out += r.uav + " → " + r.end + ":";
    for (const auto& d : r.sequence)
      out += " " + d;
    out += "\n";
  }
  return out;
}

// After every change: verify (the forest's integer weight equals a full
// CF solve, its certificate holds, the cached fallback routes are CF's,
// served ≤ CF's routes), every route ends at a distinct site in use, and
// with every pose at its anchor the bound is solve_cf's on the same state.
void check_landing(Mission& m, bool anchored) {
  const VerifyReport r = m.verify();
  INFO(r.detail);
  REQUIRE(r.ok);
  REQUIRE(r.landing);
  REQUIRE_FALSE(r.replaced);
  std::set<std::string> ends;
  std::size_t covered = 0;
  for (const auto& route : m.routes()) {
    REQUIRE(m.terminal_in_use(route.end));
    REQUIRE(route.legs.back().to == route.end);
    REQUIRE(ends.insert(route.end).second);
    covered += route.sequence.size();
  }
  REQUIRE(covered == m.destination_count());
  REQUIRE(ends.size() == m.uav_count());
  REQUIRE(m.uav_count() + m.free_terminals() == m.terminal_count());
  if (anchored && m.uav_count() > 0) {
    const Solution s = solve_cf(m.problem());  // the complete offline algorithm
    REQUIRE(m.lower_bound() == Approx(s.lower_bound).epsilon(1e-9));
  }
}

Mission landing_mission(Mission::Options options = {}) {
  Mission m(options);
  CreateMission c;
  c.uavs = {uav("u1", 0, 0), uav("u2", 600, 0, 1.0), uav("u3", 300, 500, 2.0)};
  c.terminals = {{"t1", {50, 50}}, {"t2", {550, 80}}, {"t3", {300, 400}}, {"t4", {900, 900}}};
  for (int i = 0; i < 20; ++i)
    c.destinations.push_back({"d" + std::to_string(i), {37.0 * i, 400.0 - 29.0 * (i % 7)}});
  m.apply(c);
  return m;
}

}  // namespace

TEST_CASE("landing mission: created with sites, each UAV ends at one of its own", "[landing]") {
  Mission m = landing_mission();
  CHECK(m.landing());
  CHECK(m.terminal_count() == 4);
  CHECK(m.free_terminals() == 1);
  check_landing(m, true);
  // The certificate's weight is the bound: CF's forest over the same points.
  CHECK(m.lower_bound() == Approx(m.landing_forest().weight()));
}

TEST_CASE("landing mission: a random stream of changes, CF verified after each", "[landing]") {
  Mission::Options options;
  options.coalesce_distance = 0.0;  // every pose re-anchors: the bound is solve_cf's
  options.landing_anchor_slack = 0.0;
  Mission m = landing_mission(options);
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> coord(-200.0, 1200.0);
  int next = 0;
  for (int step = 0; step < 160; ++step) {
    const int kind = static_cast<int>(rng() % 8);
    const std::vector<MissionRoute> routes = m.routes();
    if (kind <= 1) {
      m.add_destinations({{"n" + std::to_string(next++), {coord(rng), coord(rng)}}});
    } else if (kind == 2 && m.destination_count() > 0) {
      const MissionRoute& r = routes[rng() % routes.size()];
      if (!r.sequence.empty()) m.remove_destinations({r.sequence[rng() % r.sequence.size()]});
    } else if (kind == 3) {
      m.add_terminals({{"s" + std::to_string(next++), {coord(rng), coord(rng)}}});
    } else if (kind == 4 && m.free_terminals() > 0) {
      // A site in use goes: the free site nearest to it takes its place.
      m.remove_terminals({routes[rng() % routes.size()].end});
    } else if (kind == 5) {
      const MissionRoute& r = routes[rng() % routes.size()];
      std::vector<std::string> visited;
      if (!r.sequence.empty()) visited.push_back(r.sequence.front());
      m.update_uav(r.uav, {coord(rng), coord(rng), 0.5}, visited);
    } else if (kind == 6 && m.free_terminals() > 0 && m.uav_count() < 6) {
      m.add_uav(uav("v" + std::to_string(next++), coord(rng), coord(rng)));
    } else if (kind == 7 && m.uav_count() > 1) {
      m.remove_uav(routes[rng() % routes.size()].uav);
    }
    check_landing(m, true);
  }
}

TEST_CASE("landing mission: pose updates within the coalescing distance keep the forest",
          "[landing]") {
  Mission m = landing_mission();
  const Length weight = m.landing_forest().weight();
  m.update_uav("u1", {0.5, 0.0, 0.3});
  CHECK(m.landing_forest().weight() == weight);
  CHECK(m.lower_bound() == Approx(weight - 0.5));
  check_landing(m, false);
}

TEST_CASE("landing mission: restored from a snapshot, the same certificate", "[landing]") {
  Mission m = landing_mission();
  m.add_terminals({{"t5", {-100, 300}}});
  m.remove_terminals({m.routes().front().end});
  m.add_destinations({{"late", {700, 700}}});
  const MissionSnapshot s = m.snapshot();
  Mission again = Mission::restore(s, {});
  CHECK(again.landing());
  CHECK(again.terminal_count() == m.terminal_count());
  CHECK(again.free_terminals() == m.free_terminals());
  CHECK(again.landing_forest().forest().units == m.landing_forest().forest().units);
  CHECK(again.lower_bound() == Approx(m.lower_bound()).epsilon(1e-12));
  CHECK(again.version() == m.version());
  check_landing(again, true);
  again.add_destinations({{"after", {100, 900}}});
  check_landing(again, true);
}

TEST_CASE("landing mission: bad changes name their field and change nothing", "[landing]") {
  Mission m = landing_mission();
  const std::string before = lines(m);
  auto expect = [&](auto&& change, Errc code, const char* field) {
    try {
      change();
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(e.code() == code);
      CHECK(e.field() == field);
    }
    CHECK(lines(m) == before);
  };
  // Ids are unique across UAVs, destinations and sites.
  expect([&] { m.add_terminals({{"u1", {0, 0}}}); }, Errc::duplicate_id, "terminals[0].id");
  expect([&] { m.add_terminals({{"d3", {0, 0}}}); }, Errc::duplicate_id, "terminals[0].id");
  expect(
      [&] {
        m.add_terminals({{"x", {0, 0}}, {"x", {1, 1}}});
      },
      Errc::duplicate_id, "terminals[1].id");
  expect([&] { m.add_destinations({{"t2", {0, 0}}}); }, Errc::duplicate_id, "destinations[0].id");
  expect([&] { m.add_uav(uav("t1", 0, 0)); }, Errc::duplicate_id, "uav.id");
  const double nan = std::nan("");
  expect([&] { m.add_terminals({{"y", {nan, 0}}}); }, Errc::non_finite, "terminals[0].x");
  expect([&] { m.remove_terminals({"t4", "nope"}); }, Errc::unknown_id, "ids[1]");
  expect([&] { m.remove_terminals({"t4", "t4"}); }, Errc::duplicate_id, "ids[1]");
  // One free site (t4): one site in use may go, not two; nor one with t4.
  const std::string a = m.routes()[0].end, b = m.routes()[1].end;
  expect([&] { m.remove_terminals({a, b}); }, Errc::infeasible, "ids[1]");
  expect([&] { m.remove_terminals({"t4", a}); }, Errc::infeasible, "ids[1]");
  // A new UAV takes a free site: one more fits, then none.
  Uav home = uav("h", 0, 0);
  home.home = Pose{1, 1, 0};
  expect([&] { m.add_uav(home); }, Errc::invalid_argument, "uav.home");
  expect([&] { m.set_home("u1", {1, 1, 0}); }, Errc::infeasible, "home");
  m.add_uav(uav("u4", 800, 800));
  CHECK(m.free_terminals() == 0);
  const std::string full = lines(m);
  try {
    m.add_uav(uav("u5", 0, 0));
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Errc::infeasible);
    CHECK(e.field() == "uav");
  }
  try {
    m.remove_terminals({"t1"});  // in use, no other free
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Errc::infeasible);
    CHECK(e.field() == "ids[0]");
  }
  CHECK(lines(m) == full);
  // A UAV that leaves frees its site; then one in use may go.
  m.remove_uav("u4");
  CHECK(m.free_terminals() == 1);
  m.remove_terminals({"t1"});
  CHECK_FALSE(m.has_terminal("t1"));
  check_landing(m, true);
}

TEST_CASE("landing mission: created badly, nothing exists", "[landing]") {
  auto expect = [](const CreateMission& c, Errc code, const char* field) {
    Mission m;
    try {
      m.apply(c);
      FAIL("no error");
    } catch (const Error& e) {
      CHECK(e.code() == code);
      CHECK(e.field() == field);
    }
    CHECK(m.version() == 0);
    CHECK(m.uav_count() == 0);
    CHECK_FALSE(m.landing());
  };
  CreateMission few;
  few.uavs = {uav("u1", 0, 0), uav("u2", 10, 0)};
  few.terminals = {{"t1", {5, 5}}};
  expect(few, Errc::infeasible, "terminals");
  CreateMission clash;
  clash.uavs = {uav("u1", 0, 0)};
  clash.destinations = {{"d", {1, 1}}};
  clash.terminals = {{"d", {5, 5}}};
  expect(clash, Errc::duplicate_id, "terminals[0].id");
  // A mission without sites stays one: terminals.add is refused.
  Mission plain;
  CreateMission c;
  c.uavs = {uav("u1", 0, 0)};
  plain.apply(c);
  try {
    plain.add_terminals({{"t", {1, 1}}});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.code() == Errc::infeasible);
    CHECK(e.field() == "terminals");
  }
  CHECK_FALSE(plain.landing());
}

TEST_CASE("landing mission: flying UAVs keep their anchors within their share of the slack",
          "[landing]") {
  // A UAV of a landing mission re-anchors (a CF repair) only once it is
  // landing_anchor_slack × the certificate's weight / the UAVs away from its
  // anchor; until then the certificate stays and the bound subtracts the
  // displacement. Oracles: verify (a full CF over the anchors) after every
  // report, the certificate's weight unchanged while no UAV re-anchored,
  // and the bound the weight less every UAV's displacement.
  Mission m = landing_mission();
  const double slack = Mission::Options{}.landing_anchor_slack;
  const std::vector<std::string> ids = {"u1", "u2", "u3"};
  std::map<std::string, Point> pose;
  for (const Uav& u : m.problem().uavs)
    pose[u.id] = u.pose.point();
  int kept = 0, moved = 0;
  for (int step = 0; step < 90; ++step) {
    const std::string& id = ids[step % 3];
    const std::vector<Point> anchors = m.landing_forest().instance().points.depots;
    const double weight = m.landing_forest().weight();
    const double share = std::max(1.0, slack * weight / 3.0);
    std::size_t k = 0;
    while (m.problem().uavs[k].id != id)
      ++k;
    pose[id].x += 4.0;  // 4 m a report: a share is tens of metres here
    m.update_uav(id, {pose[id].x, pose[id].y, 0.0});
    check_landing(m, false);
    const std::vector<Point> after = m.landing_forest().instance().points.depots;
    if (distance(pose[id], anchors[k]) >= share) {
      ++moved;
      CHECK(after[k].x == pose[id].x);  // re-anchored where it is
    } else {
      ++kept;
      CHECK(after == anchors);  // the certificate stays
      CHECK(m.landing_forest().weight() == weight);
    }
    double displaced = 0.0;
    for (std::size_t i = 0; i < after.size(); ++i)
      displaced += distance(m.problem().uavs[i].pose.point(), after[i]);
    CHECK(displaced <= slack * 1.5 * m.landing_forest().weight() + 3.0);
    CHECK(m.lower_bound() ==
          Approx(std::max(0.0, m.landing_forest().weight() - displaced)).epsilon(1e-9));
  }
  CHECK(kept > 0);
  CHECK(moved > 0);
}
