// The route-quality tables of docs/benchmarks.md: `best` (the optimiser in
// the configuration users get, with a time limit) against known optima, the
// certified lower bounds and the chapter's algorithms. Plain functions that
// print Markdown to stdout, for any benchmark program to call.
#pragma once

#include <cstddef>
#include <string>

namespace uavroute::bench {

struct QualityOptions {
  std::string tsplib = "../shared/instances/tsplib";  // instances and README.md with optima
  std::size_t max_cities = 1002;
  double seconds = 1.0;        // best's time limit
  double long_seconds = 10.0;  // a longer run (0: none)
  int repeat = 3;              // runs (seeds 1 .. repeat) at `seconds`
  std::string export_dir;      // fleet instances written here as text (empty: none)
};

/// One UAV at the first city of each TSPLIB instance, r = 0: best after
/// `seconds` (median of `repeat` seeds, spread) and after `long_seconds`,
/// in TSPLIB lengths; the certified bound against the best tour found.
void tsplib_quality_table(const QualityOptions& options);
/// Random uniform fleets (5 bases / 100, 10 UAVs at one base / 200, 20
/// bases / 1,000, 50 bases / 5,000): best against MVA, the forest weight
/// and the certified bound, with time and peak memory.
void fleet_quality_table(const QualityOptions& options);
/// Spacing 1, 2, 4 r, 200 destinations: best against alternating / MVA.
void dubins_quality_table(const QualityOptions& options);
/// A live mission's served routes after 2,000 changes and its idle
/// improvement, against best from scratch.
void live_quality_table();

}  // namespace uavroute::bench
