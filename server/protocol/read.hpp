// Reading JSON params into values with errors that name the field: the
// only place the protocol looks inside JSON objects. Each reader checks the
// JSON type; value ranges are checked where the value is used (core/checks).
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/types.hpp"

namespace uavroute::protocol {

using nlohmann::json;

/// A path into params: "uavs[2].home".
std::string field_path(const std::string& where, std::string_view key);
std::string index_path(const std::string& where, std::size_t i);

[[noreturn]] void bad_field(const std::string& field, const std::string& reason);

/// An object with no members outside `allowed` (unknown members are
/// usually typos, so they are errors).
void require_object(const json& j, const std::string& where,
                    std::initializer_list<std::string_view> allowed);

double read_number(const json& j, const std::string& where, const char* key,
                   std::optional<double> fallback = std::nullopt);
/// A whole number within [lo, hi].
long long read_integer(const json& j, const std::string& where, const char* key, long long lo,
                       long long hi, std::optional<long long> fallback = std::nullopt);
std::string read_string(const json& j, const std::string& where, const char* key);
std::optional<std::string> read_optional_string(const json& j, const std::string& where,
                                                const char* key);
bool read_bool(const json& j, const std::string& where, const char* key, bool fallback);
/// The array at `key` (empty when absent, unless required).
const json& read_array(const json& j, const std::string& where, const char* key,
                       bool required = false);
std::vector<std::string> read_strings(const json& j, const std::string& where, const char* key,
                                      bool required);
/// {x, y, heading?}; heading defaults to 0 unless required.
Pose read_pose(const json& j, const std::string& where, bool heading_required);
/// The object at `key`; "missing" when absent.
const json& read_object(const json& j, const std::string& where, const char* key);

/// For checkers that report rather than refuse: j's member `key` when j is
/// an object and the member a string (an integer), else "" (`otherwise`).
/// They never throw, unlike json::value, which throws when j is not an
/// object or the member has another type.
std::string peek_string(const json& j, const char* key);
long long peek_integer(const json& j, const char* key, long long otherwise);

}  // namespace uavroute::protocol
