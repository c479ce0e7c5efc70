// libFuzzer harness over GeoJSON import (uavroute import, docs/maps.md):
// any bytes either give points that are valid positions (in range, with
// ids) or are refused with a protocol error naming the member; the RFC
// checker never throws. Points written back out as GeoJSON must pass the
// checker and read back the same.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/geojson.hpp"
#include "server/protocol/line.hpp"

using namespace uavroute;
using namespace uavroute::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  json doc;
  try {
    doc = parse_line(text);
  } catch (const ProtocolError&) {
    return 0;
  }
  (void)geojson_problems(doc);
  std::vector<GeoPoint> points;
  try {
    points = destinations_from_geojson(doc);
  } catch (const ProtocolError& e) {
    if (e.field().empty()) std::abort();  // every refusal names the member
    return 0;
  }
  json features = json::array();
  for (const GeoPoint& p : points) {
    if (p.id.empty() || !(p.at.lat >= -90 && p.at.lat <= 90) ||
        !(p.at.lon >= -180 && p.at.lon <= 180)) {
      std::abort();
    }
    features.push_back({{"type", "Feature"},
                        {"properties", {{"id", p.id}}},
                        {"geometry", {{"type", "Point"}, {"coordinates", {p.at.lon, p.at.lat}}}}});
  }
  const json out = {{"type", "FeatureCollection"}, {"features", features}};
  if (!geojson_problems(out).empty()) std::abort();
  const std::vector<GeoPoint> again = destinations_from_geojson(out);
  if (again.size() != points.size()) std::abort();
  for (std::size_t i = 0; i < again.size(); ++i) {
    if (again[i].id != points[i].id || !(again[i].at == points[i].at)) std::abort();
  }
  return 0;
}
