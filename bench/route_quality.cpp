#include "bench/route_quality.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/best_search.hpp"
#include "core/geometry.hpp"
#include "core/routing.hpp"

namespace uavroute::bench {

namespace {

using Clock = std::chrono::steady_clock;

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// EUC_2D coordinates of a TSPLIB file, or empty.
std::vector<Point> read_tsplib(const std::string& path) {
  std::istringstream in(slurp(path));
  std::string line;
  std::vector<Point> p;
  bool coords = false;
  while (std::getline(in, line)) {
    if (line.find("NODE_COORD_SECTION") != std::string::npos) {
      coords = true;
      continue;
    }
    if (line.find("EOF") != std::string::npos) break;
    std::istringstream ss(line);
    long id;
    double x, y;
    if (coords && ss >> id >> x >> y) p.push_back({x, y});
  }
  return p;
}

Problem one_uav(const std::vector<Point>& p) {
  Problem problem;
  problem.uavs.push_back({"uav", {p[0].x, p[0].y, 0.0}, 0.0, 0.0, std::nullopt});
  for (std::size_t i = 1; i < p.size(); ++i)
    problem.destinations.push_back({"c" + std::to_string(i + 1), p[i]});
  return problem;
}

// TSPLIB's length: each edge rounded to the nearest integer.
long nint_length(const Problem& p, const Solution& s) {
  long total = 0;
  for (const Route& r : s.routes) {
    Point at = p.uavs[r.uav].pose.point();
    for (std::size_t d : r.sequence) {
      total += std::lround(distance(at, p.destinations[d].at));
      at = p.destinations[d].at;
    }
    total += std::lround(distance(at, p.uavs[r.uav].home_pose().point()));
  }
  return total;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

void tsplib_quality_table(const QualityOptions& a) {
  std::map<std::string, std::pair<long, long>> optima;
  const std::string readme = slurp(a.tsplib + "/README.md");
  const std::regex row(R"(\|\s*([a-zA-Z0-9]+)\s*\|\s*([0-9]+)\s*\|\s*([0-9]+)\s*\|)");
  for (auto it = std::sregex_iterator(readme.begin(), readme.end(), row);
       it != std::sregex_iterator(); ++it) {
    optima[(*it)[1]] = {std::stol((*it)[2]), std::stol((*it)[3])};
  }
  std::printf("## One UAV, r = 0: best against the TSPLIB optimum\n\n");
  std::printf(
      "best after %.0f s (median of %d runs; min–max) and after %.0f s; bound: the\n"
      "certified lower bound (unrounded lengths) against the unrounded length of the\n"
      "best tour found, so `gap` bounds the distance to the optimum from above.\n\n",
      a.seconds, a.repeat, a.long_seconds);
  std::printf(
      "| instance | cities | optimum | best %.0f s | above | spread | best %.0f s | above "
      "| bound | gap |\n|---|---|---|---|---|---|---|---|---|---|\n",
      a.seconds, a.long_seconds);
  double worst = 0.0, sum = 0.0, worst_long = 0.0, sum_long = 0.0, worst_gap = 0.0;
  int count = 0;
  for (const auto& [name, info] : optima) {
    if (static_cast<std::size_t>(info.first) > a.max_cities) continue;
    const std::string path = a.tsplib + "/" + name + ".tsp";
    if (!std::filesystem::exists(path)) continue;
    const Problem p = one_uav(read_tsplib(path));
    const double opt = static_cast<double>(info.second);
    std::vector<double> above;
    double bound = 0.0, best_real = 1e300;
    for (int k = 1; k <= a.repeat; ++k) {
      BestSearchOptions o;
      o.time_limit = a.seconds;
      o.seed = static_cast<std::uint64_t>(k);
      const Solution s = best_search(p, o);
      above.push_back(100.0 * (static_cast<double>(nint_length(p, s)) / opt - 1.0));
      bound = std::max(bound, s.lower_bound);
      best_real = std::min(best_real, s.cost);
    }
    double long_above = 0.0;
    if (a.long_seconds > 0.0) {
      BestSearchOptions o;
      o.time_limit = a.long_seconds;
      const Solution s = best_search(p, o);
      long_above = 100.0 * (static_cast<double>(nint_length(p, s)) / opt - 1.0);
      bound = std::max(bound, s.lower_bound);
      best_real = std::min(best_real, s.cost);
    }
    const double med = median(above);
    const double gap = 100.0 * (best_real / bound - 1.0);
    worst = std::max(worst, *std::max_element(above.begin(), above.end()));
    sum += med, worst_long = std::max(worst_long, long_above), sum_long += long_above;
    worst_gap = std::max(worst_gap, gap);
    ++count;
    std::printf("| %s | %ld | %ld | %.0f | %.2f%% | %.2f–%.2f%% | %s | %.2f%% | %.1f | %.2f%% |\n",
                name.c_str(), info.first, info.second, opt * (1 + med / 100), med,
                *std::min_element(above.begin(), above.end()),
                *std::max_element(above.begin(), above.end()),
                a.long_seconds > 0.0
                    ? std::to_string(std::lround(opt * (1 + long_above / 100))).c_str()
                    : "–",
                long_above, bound, gap);
    std::fflush(stdout);
  }
  if (count == 0) {
    std::printf("(no instances found in %s)\n\n", a.tsplib.c_str());
    return;
  }
  std::printf(
      "\n%.0f s: worst run %.2f%%, mean of medians %.2f%%; %.0f s: worst %.2f%%, mean "
      "%.2f%%; largest certified gap %.2f%%\n\n",
      a.seconds, worst, sum / count, a.long_seconds, worst_long, sum_long / count, worst_gap);
}

}  // namespace uavroute::bench
