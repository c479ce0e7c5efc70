// Reading JSON values into core types with errors that name the field.
// Shared by the server's codec and the CLI's problem reader.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "core/error.hpp"
#include "core/types.hpp"

namespace uavroute::json_fields {

using nlohmann::json;

[[noreturn]] inline void bad(const std::string& field, const std::string& reason) {
  throw Error(Errc::invalid_argument, field, reason);
}

/// An object with no fields outside `allowed` (unknown fields are usually typos).
inline void only_fields(const json& j, const std::string& where,
                        const std::set<std::string>& allowed) {
  if (!j.is_object()) bad(where, "expected an object");
  for (const auto& [key, value] : j.items()) {
    if (!allowed.count(key)) bad(where.empty() ? key : where + "." + key, "unknown field");
  }
}

inline std::string join(const std::string& where, const char* key) {
  return where.empty() ? std::string(key) : where + "." + key;
}

inline double number(const json& j, const std::string& where, const char* key,
                     std::optional<double> fallback = std::nullopt) {
  const std::string field = join(where, key);
  if (!j.contains(key)) {
    if (fallback) return *fallback;
    bad(field, "missing");
  }
  const json& v = j.at(key);
  if (!v.is_number()) bad(field, "expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw Error(Errc::non_finite, field, "must be a finite number");
  return x;
}

inline std::string text(const json& j, const std::string& where, const char* key) {
  const std::string field = join(where, key);
  if (!j.contains(key)) bad(field, "missing");
  if (!j.at(key).is_string()) bad(field, "expected a string");
  return j.at(key).get<std::string>();
}

/// The array at `key` (empty when absent, unless required).
inline const json& array(const json& j, const std::string& where, const char* key,
                         bool required = false) {
  static const json empty = json::array();
  if (!j.contains(key)) {
    if (required) bad(join(where, key), "missing");
    return empty;
  }
  if (!j.at(key).is_array()) bad(join(where, key), "expected an array");
  return j.at(key);
}

inline std::vector<std::string> strings(const json& j, const std::string& where, const char* key,
                                        bool required) {
  const json& a = array(j, where, key, required);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_string())
      bad(join(where, key) + "[" + std::to_string(i) + "]", "expected a string");
    out.push_back(a[i].get<std::string>());
  }
  return out;
}

}  // namespace uavroute::json_fields
