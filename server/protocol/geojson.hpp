// GeoJSON (RFC 7946) for maps: a mission or a solution written as a
// FeatureCollection, destinations read back from Points, and a checker of
// the RFC's rules that tests run on everything written.
//
// Written (geojson_from_map; the view must be geographic):
// - per route, a Feature with a LineString sampled along the flown Dubins
//   arcs (a MultiLineString cut at the antimeridian when it crosses it, as
//   RFC 7946 §3.1.9 asks), properties {kind: "route", uav, order (the
//   destination ids in flying order), stops, length (m), time (s, when
//   known), capped};
// - per UAV a Point {kind: "uav", uav, heading (degrees from north),
//   turn_radius}, per destination a Point {kind: "destination", id, uav,
//   order (its place in that UAV's sequence)}, per unassigned destination a
//   Point {kind: "unassigned", id, reason};
// - foreign members at the top: mission, version, cost, lower_bound.
// Positions are [lon, lat] with full double precision (round trips to far
// below a millimetre; the RFC's six decimals would be ~0.1 m).
//
// Read (destinations_from_geojson): every Point (and MultiPoint member) of
// a FeatureCollection, a Feature, a GeometryCollection or a bare geometry,
// except the UAVs of an exported file (properties.kind "uav"); the id is
// properties.id, else the Feature's id, else "p1", "p2", ... in order.
// Hostile input is expected (the fuzzer `geojson_fuzzer`): every member is
// type-checked, nesting and counts are bounded, and errors name the member
// ("features[3].geometry.coordinates").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geo_frame.hpp"
#include "server/protocol/map_view.hpp"

namespace uavroute::protocol {

/// The FeatureCollection of a geographic view; invalid_params naming
/// "frame" for a planar one (RFC 7946 positions are WGS84).
json geojson_from_map(const MapView& view);

struct GeoPoint {
  std::string id;
  LatLon at;
};

/// The most points an import takes (as many as one change may add).
inline constexpr std::size_t kMaxImportPoints = 100'000;

/// The points of a GeoJSON document, as described above. ProtocolError
/// (invalid_params) naming the member when it is not GeoJSON or has more
/// than kMaxImportPoints points.
std::vector<GeoPoint> destinations_from_geojson(const json& doc);

/// What a document breaks of RFC 7946 (empty when nothing): types and
/// required members, positions of two or three numbers with longitude in
/// [-180, 180] and latitude in [-90, 90], LineStrings of two positions or
/// more, closed linear rings of four or more, no "crs" member.
std::vector<std::string> geojson_problems(const json& doc);

}  // namespace uavroute::protocol
