#include "server/plan_optimiser.hpp"

#include <spdlog/spdlog.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "server/service.hpp"

namespace uavroute::server {

PlanOptimiser::PlanOptimiser(Service& service, PlanOptimiserOptions options)
    : service_(service), options_(options) {}

PlanOptimiser::~PlanOptimiser() {
  stop();
}

void PlanOptimiser::start() {
  stop_ = false;
  for (int i = 0; i < options_.threads; ++i)
    threads_.emplace_back([this] { run(); });
}

void PlanOptimiser::stop() {
  stop_ = true;
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

void PlanOptimiser::run() {
  using Clock = std::chrono::steady_clock;
  // On Linux a thread's niceness is its own: this thread only.
  if (options_.nice > 0 &&
      setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), options_.nice) != 0) {
    spdlog::warn("optimiser: niceness {} not set: {}", options_.nice, std::strerror(errno));
  }
  while (!stop_) {
    const auto t0 = Clock::now();
    bool worked = false;
    try {
      worked = service_.optimise_next(options_.slice_ms, &stop_, options_.headings);
    } catch (const std::exception& e) {
      spdlog::error("optimiser: {}", e.what());
    }
    const double busy = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    // Rest in proportion to the work done (the CPU share), or a while when
    // no mission needed anything.
    double rest = worked ? busy * (1.0 - options_.share) / options_.share : 50.0;
    while (rest > 0.0 && !stop_) {
      const double step = std::min(rest, 10.0);
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(step));
      rest -= step;
    }
  }
}

}  // namespace uavroute::server
