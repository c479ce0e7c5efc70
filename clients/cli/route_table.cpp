#include "clients/cli/route_table.hpp"

#include <cstdio>

namespace uavroute::cli {

using nlohmann::json;

namespace {

// The table shows this many destinations of a route; --json shows all.
constexpr std::size_t kShownStops = 12;

std::string sequence_text(const json& sequence) {
  std::string out;
  std::size_t shown = 0;
  for (const auto& id : sequence) {
    if (shown++ == kShownStops) {
      out += " ... (" + std::to_string(sequence.size()) + " in all)";
      break;
    }
    out += (out.empty() ? "" : " ") + id.get<std::string>();
  }
  return out;
}

bool any_end_elsewhere(const json& routes) {
  for (const auto& r : routes) {
    if (r.value("end", std::string("home")) != "home") return true;
  }
  return false;
}

}  // namespace

std::string cost_summary(const json& result) {
  const double cost = result.at("cost").get<double>();
  const double lb = result.at("lower_bound").get<double>();
  char buf[160];
  // A makespan is a time (seconds); total costs are lengths.
  const bool time = result.value("objective", std::string("total")) == "makespan";
  std::snprintf(buf, sizeof buf, "%scost %.1f %s  lower bound %.1f %s", time ? "makespan " : "",
                cost, time ? "s" : "m", lb, time ? "s" : "m");
  std::string out = buf;
  // gap = cost / lower bound − 1; undefined for a zero bound (nothing to fly).
  const json gap = result.contains("gap") ? result.at("gap") : json(nullptr);
  if (gap.is_number()) {
    std::snprintf(buf, sizeof buf, "  gap %.1f%%", 100.0 * gap.get<double>());
    out += buf;
  } else if (!result.contains("gap") && lb > 0) {
    std::snprintf(buf, sizeof buf, "  gap %.1f%%", 100.0 * (cost / lb - 1.0));
    out += buf;
  }
  return out;
}

void print_route_rows(const json& routes) {
  const bool ends = any_end_elsewhere(routes);
  const bool times = !routes.empty() && routes.front().contains("time");
  std::printf("%-12s %6s %12s", "uav", "stops", "length (m)");
  if (times) std::printf(" %10s", "time (s)");
  if (ends) std::printf("  %-8s", "end");
  std::printf("  %s\n", "sequence");
  for (const auto& r : routes) {
    const std::string uav = r.at("uav").get<std::string>();
    const std::size_t stops = r.at("sequence").size();
    std::printf("%-12s %6zu %12.1f", uav.c_str(), stops, r.at("length").get<double>());
    if (times) std::printf(" %10.1f", r.value("time", 0.0));
    if (ends) std::printf("  %-8s", r.value("end", std::string("home")).c_str());
    const std::string seq = r.value("range_short", false)
                                ? std::string("(range short: straight home)")
                                : sequence_text(r.at("sequence"));
    std::printf("  %s\n", seq.c_str());
  }
}

void print_unassigned(const json& result) {
  if (!result.contains("unassigned") || result.at("unassigned").empty()) return;
  std::string left;
  for (const auto& u : result.at("unassigned")) {
    left += (left.empty() ? "" : ", ") + u.at("id").get<std::string>() + " (" +
            u.at("reason").get<std::string>() + ")";
  }
  std::printf("unassigned: %s\n", left.c_str());
}

void print_routes_table(const std::string& title, const json& result) {
  std::printf("%s  %s\n", title.c_str(), cost_summary(result).c_str());
  print_route_rows(result.at("routes"));
  print_unassigned(result);
}

void print_verify(const json& v) {
  const std::string detail = v.value("detail", std::string());
  std::printf(
      "verify: %s (incremental W %.3f, rebuilt W %.3f; served %.1f m, MVA %.1f m; %.2f ms "
      "to rebuild)%s%s\n",
      v.at("ok").get<bool>() ? "ok" : "FAILED", v.at("incremental_weight").get<double>(),
      v.at("rebuilt_weight").get<double>(), v.at("served_cost").get<double>(),
      v.at("mva_cost").get<double>(), v.at("rebuild_ms").get<double>(), detail.empty() ? "" : " ",
      detail.c_str());
}

}  // namespace uavroute::cli
