// libFuzzer harness over QGroundControl plan import (uavroute import,
// docs/maps.md): any bytes either give waypoints that are valid positions,
// or are refused with a protocol error naming the member; the plan checker
// never throws.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/protocol/qgc_plan.hpp"

using namespace uavroute::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  json doc;
  try {
    doc = parse_line(text);
  } catch (const ProtocolError&) {
    return 0;
  }
  (void)plan_problems(doc);
  try {
    for (const GeoPoint& p : waypoints_from_plan(doc)) {
      if (!(p.at.lat >= -90 && p.at.lat <= 90) || !(p.at.lon >= -180 && p.at.lon <= 180)) {
        std::abort();
      }
    }
  } catch (const ProtocolError& e) {
    if (e.field().empty()) std::abort();
  }
  return 0;
}
