#include "clients/cli/problem_json.hpp"

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "server/json_fields.hpp"

namespace uavroute::cli {

using nlohmann::json;
using namespace json_fields;

Problem problem_from_json(const json& j) {
  if (!j.is_object()) bad("problem", "expected an object");
  only_fields(j, "", {"uavs", "destinations", "terminals", "max_uavs"});
  Problem p;
  const json& uavs = array(j, "", "uavs");
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const std::string w = "uavs[" + std::to_string(i) + "]";
    const json& u = uavs[i];
    only_fields(u, w, {"id", "x", "y", "heading", "turn_radius", "fixed_cost", "home"});
    Uav uav;
    uav.id = text(u, w, "id");
    uav.pose = {number(u, w, "x"), number(u, w, "y"), number(u, w, "heading", 0.0)};
    uav.turn_radius = number(u, w, "turn_radius", 0.0);
    uav.fixed_cost = number(u, w, "fixed_cost", 0.0);
    if (u.contains("home")) {
      const json& h = u.at("home");
      only_fields(h, w + ".home", {"x", "y", "heading"});
      uav.home = Pose{number(h, w + ".home", "x"), number(h, w + ".home", "y"),
                      number(h, w + ".home", "heading", 0.0)};
    }
    p.uavs.push_back(std::move(uav));
  }
  // Destinations and terminals are both an id and a point.
  auto points = [&](const char* key, auto& out) {
    const json& items = array(j, "", key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string w = std::string(key) + "[" + std::to_string(i) + "]";
      only_fields(items[i], w, {"id", "x", "y"});
      out.push_back(
          {text(items[i], w, "id"), {number(items[i], w, "x"), number(items[i], w, "y")}});
    }
  };
  points("destinations", p.destinations);
  points("terminals", p.terminals);
  if (j.contains("max_uavs")) {
    const json& v = j.at("max_uavs");
    if (!v.is_number_integer() || v.get<long long>() < 0) {
      bad("max_uavs", "expected a whole number >= 0");
    }
    p.max_uavs = v.get<std::size_t>();
  }
  validate(p);
  return p;
}

json solution_to_json(const Problem& problem, const Solution& s) {
  json routes = json::array();
  for (const Route& r : s.routes) {
    json seq = json::array();
    for (std::size_t d : r.sequence)
      seq.push_back(problem.destinations[d].id);
    const std::string end = r.terminal ? problem.terminals[*r.terminal].id : "home";
    json legs = json::array();
    for (const Leg& l : r.legs) {
      legs.push_back({{"to", l.to == Leg::kEnd ? end : problem.destinations[l.to].id},
                      {"word", std::string(word_name(l.word))},
                      {"length", l.length},
                      {"arrival_heading", l.arrival_heading}});
    }
    routes.push_back({{"uav", problem.uavs[r.uav].id},
                      {"sequence", seq},
                      {"end", end},
                      {"length", r.length},
                      {"legs", legs}});
  }
  json out = {{"algorithm", s.algorithm},
              {"cost", s.cost},
              {"lower_bound", s.lower_bound},
              {"routes", routes}};
  // gap = cost / lower bound − 1: how far from optimal, at worst.
  out["gap"] = s.lower_bound > 0 ? json(s.cost / s.lower_bound - 1.0) : json(nullptr);
  return out;
}

Problem problem_from_tsplib(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  long line_no = 0;
  bool coords = false;
  bool euc2d = false;
  long dimension = -1;
  Problem p;
  auto fail = [&](const std::string& reason) {
    throw Error(Errc::invalid_argument, "line " + std::to_string(line_no), reason);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line.rfind("EOF", 0) == 0) break;
    if (!coords) {
      const auto colon = line.find(':');
      std::string key = line.substr(0, colon);
      key.erase(key.find_last_not_of(" \t") + 1);
      std::string value = colon == std::string::npos ? "" : line.substr(colon + 1);
      value.erase(0, value.find_first_not_of(" \t"));
      value.erase(value.find_last_not_of(" \t") + 1);
      if (key == "NODE_COORD_SECTION") {
        if (!euc2d) fail("only EDGE_WEIGHT_TYPE : EUC_2D is supported");
        coords = true;
      } else if (key == "EDGE_WEIGHT_TYPE") {
        euc2d = value == "EUC_2D";
        if (!euc2d) fail("EDGE_WEIGHT_TYPE " + value + " is not supported (EUC_2D only)");
      } else if (key == "DIMENSION") {
        char* end = nullptr;
        dimension = std::strtol(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || dimension < 0) fail("DIMENSION: not a whole number");
      }
      continue;
    }
    std::istringstream ls(line);
    std::string id;
    double x = 0.0;
    double y = 0.0;
    if (!(ls >> id >> x >> y)) fail("expected 'index x y'");
    if (p.uavs.empty()) {
      p.uavs.push_back({"city" + id, {x, y, 0.0}, 0.0, 0.0, std::nullopt});
    } else {
      p.destinations.push_back({id, {x, y}});
    }
  }
  if (!coords) throw Error(Errc::invalid_argument, "NODE_COORD_SECTION", "missing");
  const long cities = static_cast<long>(p.destinations.size() + p.uavs.size());
  if (dimension >= 0 && cities != dimension) {
    throw Error(Errc::invalid_argument, "DIMENSION",
                "says " + std::to_string(dimension) + " but " + std::to_string(cities) +
                    " cities are listed");
  }
  validate(p);
  return p;
}

long long tsplib_length(const Problem& problem, const Solution& s) {
  long long total = 0;
  for (const Route& r : s.routes) {
    Point at = problem.uavs[r.uav].pose.point();
    for (std::size_t d : r.sequence) {
      total += std::llround(distance(at, problem.destinations[d].at));
      at = problem.destinations[d].at;
    }
    total += std::llround(distance(at, problem.uavs[r.uav].home_pose().point()));
  }
  return total;
}

}  // namespace uavroute::cli
