// `uavroute-bench live`: a live mission through a running uavrouted, with
// the server's own options — UAVs flying their served routes and reporting
// their pose once a second each (visits reported as they pass destinations),
// destinations appearing about once a second and a third of them cancelled.
// It measures what is served: the served cost over time against `best` from
// scratch on the same state (computed after the stream, so that it takes no
// CPU from the server while the stream runs), and every change's round trip.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"
#include "clients/cli/online_support.hpp"
#include "core/best.hpp"
#include "core/geometry.hpp"
#include "incremental/mission.hpp"

namespace uavroute::bench {

namespace {

using nlohmann::json;

constexpr const char* kDescription =
    "a live mission through a running uavrouted: served cost and latency\n"
    "\n"
    "Creates a mission of M UAVs at B bases (radii 60-100 m) and N destinations in a\n"
    "square of side L, then for S seconds of real time: every UAV flies towards the\n"
    "next stop of its served route at V m/s and reports its pose once a second (and\n"
    "the destinations it reaches as visited), a destination appears once a second\n"
    "and every third second one is cancelled. Every K seconds, and right after the\n"
    "last change, it records the served cost and the state; afterwards it solves\n"
    "each recorded state with `best` from scratch and prints served / best, then\n"
    "the round trip of every change (median, p99) and the mission's verification.\n"
    "With --objective makespan and --range R the UAVs fly at speeds V x 0.8, 1.0,\n"
    "1.2, start with R metres of range and report what is left with every pose (R\n"
    "less what they flew); a second connection subscribes and checks every served\n"
    "route of every version against the range in force at it; --join T adds a UAV\n"
    "with range R at T seconds and reports the unassigned destinations before and\n"
    "right after.\n"
    "With --max-uavs P the mission flies at most P UAVs (its certificate is CT's\n"
    "tree); `best` has no such cap, so each recorded state is compared with CT's\n"
    "routes on it from scratch (a mission created with that state and cap).\n"
    "Start the server with its defaults (scripts/serve) to measure what users get.";

struct Options {
  std::string server = cli::kDefaultServer;
  std::size_t uavs = 6;
  std::size_t bases = 3;
  std::size_t destinations = 1000;
  double seconds = 40;
  double sample = 5;
  double speed = 15;
  double side = 20000;
  std::size_t seed = 1;
  std::string objective = "total";
  double range = 0;          // metres; 0: none
  double join = 0;           // seconds; 0: no UAV joins
  std::size_t max_uavs = 0;  // 0: no cap
};

struct Model {
  std::vector<Uav> uavs;
  std::map<std::string, Point> live;
  ObjectiveKind objective = ObjectiveKind::total;
  Problem problem() const {
    Problem p;
    p.uavs = uavs;
    for (const auto& [id, at] : live)
      p.destinations.push_back({id, at});
    p.objective = objective;
    return p;
  }
};

struct Sample {
  double t;
  double served;
  std::size_t unassigned;
  Problem state;
  std::size_t flying = 0;  // routes with stops (a capped mission's answer)
};

// CT's routes on a state from scratch: the fallback a mission created with
// that state and cap serves at worst (flown with the UAVs' radii).
double ct_routes_cost(const Problem& state, std::size_t max_uavs) {
  CreateMission c;
  c.uavs = state.uavs;
  c.destinations = state.destinations;
  c.max_uavs = max_uavs;
  Mission m;
  m.apply(c);
  return m.mva_cost();
}

class LiveRun {
 public:
  explicit LiveRun(const Options& o)
      : o_(o), client_(o.server), watcher_(o.server), rng_(o.seed), u_(0.0, o.side) {}

  int run() {
    create();
    const auto start = Clock::now();
    double next_sample = o_.sample;
    for (long tick = 0; tick < static_cast<long>(o_.seconds); ++tick) {
      // The events of one second, spread over it as they would arrive.
      const auto second = start + std::chrono::seconds(tick);
      const std::size_t events = o_.uavs + 2;
      for (std::size_t k = 0; k < events; ++k) {
        std::this_thread::sleep_until(second + std::chrono::milliseconds(1000 * k / events));
        if (k < o_.uavs) fly(k);
        if (k == o_.uavs) add();
        if (k == o_.uavs + 1 && tick % 3 == 2) cancel();
        watch();
      }
      if (o_.join > 0 && tick + 1 == static_cast<long>(o_.join)) join();
      if (tick + 1 >= static_cast<long>(next_sample)) {
        record(static_cast<double>(tick + 1));
        next_sample += o_.sample;
      }
    }
    record(o_.seconds);                     // right after the last change, with no pause
    watch(std::chrono::milliseconds(500));  // the last versions' notifications
    report();
    client_.call("mission.delete", {{"mission", name_}});
    return 0;
  }

 private:
  void create() {
    name_ = "live-" + std::to_string(Clock::now().time_since_epoch().count());
    json uavs = json::array(), dests = json::array();
    std::vector<Point> bases;
    for (std::size_t b = 0; b < o_.bases; ++b)
      bases.push_back({u_(rng_), u_(rng_)});
    bases_ = bases;
    model_.objective = o_.objective == "makespan" ? ObjectiveKind::makespan : ObjectiveKind::total;
    for (std::size_t k = 0; k < o_.uavs; ++k)
      uavs.push_back(new_uav(k));
    for (std::size_t k = 0; k < o_.destinations; ++k) {
      const std::string id = "d" + std::to_string(next_++);
      const Point p{u_(rng_), u_(rng_)};
      model_.live[id] = p;
      dests.push_back({{"id", id}, {"x", p.x}, {"y", p.y}});
    }
    json params = {
        {"mission", name_}, {"uavs", uavs}, {"destinations", dests}, {"objective", o_.objective}};
    if (o_.max_uavs > 0) params["max_uavs"] = o_.max_uavs;
    client_.call("mission.create", params);
    watcher_.call("mission.subscribe", {{"mission", name_}});
    // The routes as created: what the notifications change from.
    const json now = client_.call("routes.get", {{"mission", name_}, {"max_legs", 1}});
    for (const json& r : now["routes"]) {
      served_[r["uav"].get<std::string>()] = {r["length"].get<double>(),
                                              r.value("range_short", false)};
    }
  }

  // UAV k of the model and its JSON (speed and range only when asked for).
  json new_uav(std::size_t k) {
    const Point base = bases_[k % bases_.size()];
    Uav u{"u" + std::to_string(k),
          {base.x, base.y, 0.0},
          60.0 + 20.0 * (k % 3),
          0.0,
          Pose{base.x, base.y, 0.0}};
    const bool fleet = o_.objective == "makespan" || o_.range > 0;
    u.speed = fleet ? o_.speed * (0.8 + 0.2 * static_cast<double>(k % 3)) : 1.0;
    if (o_.range > 0) u.max_length = o_.range;
    model_.uavs.push_back(u);
    ranges_[u.id] = {{0, u.max_length}};
    json j = {{"id", u.id}, {"x", base.x}, {"y", base.y}, {"turn_radius", u.turn_radius}};
    if (fleet) j["speed"] = u.speed;
    if (u.max_length) j["max_length"] = *u.max_length;
    return j;
  }

  void join() {
    const std::size_t before = unassigned_now();
    const json r =
        timed(add_ms_, "uavs.add", {{"mission", name_}, {"uav", new_uav(model_.uavs.size())}});
    ranges_[model_.uavs.back().id] = {
        {r["version"].get<std::uint64_t>(), model_.uavs.back().max_length}};
    joined_ = {before, unassigned_now()};
  }

  std::size_t unassigned_now() {
    return client_.call("routes.get", {{"mission", name_}, {"max_legs", 1}})["unassigned"].size();
  }

  // Every version published so far: its changed routes replace what the
  // watcher knows, and every UAV's route as it stands at that version is
  // checked against the range its UAV had reported by then. `wait` is how
  // long to wait for the first notification (a zero wait would read only
  // what the client has buffered already, never the socket).
  void watch(std::chrono::milliseconds wait = std::chrono::milliseconds(1)) {
    while (auto n = watcher_.next_notification(wait)) {
      if ((*n)["method"] != "routes.changed") continue;
      const json& p = (*n)["params"];
      const std::uint64_t version = p["version"].get<std::uint64_t>();
      ++versions_;
      for (const json& id : p.value("removed", json::array()))
        served_.erase(id.get<std::string>());
      for (const json& r : p["routes"]) {
        served_[r["uav"].get<std::string>()] = {r["length"].get<double>(),
                                                r.value("range_short", false)};
      }
      for (const auto& [uav, route] : served_) {
        const auto& history = ranges_.at(uav);
        std::optional<double> range;
        for (const auto& [v, len] : history) {
          if (v <= version) range = len;
        }
        ++routes_checked_;
        if (range && !route.range_short && route.length > *range) ++over_range_;
      }
    }
  }

  json timed(std::vector<double>& into, const std::string& method, const json& params) {
    const auto t0 = Clock::now();
    json r = client_.call(method, params);
    into.push_back(us_since(t0) / 1000.0);
    return r;
  }

  // UAV k flies towards the first stop of its served route for one second.
  void fly(std::size_t k) {
    Uav& u = model_.uavs[k];
    const Point was = u.pose.point();
    const json r = client_.call("routes.get", {{"mission", name_}, {"uavs", {u.id}}});
    const json& seq = r["routes"][0]["sequence"];
    Point target = u.home_pose().point();
    std::string next;
    if (!seq.empty()) {
      next = seq[0].get<std::string>();
      target = model_.live.at(next);
    }
    const double d = distance(u.pose.point(), target);
    const double step = u.speed == 1.0 ? o_.speed : u.speed;
    json visited = json::array();
    if (d > 0) u.pose.heading = std::atan2(target.y - u.pose.y, target.x - u.pose.x);
    if (d <= step && !next.empty()) {
      u.pose.x = target.x, u.pose.y = target.y;
      visited.push_back(next);
      model_.live.erase(next);
    } else if (d > 0) {
      const double f = std::min(1.0, step / d);
      u.pose.x += f * (target.x - u.pose.x);
      u.pose.y += f * (target.y - u.pose.y);
    }
    json report = {{"id", u.id}, {"x", u.pose.x}, {"y", u.pose.y}, {"heading", u.pose.heading}};
    if (u.max_length) {  // the battery: what is left after what it flew
      u.max_length = std::max(0.0, *u.max_length - distance(was, u.pose.point()));
      report["max_length"] = *u.max_length;
    }
    const json done =
        timed(pose_ms_, "uavs.update", {{"mission", name_}, {"uav", report}, {"visited", visited}});
    if (u.max_length)
      ranges_[u.id].emplace_back(done["version"].get<std::uint64_t>(), u.max_length);
  }

  void add() {
    const std::string id = "d" + std::to_string(next_++);
    const Point p{u_(rng_), u_(rng_)};
    model_.live[id] = p;
    timed(add_ms_, "destinations.add",
          {{"mission", name_}, {"destinations", {{{"id", id}, {"x", p.x}, {"y", p.y}}}}});
  }

  void cancel() {
    if (model_.live.empty()) return;
    auto it = model_.live.begin();
    std::advance(it, std::uniform_int_distribution<std::size_t>(0, model_.live.size() - 1)(rng_));
    const std::string id = it->first;
    model_.live.erase(it);
    timed(remove_ms_, "destinations.remove", {{"mission", name_}, {"ids", {id}}});
  }

  void record(double t) {
    const json r = client_.call("routes.get", {{"mission", name_}, {"max_legs", 1}});
    samples_.push_back({t, r["cost"].get<double>(), r["unassigned"].size(), model_.problem(),
                        r.value("flying", std::size_t{0})});
  }

  void report() {
    std::printf("mission %s: %zu UAVs at %zu bases, %zu destinations at the start, %.0f s\n",
                name_.c_str(), o_.uavs, o_.bases, o_.destinations, o_.seconds);
    const json v = client_.call("mission.verify", {{"mission", name_}});
    std::printf("verify: %s (served %.1f m, %s %.1f m; within ranges: %s%s)\n",
                v["ok"].get<bool>() ? "ok" : "FAILED", v["served_cost"].get<double>(),
                o_.max_uavs > 0 ? "CT's routes" : "MVA", v["mva_cost"].get<double>(),
                v.value("within_ranges", false) ? "yes" : "NO",
                o_.max_uavs == 0               ? ""
                : v.value("within_cap", false) ? "; within the cap: yes"
                                               : "; within the cap: NO");
    const std::uint64_t final_version =
        client_.call("routes.get", {{"mission", name_}, {"max_legs", 1}})["version"];
    std::printf(
        "objective %s; %zu versions published and checked (the mission at version %llu; "
        "%zu routes against the range in force at their version): %zu over\n",
        o_.objective.c_str(), versions_, static_cast<unsigned long long>(final_version),
        routes_checked_, over_range_);
    if (joined_) {
      std::printf(
          "a UAV with range %.0f m joined at %.0f s: unassigned %zu before, %zu right after\n",
          o_.range, o_.join, joined_->first, joined_->second);
    }
    if (o_.max_uavs > 0) {
      capped_table();
    } else {
      best_table();
    }
    latency_table();
  }

  void capped_table() {
    std::printf(
        "\n| t (s) | destinations | served (m) | UAVs flying (cap %zu) | CT's routes from scratch "
        "(m) | served / CT |\n|---|---|---|---|---|---|\n",
        o_.max_uavs);
    for (const Sample& s : samples_) {
      const double ct = ct_routes_cost(s.state, o_.max_uavs);
      std::printf("| %.0f | %zu | %.0f | %zu | %.0f | %.3f |\n", s.t, s.state.destinations.size(),
                  s.served, s.flying, ct, s.served / ct);
      std::fflush(stdout);
    }
  }

  void best_table() {
    const char* unit = o_.objective == "makespan" ? "s" : "m";
    std::printf(
        "\n| t (s) | destinations | served (%s) | unassigned | best from scratch (%s) | "
        "best's unassigned | served / best |\n",
        unit, unit);
    std::printf("|---|---|---|---|---|---|---|\n");
    double worst_after_10 = 0.0, last = 0.0;
    for (const Sample& s : samples_) {
      const Solution best = solve_best(s.state);
      const double ratio = s.served / best.cost;
      if (s.t > 10.0) worst_after_10 = std::max(worst_after_10, ratio);
      last = ratio;
      std::printf("| %.0f | %zu | %.0f | %zu | %.0f | %zu | %.3f |\n", s.t,
                  s.state.destinations.size(), s.served, s.unassigned, best.cost,
                  best.unassigned.size(), ratio);
      std::fflush(stdout);
    }
    std::printf("\nserved / best right after the last change: %.3f; worst after 10 s: %.3f\n", last,
                worst_after_10);
  }

  void latency_table() {
    std::vector<double> all = pose_ms_;
    all.insert(all.end(), add_ms_.begin(), add_ms_.end());
    all.insert(all.end(), remove_ms_.begin(), remove_ms_.end());
    std::printf("\n| change | count | median (ms) | p99 (ms) |\n|---|---|---|---|\n");
    auto row = [](const char* what, const std::vector<double>& v) {
      std::printf("| %s | %zu | %.3f | %.3f |\n", what, v.size(), quantile(v, 0.5),
                  quantile(v, 0.99));
    };
    row("uavs.update", pose_ms_);
    row("destinations.add", add_ms_);
    row("destinations.remove", remove_ms_);
    row("all", all);
  }

  Options o_;
  client::Client client_;
  client::Client watcher_;  // subscribed: every version's changed routes
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u_;
  std::string name_;
  Model model_;
  long next_ = 0;
  std::vector<Sample> samples_;
  std::vector<double> pose_ms_, add_ms_, remove_ms_;
  std::vector<Point> bases_;
  // Per UAV, the range in force from each version on.
  std::map<std::string, std::vector<std::pair<std::uint64_t, std::optional<double>>>> ranges_;
  struct Served {
    double length = 0.0;
    bool range_short = false;
  };
  std::map<std::string, Served> served_;  // every UAV's route as last published
  std::size_t versions_ = 0, routes_checked_ = 0, over_range_ = 0;
  std::optional<std::pair<std::size_t, std::size_t>> joined_;
};

}  // namespace

void add_live_bench(CLI::App& app, cli::Context& ctx) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("live", kDescription);
  cmd->add_option("--server", o->server, "uavrouted's HOST:PORT")->capture_default_str();
  cmd->add_option("--uavs", o->uavs, "M, UAVs")
      ->check(cli::whole_number(1, 1000))
      ->capture_default_str();
  cmd->add_option("--bases", o->bases, "B, bases the UAVs start from (and return to)")
      ->check(cli::whole_number(1, 1000))
      ->capture_default_str();
  cmd->add_option("--destinations", o->destinations, "N, destinations at the start")
      ->check(cli::whole_number(0, 1'000'000))
      ->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "S, length of the stream")
      ->check(cli::number_in(1, 86400))
      ->capture_default_str();
  cmd->add_option("--sample", o->sample, "K, seconds between samples")
      ->check(cli::number_in(1, 86400))
      ->capture_default_str();
  cmd->add_option("--speed", o->speed, "V, the UAVs' speed (m/s)")
      ->check(cli::number_in(0.1, 1000))
      ->capture_default_str();
  cmd->add_option("--side", o->side, "L, the side of the square (m)")
      ->check(cli::number_in(10, 1e7))
      ->capture_default_str();
  cmd->add_option("--objective", o->objective, "what the mission minimises")
      ->check(CLI::IsMember({"total", "makespan"}))
      ->capture_default_str();
  cmd->add_option("--range", o->range, "R, each UAV's range at the start (m; 0: none)")
      ->check(cli::number_in(0, 1e12))
      ->capture_default_str();
  cmd->add_option("--join", o->join, "T, a UAV with range R joins after T seconds (0: none)")
      ->check(cli::number_in(0, 86400))
      ->capture_default_str();
  cmd->add_option("--max-uavs", o->max_uavs, "P, fly at most P UAVs (0: no cap)")
      ->check(cli::whole_number(0, 10000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "random seed")
      ->check(cli::whole_number(0, 1LL << 62))
      ->capture_default_str();
  cli::on_run(cmd, ctx, [o] { return LiveRun(*o).run(); });
}

}  // namespace uavroute::bench
