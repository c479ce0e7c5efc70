// Shortest Dubins path: the six-word baseline against the fast method,
// on the same pre-drawn pose pairs in the same run; the ratios of the
// medians are printed at the end.
//   build/bin/dubins_bench
// runs 9 repetitions of each, interleaved at random (so a burst of load on
// a shared machine falls on both methods alike), and reports aggregates.
// Any --benchmark_* flag given replaces these defaults.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/dubins.hpp"

namespace {

using uavroute::Pose;

struct Pair {
  Pose a, b;
  double r;
};

// max_sep: separations uniform in [0, max_sep · r].
std::vector<Pair> draw(double max_sep) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Pair> v(4096);
  for (auto& p : v) {
    p.r = 0.1 * std::pow(1000.0, u(rng));
    const double d = max_sep * p.r * u(rng);
    const double dir = uavroute::kTwoPi * u(rng);
    p.a = {100 * u(rng), 100 * u(rng), uavroute::kTwoPi * u(rng)};
    p.b = {p.a.x + d * std::cos(dir), p.a.y + d * std::sin(dir), uavroute::kTwoPi * u(rng)};
  }
  return v;
}

template <typename F>
void run(benchmark::State& state, F f) {
  const auto pairs = draw(static_cast<double>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const Pair& p = pairs[i++ & 4095];
    benchmark::DoNotOptimize(f(p.a, p.b, p.r));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_six_words(benchmark::State& s) {
  run(s, [](const Pose& a, const Pose& b, double r) {
    return uavroute::dubins_shortest_all_words(a, b, r).length();
  });
}
void BM_fast(benchmark::State& s) {
  run(s, [](const Pose& a, const Pose& b, double r) {
    return uavroute::dubins_shortest(a, b, r).length();
  });
}
void BM_fast_length_only(benchmark::State& s) {
  run(s, [](const Pose& a, const Pose& b, double r) { return uavroute::dubins_distance(a, b, r); });
}

}  // namespace

// Argument: the largest separation in turning radii (4: close, 50: mission-like).
BENCHMARK(BM_six_words)->Arg(4)->Arg(50);
BENCHMARK(BM_fast)->Arg(4)->Arg(50);
BENCHMARK(BM_fast_length_only)->Arg(4)->Arg(50);

namespace {

// The console output, plus each run's time per call kept by name (the
// median when repetitions are aggregated, else the last run).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      ns_[r.run_name.str()] = r.GetAdjustedRealTime();
    }
  }
  void print_ratios() const {
    for (const char* arg : {"4", "50"}) {
      const auto base = ns_.find(std::string("BM_six_words/") + arg);
      const auto fast = ns_.find(std::string("BM_fast/") + arg);
      if (base == ns_.end() || fast == ns_.end()) continue;
      std::printf("ratio six words / fast, separations up to %s r: %.2fx\n", arg,
                  base->second / fast->second);
    }
  }

 private:
  std::map<std::string, double> ns_;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args(argv, argv + argc);
  bool own_flags = false;
  for (int i = 1; i < argc; ++i)
    own_flags |= std::string(argv[i]).rfind("--benchmark_", 0) == 0;
  static char reps[] = "--benchmark_repetitions=9";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  static char aggregates[] = "--benchmark_report_aggregates_only=true";
  if (!own_flags) args.insert(args.begin() + 1, {reps, interleave, aggregates});
  argc = static_cast<int>(args.size());
  args.push_back(nullptr);  // argv[argc], as main's own
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
