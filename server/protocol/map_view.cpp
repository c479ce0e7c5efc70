#include "server/protocol/map_view.hpp"

#include <limits>
#include <map>

#include "core/error.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/read.hpp"

namespace uavroute::protocol {

namespace {

Coord read_coord(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    bad_field(where, "expected [east, north]");
  }
  return {j[0].get<double>(), j[1].get<double>()};
}

const json& read_member(const json& j, const std::string& where, const char* key) {
  if (!j.is_object()) bad_field(where, "expected an object");
  const auto it = j.find(key);
  if (it == j.end()) bad_field(field_path(where, key), "missing");
  return *it;
}

std::vector<FlownLeg> flown_legs(const Problem& p, const Route& r) {
  const Uav& u = p.uavs[r.uav];
  const Point end = r.terminal ? p.terminals[*r.terminal].at : u.home_pose().point();
  std::vector<FlownLeg> legs;
  legs.reserve(r.legs.size());
  for (const Leg& l : r.legs)
    legs.push_back({l.to == Leg::kEnd ? end : p.destinations[l.to].at, l.word, l.arrival_heading});
  return legs;
}

}  // namespace

SampleSpacing default_spacing(double turn_radius) {
  SampleSpacing s;
  s.arc = turn_radius > 0.0 ? turn_radius / 4.0 : 1.0;
  s.straight = 1000.0;
  s.max_interior = 20'000;
  return s;
}

MapView map_from_solution(const Problem& problem, const Solution& solution, const Frame& frame,
                          const std::string& name) {
  MapView v;
  v.geographic = frame.geographic();
  if (frame.geographic()) v.origin = frame.geo().origin();
  v.mission = name;
  v.cost = solution.cost;
  v.lower_bound = solution.lower_bound;
  for (const Uav& u : problem.uavs) {
    v.uavs.push_back({u.id, frame.coordinates(u.pose.point()),
                      frame.heading_out(u.pose.point(), u.pose.heading), u.turn_radius,
                      frame.coordinates(u.home_pose().point())});
  }
  std::vector<std::pair<std::string, std::size_t>> served(problem.destinations.size());
  for (const Route& r : solution.routes) {
    const Uav& u = problem.uavs[r.uav];
    MapView::Route out;
    out.uav = u.id;
    out.length = r.length;
    for (std::size_t i = 0; i < r.sequence.size(); ++i) {
      out.sequence.push_back(problem.destinations[r.sequence[i]].id);
      served[r.sequence[i]] = {u.id, i + 1};
    }
    const std::vector<FlownLeg> legs = flown_legs(problem, r);
    const Polyline line =
        route_polyline(u.pose, u.turn_radius, legs, default_spacing(u.turn_radius));
    out.capped = line.capped;
    out.line.reserve(line.points.size());
    for (const Point& q : line.points)
      out.line.push_back(frame.coordinates(q));
    v.routes.push_back(std::move(out));
  }
  for (std::size_t i = 0; i < problem.destinations.size(); ++i) {
    const Destination& d = problem.destinations[i];
    v.destinations.push_back({d.id, frame.coordinates(d.at), served[i].first, served[i].second});
    if (served[i].first.empty()) v.unassigned.push_back({d.id, "no route serves it"});
  }
  return v;
}

MapView map_from_json(const json& view) {
  if (!view.is_object()) bad_field("view", "expected an object");
  MapView v;
  const std::string frame = read_string(view, "", "frame");
  if (frame != "plane" && frame != "wgs84") bad_field("frame", "expected \"plane\" or \"wgs84\"");
  v.geographic = frame == "wgs84";
  if (view.contains("origin")) {
    const json& o = read_object(view, "", "origin");
    v.origin = LatLon{read_number(o, "origin", "lat"), read_number(o, "origin", "lon")};
  }
  v.mission = read_string(view, "", "mission");
  if (view.contains("version") && !view.at("version").is_null()) {
    v.version = static_cast<std::uint64_t>(
        read_integer(view, "", "version", 0, std::numeric_limits<long long>::max()));
  }
  v.cost = read_number(view, "", "cost");
  v.lower_bound = read_number(view, "", "lower_bound");
  const json& uavs = read_array(view, "", "uavs", true);
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    const std::string w = index_path("uavs", i);
    v.uavs.push_back({read_string(uavs[i], w, "id"),
                      read_coord(read_member(uavs[i], w, "at"), w + ".at"),
                      read_number(uavs[i], w, "heading"), read_number(uavs[i], w, "turn_radius"),
                      read_coord(read_member(uavs[i], w, "home"), w + ".home")});
  }
  const json& ds = read_array(view, "", "destinations", true);
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const std::string w = index_path("destinations", i);
    MapView::Destination d;
    d.id = read_string(ds[i], w, "id");
    d.at = read_coord(read_member(ds[i], w, "at"), w + ".at");
    if (ds[i].contains("uav")) {
      d.uav = read_string(ds[i], w, "uav");
      d.order = static_cast<std::size_t>(read_integer(ds[i], w, "order", 1, 1'000'000'000));
    }
    v.destinations.push_back(std::move(d));
  }
  const json& un = read_array(view, "", "unassigned");
  for (std::size_t i = 0; i < un.size(); ++i) {
    const std::string w = index_path("unassigned", i);
    v.unassigned.push_back({read_string(un[i], w, "id"), read_string(un[i], w, "reason")});
  }
  const json& rs = read_array(view, "", "routes", true);
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const std::string w = index_path("routes", i);
    MapView::Route r;
    r.uav = read_string(rs[i], w, "uav");
    r.sequence = read_strings(rs[i], w, "sequence", true);
    r.length = read_number(rs[i], w, "length");
    if (rs[i].contains("time")) r.time = read_number(rs[i], w, "time");
    const json& line = read_array(rs[i], w, "line", true);
    for (std::size_t k = 0; k < line.size(); ++k)
      r.line.push_back(read_coord(line[k], index_path(w + ".line", k)));
    r.capped = read_bool(rs[i], w, "capped", false);
    v.routes.push_back(std::move(r));
  }
  return v;
}

json map_to_json(const MapView& v) {
  auto coord = [](const Coord& c) { return json::array({c[0], c[1]}); };
  json uavs = json::array(), dests = json::array(), un = json::array(), routes = json::array();
  for (const MapView::Uav& u : v.uavs) {
    uavs.push_back({{"id", u.id},
                    {"at", coord(u.at)},
                    {"heading", u.heading},
                    {"turn_radius", u.turn_radius},
                    {"home", coord(u.home)}});
  }
  for (const MapView::Destination& d : v.destinations) {
    json j = {{"id", d.id}, {"at", coord(d.at)}};
    if (!d.uav.empty()) j["uav"] = d.uav, j["order"] = d.order;
    dests.push_back(std::move(j));
  }
  for (const MapView::Unassigned& u : v.unassigned)
    un.push_back({{"id", u.id}, {"reason", u.reason}});
  for (const MapView::Route& r : v.routes) {
    json line = json::array();
    for (const Coord& c : r.line)
      line.push_back(coord(c));
    json j = {{"uav", r.uav},
              {"sequence", r.sequence},
              {"length", r.length},
              {"line", std::move(line)},
              {"capped", r.capped}};
    if (r.time) j["time"] = *r.time;
    routes.push_back(std::move(j));
  }
  json out = {{"mission", v.mission},
              {"version", v.version ? json(*v.version) : json(nullptr)},
              {"cost", v.cost},
              {"lower_bound", v.lower_bound},
              {"frame", v.geographic ? "wgs84" : "plane"},
              {"uavs", std::move(uavs)},
              {"destinations", std::move(dests)},
              {"unassigned", std::move(un)},
              {"routes", std::move(routes)}};
  if (v.origin) out["origin"] = {{"lat", v.origin->lat}, {"lon", v.origin->lon}};
  return out;
}

MapView place_on_earth(const MapView& plane, const LatLon& origin) {
  if (plane.geographic) return plane;
  const GeoFrame geo(origin);
  const auto put = [&](const Coord& c) {
    const LatLon q = geo.to_geo({c[0], c[1]}, "position");
    return Coord{q.lon, q.lat};
  };
  MapView v = plane;
  v.geographic = true;
  v.origin = origin;
  for (MapView::Uav& u : v.uavs) {
    u.heading = geo.heading_to_geo(geo.to_geo({u.at[0], u.at[1]}), u.heading);
    u.at = put(u.at);
    u.home = put(u.home);
  }
  for (MapView::Destination& d : v.destinations)
    d.at = put(d.at);
  for (MapView::Route& r : v.routes) {
    for (Coord& c : r.line)
      c = put(c);
  }
  return v;
}

}  // namespace uavroute::protocol
