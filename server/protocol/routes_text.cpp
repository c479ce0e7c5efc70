// Routes as JSON text, written directly (server/protocol/routes_text.hpp).
#include "server/protocol/routes_text.hpp"

#include <charconv>
#include <cmath>

#include "core/dubins_path.hpp"
#include "server/protocol/line.hpp"

namespace uavroute::protocol {

namespace {

void put_number(std::string& out, double v) {
  if (!std::isfinite(v)) {  // what nlohmann::json writes for them
    out += "null";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  const std::string_view text(buf, static_cast<std::size_t>(r.ptr - buf));
  out += text;
  // A double that reads like an integer keeps its fraction, as nlohmann::json
  // writes it, so that a reader sees a floating-point number.
  if (text.find_first_of(".eEn") == std::string_view::npos) out += ".0";
}

void put_string(std::string& out, std::string_view s) {
  for (const char c : s) {
    if (static_cast<unsigned char>(c) >= 0x80) {
      // Not plain ASCII: nlohmann::json's escaping, which also replaces
      // invalid UTF-8 (validation keeps it out, dump never throws).
      out += dump(nlohmann::json(std::string(s)));
      return;
    }
  }
  static constexpr char kHex[] = "0123456789abcdef";
  out += '"';
  for (const char c : s) {
    const auto b = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (b < 0x20) {
          out += "\\u00";
          out += kHex[b >> 4];
          out += kHex[b & 15];
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void put_key(std::string& out, std::string_view key) {
  out += '"';
  out += key;  // the writer's own keys: plain ASCII
  out += "\":";
}

// Keys in nlohmann::json's order (sorted), as route_to_json's dump has them.
void put_route(std::string& out, const MissionRoute& r, const Frame& frame, const LegEnd& end) {
  out += '{';
  put_key(out, "end");
  put_string(out, r.end);
  out += ',';
  put_key(out, "legs");
  out += '[';
  for (std::size_t i = 0; i < r.legs.size(); ++i) {
    const MissionLeg& l = r.legs[i];
    if (i) out += ',';
    const double heading = frame.geographic()
                               ? frame.heading_out(end(r.uav, l.to), l.arrival_heading)
                               : l.arrival_heading;
    out += '{';
    put_key(out, "arrival_heading");
    put_number(out, heading);
    out += ',';
    put_key(out, "length");
    put_number(out, l.length);
    out += ',';
    put_key(out, "to");
    put_string(out, l.to);
    out += ',';
    put_key(out, "word");
    put_string(out, word_name(l.word));
    out += '}';
  }
  out += "],";
  put_key(out, "length");
  put_number(out, r.length);
  if (r.range_short) {
    out += ',';
    put_key(out, "range_short");
    out += "true";
  }
  out += ',';
  put_key(out, "sequence");
  out += '[';
  for (std::size_t i = 0; i < r.sequence.size(); ++i) {
    if (i) out += ',';
    put_string(out, r.sequence[i]);
  }
  out += "],";
  put_key(out, "time");
  put_number(out, r.time);
  out += ',';
  put_key(out, "uav");
  put_string(out, r.uav);
  out += '}';
}

}  // namespace

std::string routes_text(const std::vector<MissionRoute>& routes, const Frame& frame,
                        const LegEnd& end) {
  std::size_t legs = 0;
  for (const MissionRoute& r : routes)
    legs += r.legs.size();
  std::string out;
  out.reserve(128 * routes.size() + 110 * legs);
  out += '[';
  for (std::size_t i = 0; i < routes.size(); ++i) {
    if (i) out += ',';
    put_route(out, routes[i], frame, end);
  }
  out += ']';
  return out;
}

std::string dump_with_raw(const nlohmann::json& object, std::string_view key,
                          std::string_view raw) {
  std::string out = dump(object);
  out.pop_back();  // the closing brace
  if (out.size() > 1) out += ',';
  put_string(out, key);
  out += ':';
  out += raw;
  out += '}';
  return out;
}

}  // namespace uavroute::protocol
