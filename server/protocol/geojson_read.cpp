// GeoJSON in: destinations from Points, and the RFC 7946 checker.
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/geojson.hpp"
#include "server/protocol/read.hpp"

namespace uavroute::protocol {

namespace {

constexpr int kMaxNesting = 8;  // GeometryCollections inside each other

const std::set<std::string, std::less<>> kGeometryTypes = {
    "Point",   "MultiPoint",   "LineString",        "MultiLineString",
    "Polygon", "MultiPolygon", "GeometryCollection"};

class PointReader {
 public:
  std::vector<GeoPoint> points;

  void any(const json& j, const std::string& where, int depth) {
    const std::string type = type_of(j, where);
    if (type == "FeatureCollection") {
      const json& fs = read_array(j, where, "features", true);
      for (std::size_t i = 0; i < fs.size(); ++i)
        feature(fs[i], index_path(field_path(where, "features"), i));
    } else if (type == "Feature") {
      feature(j, where);
    } else {
      geometry(j, where, depth, std::nullopt);
    }
  }

 private:
  static std::string type_of(const json& j, const std::string& where) {
    if (!j.is_object()) bad_field(where.empty() ? "GeoJSON" : where, "expected a GeoJSON object");
    return read_string(j, where, "type");
  }

  void feature(const json& f, const std::string& where) {
    if (type_of(f, where) != "Feature") bad_field(field_path(where, "type"), "expected Feature");
    std::optional<std::string> id;
    if (f.contains("id")) id = id_text(f.at("id"), field_path(where, "id"));
    if (f.contains("properties") && !f.at("properties").is_null()) {
      const json& p = read_object(f, where, "properties");
      const std::string w = field_path(where, "properties");
      if (p.contains("kind") && p.at("kind").is_string()) {
        const std::string kind = p.at("kind").get<std::string>();
        if (kind == "uav" || kind == "route") return;  // an exported file's other features
      }
      if (p.contains("id")) id = id_text(p.at("id"), field_path(w, "id"));
    }
    if (!f.contains("geometry")) bad_field(field_path(where, "geometry"), "missing");
    if (f.at("geometry").is_null()) return;
    geometry(f.at("geometry"), field_path(where, "geometry"), 0, id);
  }

  void geometry(const json& g, const std::string& where, int depth,
                const std::optional<std::string>& id) {
    const std::string type = type_of(g, where);
    if (!kGeometryTypes.count(type)) bad_field(field_path(where, "type"), "not a GeoJSON type");
    if (type == "GeometryCollection") {
      if (depth >= kMaxNesting) bad_field(where, "geometry collections nested too deep");
      const json& gs = read_array(g, where, "geometries", true);
      for (std::size_t i = 0; i < gs.size(); ++i)
        geometry(gs[i], index_path(field_path(where, "geometries"), i), depth + 1, id);
      return;
    }
    const std::string cw = field_path(where, "coordinates");
    if (!g.contains("coordinates")) bad_field(cw, "missing");
    if (type == "Point") {
      add(position(g.at("coordinates"), cw), id);
    } else if (type == "MultiPoint") {
      const json& ps = read_array(g, where, "coordinates", true);
      for (std::size_t i = 0; i < ps.size(); ++i) {
        add(position(ps[i], index_path(cw, i)),
            id ? std::optional<std::string>(*id + "-" + std::to_string(i + 1)) : std::nullopt);
      }
    }
    // Lines and polygons hold no destinations.
  }

  static LatLon position(const json& c, const std::string& where) {
    if (!c.is_array() || c.size() < 2 || c.size() > 3) {
      bad_field(where, "a position is [lon, lat] or [lon, lat, altitude]");
    }
    for (const json& v : c) {
      if (!v.is_number()) bad_field(where, "a position holds numbers");
    }
    const LatLon p{c[1].get<double>(), c[0].get<double>()};
    try {
      check_lat_lon(p, where);
    } catch (const Error& e) {
      throw from_core(e);
    }
    return p;
  }

  static std::string id_text(const json& v, const std::string& where) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_integer()) return std::to_string(v.get<long long>());
    bad_field(where, "an id is a string or a whole number");
  }

  void add(const LatLon& at, const std::optional<std::string>& id) {
    if (points.size() >= kMaxImportPoints) {
      throw ProtocolError(kLimitExceeded, "GeoJSON",
                          "more than " + std::to_string(kMaxImportPoints) + " points");
    }
    points.push_back({id ? *id : "p" + std::to_string(points.size() + 1), at});
  }
};

// The RFC's rules, collected rather than thrown.
class Checker {
 public:
  std::vector<std::string> problems;

  void any(const json& j, const std::string& where, int depth) {
    if (depth > 4 * kMaxNesting) {
      say(where, "nested too deep");
      return;
    }
    if (!j.is_object() || !j.contains("type") || !j.at("type").is_string()) {
      say(where, "not an object with a string \"type\"");
      return;
    }
    if (j.contains("crs")) say(where, "\"crs\" is not part of RFC 7946");
    const std::string type = j.at("type").get<std::string>();
    if (type == "FeatureCollection") {
      if (!j.contains("features") || !j.at("features").is_array()) {
        say(where, "a FeatureCollection has an array \"features\"");
        return;
      }
      for (std::size_t i = 0; i < j.at("features").size(); ++i) {
        const json& f = j.at("features")[i];
        const std::string w = where + ".features[" + std::to_string(i) + "]";
        if (!f.is_object() || peek_string(f, "type") != "Feature") say(w, "not a Feature");
        any(f, w, depth + 1);
      }
    } else if (type == "Feature") {
      if (!j.contains("geometry")) say(where, "a Feature has a \"geometry\" member");
      if (!j.contains("properties")) say(where, "a Feature has a \"properties\" member");
      if (j.contains("properties") && !j.at("properties").is_object() &&
          !j.at("properties").is_null()) {
        say(where, "properties is an object or null");
      }
      if (j.contains("geometry") && !j.at("geometry").is_null()) {
        any(j.at("geometry"), where + ".geometry", depth + 1);
      }
    } else if (kGeometryTypes.count(type)) {
      geometry(j, type, where, depth);
    } else {
      say(where, "unknown type '" + type + "'");
    }
  }

 private:
  void say(const std::string& where, const std::string& what) {
    problems.push_back((where.empty() ? "$" : where) + ": " + what);
  }

  bool position(const json& c, const std::string& where) {
    bool ok = c.is_array() && (c.size() == 2 || c.size() == 3);
    for (std::size_t i = 0; ok && i < c.size(); ++i)
      ok = c[i].is_number() && std::isfinite(c[i].get<double>());
    if (!ok) {
      say(where, "a position is two or three numbers");
      return false;
    }
    if (std::fabs(c[0].get<double>()) > 180.0) say(where, "longitude (first) outside [-180, 180]");
    if (std::fabs(c[1].get<double>()) > 90.0) say(where, "latitude (second) outside [-90, 90]");
    return true;
  }

  // An array of positions with at least `least` of them; `closed`: a ring.
  void positions(const json& a, const std::string& where, std::size_t least, bool closed) {
    if (!a.is_array()) {
      say(where, "expected an array of positions");
      return;
    }
    if (a.size() < least) say(where, "needs " + std::to_string(least) + " positions or more");
    bool all = true;
    for (std::size_t i = 0; i < a.size(); ++i)
      all = position(a[i], where + "[" + std::to_string(i) + "]") && all;
    if (closed && all && !a.empty() && a.front() != a.back()) {
      say(where, "a linear ring ends where it starts");
    }
  }

  void nested(const json& a, const std::string& where, std::size_t least, bool closed) {
    if (!a.is_array()) {
      say(where, "expected an array");
      return;
    }
    for (std::size_t i = 0; i < a.size(); ++i)
      positions(a[i], where + "[" + std::to_string(i) + "]", least, closed);
  }

  void geometry(const json& g, const std::string& type, const std::string& where, int depth) {
    if (type == "GeometryCollection") {
      if (!g.contains("geometries") || !g.at("geometries").is_array() || depth > kMaxNesting) {
        say(where, "a GeometryCollection has an array \"geometries\"");
        return;
      }
      for (std::size_t i = 0; i < g.at("geometries").size(); ++i)
        any(g.at("geometries")[i], where + ".geometries[" + std::to_string(i) + "]", depth + 1);
      return;
    }
    if (!g.contains("coordinates")) {
      say(where, "a geometry has \"coordinates\"");
      return;
    }
    const json& c = g.at("coordinates");
    const std::string w = where + ".coordinates";
    if (type == "Point") position(c, w);
    if (type == "MultiPoint") positions(c, w, 0, false);
    if (type == "LineString") positions(c, w, 2, false);
    if (type == "MultiLineString") nested(c, w, 2, false);
    if (type == "Polygon") nested(c, w, 4, true);
    if (type == "MultiPolygon") {
      if (!c.is_array()) {
        say(w, "expected an array of polygons");
        return;
      }
      for (std::size_t i = 0; i < c.size(); ++i)
        nested(c[i], w + "[" + std::to_string(i) + "]", 4, true);
    }
  }
};

}  // namespace

std::vector<GeoPoint> destinations_from_geojson(const json& doc) {
  PointReader r;
  r.any(doc, "", 0);
  return std::move(r.points);
}

std::vector<std::string> geojson_problems(const json& doc) {
  Checker c;
  c.any(doc, "", 0);
  return std::move(c.problems);
}

}  // namespace uavroute::protocol
