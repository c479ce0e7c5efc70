#include "server/protocol/qgc_plan.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/geometry.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/read.hpp"

namespace uavroute::protocol {

namespace {

constexpr int kNavWaypoint = 16;
constexpr int kNavReturnToLaunch = 20;
constexpr int kNavTakeoff = 22;
constexpr int kFrameMission = 2;
constexpr int kFrameGlobalRelativeAlt = 3;

class Items {
 public:
  explicit Items(double altitude) : altitude_(altitude) {}
  json items = json::array();

  void at(int command, const Coord& c) {
    add(command, kFrameGlobalRelativeAlt,
        {0.0, 0.0, 0.0, nullptr, c[1], c[0], altitude_});  // yaw: null, the autopilot's choice
  }
  void rtl() { add(kNavReturnToLaunch, kFrameMission, {0, 0, 0, 0, 0, 0, 0}); }

 private:
  void add(int command, int frame, json params) {
    json item = {{"type", "SimpleItem"}, {"autoContinue", true},
                 {"command", command},   {"doJumpId", items.size() + 1},
                 {"frame", frame},       {"params", std::move(params)}};
    if (frame == kFrameGlobalRelativeAlt) {
      item["Altitude"] = altitude_;
      item["AltitudeMode"] = 1;  // relative to home
      item["AMSLAltAboveTerrain"] = nullptr;
    }
    items.push_back(std::move(item));
  }
  double altitude_;
};

// Local metres between two [lon, lat] points (enough to measure turns).
Point local(const Coord& from, const Coord& to) {
  constexpr double kMetresPerDegree = 111'320.0;
  const double c = std::cos(from[1] * kPi / 180.0);
  double dlon = to[0] - from[0];
  if (dlon > 180.0) dlon -= 360.0;
  if (dlon < -180.0) dlon += 360.0;
  return {dlon * c * kMetresPerDegree, (to[1] - from[1]) * kMetresPerDegree};
}

// The line's points where the track has turned by `step` radians since the
// last waypoint (a stop or an earlier turn point); stops are not marked.
std::vector<bool> turn_points(const std::vector<Coord>& line, double step,
                              const std::vector<bool>& is_stop) {
  std::vector<bool> out(line.size(), false);
  if (step <= 0.0) return out;
  double turned = 0.0;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const Point a = local(line[i - 1], line[i]), b = local(line[i], line[i + 1]);
    if ((a.x != 0.0 || a.y != 0.0) && (b.x != 0.0 || b.y != 0.0)) {
      turned += std::fabs(wrap_pi(std::atan2(b.y, b.x) - std::atan2(a.y, a.x)));
    }
    if (is_stop[i]) {
      turned = 0.0;
    } else if (turned >= step) {
      out[i] = true;
      turned = 0.0;
    }
  }
  return out;
}

void check_position(const json& lat, const json& lon, const std::string& where,
                    std::vector<std::string>& problems) {
  if (!lat.is_number() || !lon.is_number()) {
    problems.push_back(where + ": latitude and longitude are numbers");
  } else if (std::fabs(lat.get<double>()) > 90.0 || std::fabs(lon.get<double>()) > 180.0) {
    problems.push_back(where + ": position out of range");
  }
}

void check_item(const json& item, std::size_t i, std::vector<std::string>& problems) {
  const std::string w = "mission.items[" + std::to_string(i) + "]";
  if (!item.is_object()) {
    problems.push_back(w + ": not an object");
    return;
  }
  if (peek_string(item, "type") != "SimpleItem") return;  // complex items have their own keys
  if (!item.contains("autoContinue") || !item.at("autoContinue").is_boolean())
    problems.push_back(w + ": autoContinue (boolean)");
  for (const char* key : {"command", "frame"}) {
    if (!item.contains(key) || !item.at(key).is_number_integer())
      problems.push_back(w + ": " + key + " (integer)");
  }
  if (peek_integer(item, "doJumpId", -1) != static_cast<long long>(i + 1))
    problems.push_back(w + ": doJumpId counts from 1");
  if (!item.contains("params") || !item.at("params").is_array() || item.at("params").size() != 7) {
    problems.push_back(w + ": seven params");
    return;
  }
  for (const json& p : item.at("params")) {
    if (!p.is_number() && !p.is_null()) problems.push_back(w + ": params are numbers or null");
  }
  if (peek_integer(item, "frame", 0) == kFrameGlobalRelativeAlt)
    check_position(item.at("params")[4], item.at("params")[5], w, problems);
}

}  // namespace

json plan_from_map(const MapView& v, const std::string& uav, const PlanOptions& o) {
  if (!v.geographic) {
    throw ProtocolError(kInvalidParams, "frame",
                        "a plan's waypoints are WGS84: give the mission \"frame\": \"wgs84\", or "
                        "an origin to place the plane on the Earth (--origin LAT,LON)");
  }
  const MapView::Uav* u = nullptr;
  for (const MapView::Uav& x : v.uavs)
    if (x.id == uav) u = &x;
  if (!u) throw ProtocolError(kUnknownId, "uav", "no UAV '" + uav + "'");
  const MapView::Route* route = nullptr;
  for (const MapView::Route& r : v.routes)
    if (r.uav == uav) route = &r;

  Items items(o.altitude);
  if (o.takeoff && u->at == u->home) items.at(kNavTakeoff, u->at);
  if (route && !route->line.empty()) {
    // The stops are the line's points that are destinations, in order.
    std::vector<bool> is_stop(route->line.size(), false);
    std::size_t next = 0;
    for (std::size_t i = 0; i < route->line.size() && next < route->sequence.size(); ++i) {
      for (const MapView::Destination& d : v.destinations) {
        if (d.id == route->sequence[next] && d.at == route->line[i]) {
          is_stop[i] = true;
          ++next;
          break;
        }
      }
    }
    const std::vector<bool> turns =
        turn_points(route->line, o.arc_step_degrees * kPi / 180.0, is_stop);
    for (std::size_t i = 1; i < route->line.size(); ++i) {
      if (is_stop[i] || turns[i]) items.at(kNavWaypoint, route->line[i]);
    }
  }
  items.rtl();
  const bool fixed_wing = u->turn_radius > 0.0;
  json mission = {{"version", 2},
                  {"firmwareType", o.firmware_type},
                  {"vehicleType", fixed_wing ? 1 : 2},
                  {"cruiseSpeed", o.cruise_speed},
                  {"hoverSpeed", o.hover_speed},
                  {"globalPlanAltitudeMode", 1},
                  {"plannedHomePosition", json::array({u->home[1], u->home[0], 0.0})},
                  {"items", std::move(items.items)}};
  return {{"fileType", "Plan"},
          {"version", 1},
          {"groundStation", "uavroute"},
          {"mission", std::move(mission)},
          {"geoFence", {{"circles", json::array()}, {"polygons", json::array()}, {"version", 2}}},
          {"rallyPoints", {{"points", json::array()}, {"version", 2}}}};
}

std::vector<GeoPoint> waypoints_from_plan(const json& plan) {
  if (!plan.is_object()) bad_field("plan", "expected a JSON object");
  if (read_string(plan, "", "fileType") != "Plan") bad_field("fileType", "expected \"Plan\"");
  const json& mission = read_object(plan, "", "mission");
  const json& items = read_array(mission, "mission", "items", true);
  std::vector<GeoPoint> out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string w = index_path("mission.items", i);
    const json& item = items[i];
    if (!item.is_object()) bad_field(w, "expected an object");
    // Complex items (surveys, corridor scans) have no single waypoint.
    if (peek_string(item, "type") != "SimpleItem") continue;
    if (read_integer(item, w, "command", 0, 65535) != kNavWaypoint) continue;
    const json& params = read_array(item, w, "params", true);
    if (params.size() != 7 || !params[4].is_number() || !params[5].is_number()) {
      bad_field(field_path(w, "params"), "seven params with latitude and longitude at 5 and 6");
    }
    const LatLon at{params[4].get<double>(), params[5].get<double>()};
    try {
      check_lat_lon(at, field_path(w, "params"));
    } catch (const Error& e) {
      throw from_core(e);
    }
    if (out.size() >= kMaxImportPoints) {
      throw ProtocolError(kLimitExceeded, "mission.items",
                          "more than " + std::to_string(kMaxImportPoints) + " waypoints");
    }
    out.push_back({"wp" + std::to_string(out.size() + 1), at});
  }
  return out;
}

std::vector<std::string> plan_problems(const json& plan) {
  std::vector<std::string> problems;
  auto need = [&](const json& j, const char* key, const char* what) {
    if (!j.is_object() || !j.contains(key)) {
      problems.push_back(std::string(key) + ": missing (" + what + ")");
      return false;
    }
    return true;
  };
  if (!plan.is_object()) return {"not a JSON object"};
  if (peek_string(plan, "fileType") != "Plan") problems.push_back("fileType: must be \"Plan\"");
  if (peek_integer(plan, "version", 0) != 1) problems.push_back("version: must be 1");
  if (!need(plan, "mission", "object")) return problems;
  const json& m = plan.at("mission");
  if (peek_integer(m, "version", 0) != 2) problems.push_back("mission.version: must be 2");
  for (const char* key : {"firmwareType", "vehicleType"}) {
    if (need(m, key, "integer") && !m.at(key).is_number_integer())
      problems.push_back(std::string("mission.") + key + ": an integer");
  }
  for (const char* key : {"cruiseSpeed", "hoverSpeed"}) {
    if (need(m, key, "number") && !m.at(key).is_number())
      problems.push_back(std::string("mission.") + key + ": a number");
  }
  if (need(m, "plannedHomePosition", "[lat, lon, alt]")) {
    const json& h = m.at("plannedHomePosition");
    if (!h.is_array() || h.size() != 3) {
      problems.push_back("mission.plannedHomePosition: [lat, lon, alt]");
    } else {
      check_position(h[0], h[1], "mission.plannedHomePosition", problems);
    }
  }
  if (need(m, "items", "array")) {
    const json& items = m.at("items");
    if (!items.is_array() || items.empty()) {
      problems.push_back("mission.items: an array of one item or more");
    } else {
      for (std::size_t i = 0; i < items.size(); ++i)
        check_item(items[i], i, problems);
    }
  }
  return problems;
}

}  // namespace uavroute::protocol
