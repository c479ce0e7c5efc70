// Routes written straight to JSON text, without building a JSON tree: text
// that reads back as exactly the value routes_to_json gives (each number
// the shortest text that reads back as the same double — std::to_chars,
// which may pick another last digit than nlohmann::json's Grisu2 where two
// are as short — keys in the same order), at a fraction of the cost. A
// routes.changed notification of a long route is built under the mission's
// lock on every change that touches it, so its cost is part of every
// change's round trip.
//
// Usage:
//   std::string line = dump_with_raw(params, "routes", routes_text(routes, frame, end));
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "server/protocol/values_json.hpp"

namespace uavroute::protocol {

/// The JSON array routes_to_json(routes, frame, end) gives, as text.
std::string routes_text(const std::vector<MissionRoute>& routes, const Frame& frame = {},
                        const LegEnd& end = {});

/// dump(object) with one more member, `key`, whose value is the JSON text
/// `raw` (not checked: it must be one JSON value). `object` must be a JSON
/// object without `key`.
std::string dump_with_raw(const nlohmann::json& object, std::string_view key, std::string_view raw);

}  // namespace uavroute::protocol
