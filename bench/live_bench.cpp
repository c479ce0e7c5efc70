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
};

struct Model {
  std::vector<Uav> uavs;
  std::map<std::string, Point> live;
  Problem problem() const {
    Problem p;
    p.uavs = uavs;
    for (const auto& [id, at] : live)
      p.destinations.push_back({id, at});
    return p;
  }
};

struct Sample {
  double t;
  double served;
  Problem state;
};

class LiveRun {
 public:
  explicit LiveRun(const Options& o) : o_(o), client_(o.server), rng_(o.seed), u_(0.0, o.side) {}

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
      }
      if (tick + 1 >= static_cast<long>(next_sample)) {
        record(static_cast<double>(tick + 1));
        next_sample += o_.sample;
      }
    }
    record(o_.seconds);  // right after the last change, with no pause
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
    for (std::size_t k = 0; k < o_.uavs; ++k) {
      const Point base = bases[k % bases.size()];
      Uav u{"u" + std::to_string(k),
            {base.x, base.y, 0.0},
            60.0 + 20.0 * (k % 3),
            0.0,
            Pose{base.x, base.y, 0.0}};
      model_.uavs.push_back(u);
      uavs.push_back({{"id", u.id}, {"x", base.x}, {"y", base.y}, {"turn_radius", u.turn_radius}});
    }
    for (std::size_t k = 0; k < o_.destinations; ++k) {
      const std::string id = "d" + std::to_string(next_++);
      const Point p{u_(rng_), u_(rng_)};
      model_.live[id] = p;
      dests.push_back({{"id", id}, {"x", p.x}, {"y", p.y}});
    }
    client_.call("mission.create", {{"mission", name_}, {"uavs", uavs}, {"destinations", dests}});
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
    const json r = client_.call("routes.get", {{"mission", name_}, {"uavs", {u.id}}});
    const json& seq = r["routes"][0]["sequence"];
    Point target = u.home_pose().point();
    std::string next;
    if (!seq.empty()) {
      next = seq[0].get<std::string>();
      target = model_.live.at(next);
    }
    const double d = distance(u.pose.point(), target);
    const double step = o_.speed * 1.0;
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
    timed(pose_ms_, "uavs.update",
          {{"mission", name_},
           {"uav", {{"id", u.id}, {"x", u.pose.x}, {"y", u.pose.y}, {"heading", u.pose.heading}}},
           {"visited", visited}});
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
    samples_.push_back({t, r["cost"].get<double>(), model_.problem()});
  }

  void report() {
    std::printf("mission %s: %zu UAVs at %zu bases, %zu destinations at the start, %.0f s\n",
                name_.c_str(), o_.uavs, o_.bases, o_.destinations, o_.seconds);
    const json v = client_.call("mission.verify", {{"mission", name_}});
    std::printf("verify: %s (served %.1f m, MVA %.1f m)\n", v["ok"].get<bool>() ? "ok" : "FAILED",
                v["served_cost"].get<double>(), v["mva_cost"].get<double>());
    std::printf(
        "\n| t (s) | destinations | served (m) | best from scratch (m) | served / best |\n");
    std::printf("|---|---|---|---|---|\n");
    double worst_after_10 = 0.0, last = 0.0;
    for (const Sample& s : samples_) {
      const Solution best = solve_best(s.state);
      const double ratio = s.served / best.cost;
      if (s.t > 10.0) worst_after_10 = std::max(worst_after_10, ratio);
      last = ratio;
      std::printf("| %.0f | %zu | %.0f | %.0f | %.3f |\n", s.t, s.state.destinations.size(),
                  s.served, best.cost, ratio);
      std::fflush(stdout);
    }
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
    std::printf("\nserved / best right after the last change: %.3f; worst after 10 s: %.3f\n", last,
                worst_after_10);
  }

  Options o_;
  client::Client client_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> u_;
  std::string name_;
  Model model_;
  long next_ = 0;
  std::vector<Sample> samples_;
  std::vector<double> pose_ms_, add_ms_, remove_ms_;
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
  cmd->add_option("--seed", o->seed, "random seed")
      ->check(cli::whole_number(0, 1LL << 62))
      ->capture_default_str();
  cli::on_run(cmd, ctx, [o] { return LiveRun(*o).run(); });
}

}  // namespace uavroute::bench
