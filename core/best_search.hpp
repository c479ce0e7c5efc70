// The `best` pipeline on a Problem: the optimiser (optimiser.hpp) started
// from the chapter's routes, and the tightest certified lower bound.
//
//  - Start: MVA's routes (for one UAV, the better of MVA's and the
//    alternating algorithm's flight), so the result is never worse than the
//    chapter's algorithm on the same problem.
//  - Bound: the larger of the MVA forest weight W and the Lagrangian
//    root-joined forest bound (for one UAV, the Held–Karp bound of its
//    path), whose ascent gets at most a fifth of the time limit (the search
//    gets the rest; the complete-graph check of the bound, O(N²), is not
//    cut short, ~0.1 s at 5,000 destinations).
//  - Idle UAVs: a UAV given no destinations flies straight home when its
//    home is not where it is (MVA lists no route for it).
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>

#include "core/problem.hpp"
#include "core/search_instance.hpp"

namespace uavroute {

struct BestSearchOptions {
  double time_limit = 1.0;  // seconds, bound and search together; ≤ 0: none
  std::uint64_t seed = 1;
  std::uint64_t iterations = std::numeric_limits<std::uint64_t>::max();
  int headings = 16;
  const std::atomic<bool>* stop = nullptr;
};

/// Throws Error naming the field for invalid problems (validate()) and for
/// a time limit that is NaN or negative, or headings < 1.
Solution best_search(const Problem& problem, const BestSearchOptions& options = {});

/// The optimiser's view of a problem: UAV i is vehicle i (start at its
/// pose, end at its home), destination j is node j.
SearchInstance search_instance(const Problem& problem);

}  // namespace uavroute
