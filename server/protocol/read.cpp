#include "server/protocol/read.hpp"

#include <cmath>

#include "core/geometry.hpp"
#include "core/limits.hpp"
#include "server/protocol/errors.hpp"

namespace uavroute::protocol {

std::string field_path(const std::string& where, std::string_view key) {
  return where.empty() ? std::string(key) : where + "." + std::string(key);
}

std::string index_path(const std::string& where, std::size_t i) {
  return where + "[" + std::to_string(i) + "]";
}

void bad_field(const std::string& field, const std::string& reason) {
  throw ProtocolError(kInvalidParams, field, reason);
}

void require_object(const json& j, const std::string& where,
                    std::initializer_list<std::string_view> allowed) {
  if (!j.is_object()) bad_field(where.empty() ? "params" : where, "expected an object");
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (std::string_view a : allowed)
      known = known || a == key;
    if (!known) bad_field(field_path(where, key), "unknown field");
  }
}

namespace {

const json* member(const json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

}  // namespace

std::string peek_string(const json& j, const char* key) {
  const json* v = member(j, key);
  return v && v->is_string() ? v->get<std::string>() : std::string();
}

long long peek_integer(const json& j, const char* key, long long otherwise) {
  const json* v = member(j, key);
  return v && v->is_number_integer() ? v->get<long long>() : otherwise;
}

double read_number(const json& j, const std::string& where, const char* key,
                   std::optional<double> fallback) {
  const std::string field = field_path(where, key);
  const json* v = member(j, key);
  if (!v) {
    if (fallback) return *fallback;
    bad_field(field, "missing");
  }
  if (!v->is_number()) bad_field(field, "expected a number");
  const double x = v->get<double>();
  if (!std::isfinite(x)) bad_field(field, "must be finite");
  return x;
}

long long read_integer(const json& j, const std::string& where, const char* key, long long lo,
                       long long hi, std::optional<long long> fallback) {
  const std::string field = field_path(where, key);
  const json* v = member(j, key);
  if (!v) {
    if (fallback) return *fallback;
    bad_field(field, "missing");
  }
  const std::string range =
      "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (v->is_number_integer()) {
    if (v->is_number_unsigned() &&
        v->get<unsigned long long>() > static_cast<unsigned long long>(hi))
      bad_field(field, range);
    const long long x = v->get<long long>();
    if (x < lo || x > hi) bad_field(field, range);
    return x;
  }
  if (v->is_number_float()) {
    const double x = v->get<double>();
    if (x == std::floor(x) && x >= static_cast<double>(lo) && x <= static_cast<double>(hi))
      return static_cast<long long>(x);
  }
  bad_field(field, range);
}

std::string read_string(const json& j, const std::string& where, const char* key) {
  const std::string field = field_path(where, key);
  const json* v = member(j, key);
  if (!v) bad_field(field, "missing");
  if (!v->is_string()) bad_field(field, "expected a string");
  return v->get<std::string>();
}

std::optional<std::string> read_optional_string(const json& j, const std::string& where,
                                                const char* key) {
  if (!member(j, key)) return std::nullopt;
  return read_string(j, where, key);
}

bool read_bool(const json& j, const std::string& where, const char* key, bool fallback) {
  const json* v = member(j, key);
  if (!v) return fallback;
  if (!v->is_boolean()) bad_field(field_path(where, key), "expected true or false");
  return v->get<bool>();
}

const json& read_array(const json& j, const std::string& where, const char* key, bool required) {
  static const json empty = json::array();
  const json* v = member(j, key);
  if (!v) {
    if (required) bad_field(field_path(where, key), "missing");
    return empty;
  }
  if (!v->is_array()) bad_field(field_path(where, key), "expected an array");
  return *v;
}

std::vector<std::string> read_strings(const json& j, const std::string& where, const char* key,
                                      bool required) {
  const json& a = read_array(j, where, key, required);
  std::vector<std::string> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_string()) bad_field(index_path(field_path(where, key), i), "expected a string");
    out.push_back(a[i].get<std::string>());
  }
  return out;
}

Pose read_pose(const json& j, const std::string& where, bool heading_required) {
  const double x = read_number(j, where, "x"), y = read_number(j, where, "y");
  double heading =
      heading_required ? read_number(j, where, "heading") : read_number(j, where, "heading", 0.0);
  // Taken modulo 2π (docs/protocol.md): the engine sees [0, 2π) only, so a
  // route flown from the raw angle and flown again from its arrival
  // headings agree. Beyond the documented range it is left for validation
  // to refuse by name.
  if (std::fabs(heading) <= limits::kMaxHeading) heading = mod2pi(heading);
  return {x, y, heading};
}

const json& read_object(const json& j, const std::string& where, const char* key) {
  const json* v = member(j, key);
  if (!v) bad_field(field_path(where, key), "missing");
  if (!v->is_object()) bad_field(field_path(where, key), "expected an object");
  return *v;
}

}  // namespace uavroute::protocol
