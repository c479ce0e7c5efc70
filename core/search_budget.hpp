// When a search must stop: an iteration count, a wall-clock deadline and a
// flag another thread may raise at any moment. The search is a fixed
// sequence of iterations for a given seed; the deadline and the flag only
// cut it short, so a run with the same seed and iteration count is the same
// run whenever neither fires.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>

namespace uavroute {

class SearchBudget {
 public:
  using Clock = std::chrono::steady_clock;

  SearchBudget() = default;
  /// `seconds` ≤ 0 or infinite: no deadline. `stop` may be null.
  SearchBudget(double seconds, std::uint64_t iterations, const std::atomic<bool>* stop)
      : iterations_(iterations), stop_(stop) {
    if (seconds > 0.0 && seconds < 1e9) {
      deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(seconds));
      timed_ = true;
    }
  }

  /// True once the flag is raised or the deadline has passed. Cheap enough
  /// to call every few microseconds: the clock is read every 16th call.
  bool expired() const {
    if (expired_) return true;
    if (stop_ != nullptr && stop_->load(std::memory_order_relaxed)) return expired_ = true;
    if (timed_ && (++calls_ & 15) == 0 && Clock::now() >= deadline_) return expired_ = true;
    return false;
  }

  /// The same, reading the clock on every call: for loops whose steps take
  /// milliseconds (the bound's ascent), where every 16th would overshoot.
  bool expired_now() const {
    if (expired_) return true;
    if (stop_ != nullptr && stop_->load(std::memory_order_relaxed)) return expired_ = true;
    if (timed_ && Clock::now() >= deadline_) return expired_ = true;
    return false;
  }

  /// Counts one iteration of the outer loop; false when none is left (or
  /// the budget expired).
  bool next_iteration() {
    if (done_ >= iterations_ || expired()) return false;
    ++done_;
    return true;
  }

  /// The same deadline and flag with an iteration count of its own (for a
  /// phase inside a larger search).
  SearchBudget child(std::uint64_t iterations) const {
    SearchBudget b = *this;
    b.iterations_ = iterations;
    b.done_ = 0;
    return b;
  }

  /// Seconds until the deadline (≥ 0), or infinity without one.
  double seconds_left() const {
    if (!timed_) return std::numeric_limits<double>::infinity();
    const double s = std::chrono::duration<double>(deadline_ - Clock::now()).count();
    return s > 0.0 ? s : 0.0;
  }

  std::uint64_t iterations_done() const { return done_; }
  std::uint64_t iterations_left() const { return iterations_ - done_; }

 private:
  std::uint64_t iterations_ = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t done_ = 0;
  const std::atomic<bool>* stop_ = nullptr;
  Clock::time_point deadline_{};
  bool timed_ = false;
  mutable bool expired_ = false;
  mutable std::uint32_t calls_ = 0;
};

}  // namespace uavroute
