// The continuous optimiser: background threads that keep improving every
// mission's served plan while the mission runs — under a steady stream of
// changes, not only when idle (docs/incremental.md, "The optimiser").
//
// Each round takes one mission in turn: a copy of its plan is taken under
// the mission's lock (O(n), well under a millisecond for thousands of
// destinations), searched without the lock for a slice of time, and handed
// back; the mission serves the result only if its destinations and UAVs are
// still those of the copy and the result, flown from the current poses, is
// shorter (Mission::apply_plan). A change therefore never waits for the
// optimiser longer than the copy or the hand-back. A mission whose last
// slices found nothing is left alone until it changes.
//
// Its share of the CPU is an option: after a slice of t ms each thread rests
// t · (1 − share) / share ms. The threads also run at a lower priority
// (niceness) than the request threads: when the cores are busy, a change
// waiting for one is scheduled before the optimiser.
#pragma once

#include <atomic>
#include <thread>
#include <vector>

namespace uavroute::server {

class Service;

struct PlanOptimiserOptions {
  int threads = 1;
  double share = 0.5;      // of one core per thread, in (0, 1]
  double slice_ms = 25.0;  // the search time of one round
  int nice = 0;            // the threads' niceness, 0-19 (Linux: per thread)
  int headings = 16;       // the heading DP's evenly spaced candidates per stop
};

class PlanOptimiser {
 public:
  PlanOptimiser(Service& service, PlanOptimiserOptions options);
  ~PlanOptimiser();
  PlanOptimiser(const PlanOptimiser&) = delete;
  PlanOptimiser& operator=(const PlanOptimiser&) = delete;

  void start();
  /// Stops every thread within a slice (the search sees the flag at once).
  void stop();

 private:
  void run();

  Service& service_;
  PlanOptimiserOptions options_;
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

}  // namespace uavroute::server
