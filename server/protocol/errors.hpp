// The wire's error codes and the one structured error of the protocol,
// shared by the server, the C++ client and the CLI (docs/protocol.md).
//
// An error carries a code, the field at fault as a path into the request's
// params ("destinations[3].x"; empty when no field is to blame) and a
// reason; on the wire it is {"code", "message": "field: reason",
// "data": {"field", "reason"}}, and a few errors carry more in data (the
// moved error: "owner", "retry_ms"). Nothing ever parses a message to find
// out what went wrong.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace uavroute::protocol {

enum Code : int {
  kParseError = -32700,
  kInvalidRequest = -32600,
  kMethodNotFound = -32601,
  kInvalidParams = -32602,
  kInternalError = -32603,
  kUnknownMission = -32001,
  kUnknownId = -32002,
  kDuplicateId = -32003,
  kLimitExceeded = -32004,
  kInfeasible = -32005,
  kMissionExists = -32006,
  kStorageFailure = -32010,
  kMissionRestoring = -32011,
  kMissionUnavailable = -32012,
  kOverloaded = -32013,
  kMissionMoved = -32014,
  kUnauthorized = -32020,
};

/// "unknown_mission", "invalid_params", ...: a stable name for each code.
const char* code_name(int code);

class ProtocolError : public std::runtime_error {
 public:
  ProtocolError(int code, std::string field, std::string reason)
      : std::runtime_error(field.empty() ? reason : field + ": " + reason),
        code_(code),
        field_(std::move(field)),
        reason_(std::move(reason)) {}
  /// With members of its own in the error's data (besides field and reason).
  ProtocolError(int code, std::string field, std::string reason, nlohmann::json details)
      : ProtocolError(code, std::move(field), std::move(reason)) {
    details_ = std::move(details);
  }
  int code() const { return code_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }
  /// The data's other members (an object, or null).
  const nlohmann::json& details() const { return details_; }

 private:
  int code_;
  std::string field_;
  std::string reason_;
  nlohmann::json details_;
};

/// The wire code of a core or engine error.
int code_for(Errc e);
/// A core Error as a protocol error (same field and reason).
ProtocolError from_core(const Error& e);

/// The JSON-RPC error object, and back (for clients).
nlohmann::json error_to_json(const ProtocolError& e);
ProtocolError error_from_json(const nlohmann::json& error);

}  // namespace uavroute::protocol
