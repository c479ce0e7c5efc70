// The continuous optimiser's side of the service: one round on one mission.
#include <spdlog/spdlog.h>

#include <algorithm>

#include "core/routing.hpp"
#include "incremental/plan_search.hpp"
#include "server/service.hpp"

namespace uavroute::server {

namespace {

// Slices in a row without a gain after which a mission waits for a change.
constexpr int kQuietSlices = 6;
// Every kColdEvery-th search of a mission without ranges starts from
// scratch, as `best` does, for kColdSlices slices' time: warm slices keep
// the plan near a local optimum, a cold search can find another basin. It
// outlives the changes that come meanwhile; apply_rebased_plan brings its
// plan to the current state.
constexpr std::uint64_t kColdEvery = 80;
constexpr double kColdSlices = 40.0;

}  // namespace

bool Service::needs_search(const Entry& e) const {
  if (e.state != State::live || e.mission.destination_count() == 0) return false;
  return e.searched_epoch != e.mission.plan_epoch() || e.quiet_slices < kQuietSlices;
}

bool Service::optimise_next(double slice_ms, const std::atomic<bool>* stop, int headings) {
  // The next mission after the last one, in name order, that may improve.
  std::vector<std::pair<std::string, EntryPtr>> all;
  {
    std::lock_guard<std::mutex> g(registry_lock_);
    all.assign(missions_.begin(), missions_.end());
  }
  if (all.empty()) return false;
  std::string after;
  {
    std::lock_guard<std::mutex> g(cursor_lock_);
    after = cursor_;
  }
  std::size_t first = 0;
  while (first < all.size() && all[first].first <= after)
    ++first;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const auto& [name, e] = all[(first + k) % all.size()];
    PlanJob job;
    bool warm = false, cold_turn = false;
    {
      std::unique_lock<std::mutex> lock(e->lock, std::try_to_lock);
      if (!lock.owns_lock()) continue;  // busy with a change: the next one
      if (!needs_search(*e)) {
        if (e->state == State::live && e->bound_version != e->mission.state_version() &&
            e->mission.uav_count() == 1) {
          lock.unlock();
          tighten_bound(name, e);
          return true;
        }
        continue;
      }
      job = e->mission.plan_job();
      warm = e->searched;
      cold_turn = ++e->slices % kColdEvery == 0;
    }
    {
      std::lock_guard<std::mutex> g(cursor_lock_);
      cursor_ = name;
    }
    PlanSearchOptions o;
    o.seconds = slice_ms / 1000.0;
    o.seed = job.epoch * 7919 + static_cast<std::uint64_t>(e->quiet_slices) + 1;
    o.stop = stop;
    o.headings = headings;
    // The first slice sweeps every destination; later ones, on a plan kept
    // close to a local optimum by the slices before and by the local
    // repairs, go straight to ruin and recreate.
    o.warm = warm;
    if (cold_turn && !job.destinations.empty() &&
        std::none_of(job.vehicles.begin(), job.vehicles.end(),
                     [](const Uav& u) { return u.max_length.has_value(); })) {
      o.cold = true;
      o.seconds = kColdSlices * slice_ms / 1000.0;
    }
    const PlanSearchResult r = search_plan(job, o);
    const auto asked = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(e->lock);
    const auto held = std::chrono::steady_clock::now();
    if (e->state != State::live) return true;
    e->searched = true;
    if (e->searched_epoch != job.epoch) {
      e->searched_epoch = job.epoch;
      e->quiet_slices = 0;
    }
    ChangeResult change{e->mission.version(), {}};
    if (r.improved && reserve_for_improvement(*e)) {
      change = e->mission.apply_plan(job, r.routes, r.headings);
    }
    if (change.changed_uavs.empty()) {
      ++e->quiet_slices;
    } else {
      e->quiet_slices = 0;
      e->searched_epoch = e->mission.plan_epoch();
      notify(*e, name, change);
    }
    const auto ms = [](auto a, auto b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    spdlog::debug("mission '{}': optimiser hand-back: lock {:.3f} ms, held {:.3f} ms ({} routes)",
                  name, ms(asked, held), ms(held, std::chrono::steady_clock::now()),
                  change.changed_uavs.size());
    return true;
  }
  return false;
}

void Service::tighten_bound(const std::string& name, const EntryPtr& e) {
  // The Held–Karp bound of a one-UAV mission, computed without the lock and
  // kept only if the mission has not changed meanwhile.
  Point start, home;
  std::vector<Point> points;
  double known = 0.0;
  std::uint64_t version = 0;
  {
    std::lock_guard<std::mutex> lock(e->lock);
    if (e->state != State::live) return;
    const Problem p = e->mission.problem();
    start = p.uavs[0].pose.point();
    home = p.uavs[0].home_pose().point();
    for (const Destination& d : p.destinations)
      points.push_back(d.at);
    known = e->mission.cost();
    version = e->mission.state_version();
    e->bound_version = version;
  }
  const Length bound = held_karp_path_bound(start, points, home, known);
  std::lock_guard<std::mutex> lock(e->lock);
  if (e->state == State::live && e->mission.state_version() == version) {
    e->mission.set_tight_bound(version, bound);
    spdlog::debug("mission '{}': Held–Karp bound {:.1f} m", name, bound);
  }
}

}  // namespace uavroute::server
