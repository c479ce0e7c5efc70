#include "server/protocol/errors.hpp"

namespace uavroute::protocol {

const char* code_name(int code) {
  switch (code) {
    case kParseError:
      return "parse_error";
    case kInvalidRequest:
      return "invalid_request";
    case kMethodNotFound:
      return "method_not_found";
    case kInvalidParams:
      return "invalid_params";
    case kInternalError:
      return "internal_error";
    case kUnknownMission:
      return "unknown_mission";
    case kUnknownId:
      return "unknown_id";
    case kDuplicateId:
      return "duplicate_id";
    case kLimitExceeded:
      return "limit_exceeded";
    case kInfeasible:
      return "infeasible";
    case kMissionExists:
      return "mission_exists";
    case kStorageFailure:
      return "storage_failure";
    case kMissionRestoring:
      return "mission_restoring";
    case kMissionUnavailable:
      return "mission_unavailable";
    case kOverloaded:
      return "overloaded";
    case kMissionMoved:
      return "mission_moved";
    case kUnauthorized:
      return "unauthorized";
    default:
      return "unknown";
  }
}

int code_for(Errc e) {
  switch (e) {
    case Errc::unknown_id:
      return kUnknownId;
    case Errc::duplicate_id:
      return kDuplicateId;
    case Errc::limit_exceeded:
      return kLimitExceeded;
    case Errc::infeasible:
      return kInfeasible;
    default:
      return kInvalidParams;
  }
}

ProtocolError from_core(const Error& e) {
  return ProtocolError(code_for(e.code()), e.field(), e.reason());
}

nlohmann::json error_to_json(const ProtocolError& e) {
  nlohmann::json out = {{"code", e.code()}, {"message", e.what()}};
  nlohmann::json data = e.details().is_object() ? e.details() : nlohmann::json::object();
  data["reason"] = e.reason();
  if (!e.field().empty()) data["field"] = e.field();
  out["data"] = std::move(data);
  return out;
}

ProtocolError error_from_json(const nlohmann::json& error) {
  if (!error.is_object()) return ProtocolError(kInternalError, "", "malformed error object");
  const int code = error.contains("code") && error["code"].is_number_integer()
                       ? error["code"].get<int>()
                       : kInternalError;
  std::string field, reason;
  nlohmann::json details;
  if (error.contains("data") && error["data"].is_object()) {
    const auto& d = error["data"];
    if (d.contains("field") && d["field"].is_string()) field = d["field"].get<std::string>();
    if (d.contains("reason") && d["reason"].is_string()) reason = d["reason"].get<std::string>();
    for (const auto& [k, v] : d.items()) {
      if (k != "field" && k != "reason") details[k] = v;
    }
  }
  if (reason.empty() && error.contains("message") && error["message"].is_string()) {
    reason = error["message"].get<std::string>();
  }
  return ProtocolError(code, std::move(field), std::move(reason), std::move(details));
}

}  // namespace uavroute::protocol
