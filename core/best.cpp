#include "core/best.hpp"

#include "core/best_search.hpp"

namespace uavroute {

Solution solve_best(const Problem& problem, const BestOptions& options) {
  BestSearchOptions o;
  o.headings = options.headings;
  o.time_limit = options.time_limit;
  o.seed = options.seed;
  o.iterations = options.iterations;
  return best_search(problem, o);
}

}  // namespace uavroute
