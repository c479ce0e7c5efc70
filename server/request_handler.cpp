#include "server/request_handler.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <variant>

#include "core/error.hpp"
#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"
#include "server/protocol/methods.hpp"
#include "server/service_metrics.hpp"
#include "server/store/store.hpp"

namespace uavroute::server {

using namespace protocol;

namespace {

json error_response(const json& id, const ProtocolError& e) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", error_to_json(e)}};
}

// Runs one call and turns every failure into its wire error.
std::variant<json, ProtocolError> run(Service& service, const std::string& method,
                                      const json& params,
                                      const std::shared_ptr<Subscriber>& caller) {
  try {
    return service.call(method, params, caller);
  } catch (const ProtocolError& e) {
    return e;
  } catch (const Error& e) {
    return from_core(e);
  } catch (const MissionMoved& e) {
    // Held by another server (docs/deployment.md); no holder left: deleted there.
    if (e.owner().empty()) return ProtocolError(kUnknownMission, "mission", e.what());
    return ProtocolError(kMissionMoved, "mission", printable(e.what(), 300),
                         {{"owner", e.owner()}, {"retry_ms", e.retry_ms()}});
  } catch (const MissionNameTaken& e) {
    return ProtocolError(kMissionExists, "mission", e.what());
  } catch (const StoreFailure& e) {
    return ProtocolError(kStorageFailure, "", printable(e.what(), 300));
  } catch (const std::bad_alloc&) {
    return ProtocolError(kOverloaded, "", "out of memory");
  } catch (const std::exception& e) {
    spdlog::error("internal error in {}: {}", printable(method), e.what());
    return ProtocolError(kInternalError, "", printable(e.what(), 300));
  }
}

// One request object → its response (null json for a notification).
void count_error(Service& service, int code) {
  service.stats().errors++;
  ServiceMetrics::get().errors.with(std::to_string(code)).inc();
}

json handle_one(Service& service, const json& req, const std::shared_ptr<Subscriber>& caller) {
  const auto t0 = std::chrono::steady_clock::now();
  service.stats().requests++;
  ServiceMetrics::get().requests.inc();
  auto invalid = [&](const json& id, const std::string& field, const std::string& reason) {
    count_error(service, kInvalidRequest);
    return error_response(id, ProtocolError(kInvalidRequest, field, reason));
  };
  // JSON-RPC: an invalid request is answered with its id, or null when the
  // id cannot be read — also when it has none (it was not a notification).
  if (!req.is_object()) return invalid(nullptr, "request", "expected an object");
  const bool has_id = req.contains("id");
  const json id = has_id ? req.at("id") : json(nullptr);
  if (has_id && !(id.is_string() || id.is_number() || id.is_null())) {
    return invalid(nullptr, "id", "must be a string, a number or null");
  }
  if (!req.contains("jsonrpc") || req.at("jsonrpc") != "2.0") {
    return invalid(id, "jsonrpc", "must be \"2.0\"");
  }
  if (!req.contains("method") || !req.at("method").is_string()) {
    return invalid(id, "method", "must be a string");
  }
  for (const auto& [key, v] : req.items()) {
    if (key != "jsonrpc" && key != "method" && key != "params" && key != "id") {
      return invalid(id, key, "unknown member of a request");
    }
  }
  const json params = req.contains("params") ? req.at("params") : json(nullptr);
  const std::string method = req.at("method").get<std::string>();
  auto out = run(service, method, params, caller);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  service.record_latency(ms);
  // Label values stay few: the method table's names, or "unknown".
  const MethodInfo* info = find_method(method);
  ServiceMetrics::get()
      .latency.with(info ? info->name : std::string_view("unknown"))
      .observe(ms / 1000.0);
  if (auto* e = std::get_if<ProtocolError>(&out)) {
    count_error(service, e->code());
    if (!has_id) return nullptr;  // a notification: no answer, even to an error
    return error_response(id, *e);
  }
  if (!has_id) return nullptr;
  return {{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(std::get<json>(out))}};
}

}  // namespace

std::string handle_line(Service& service, std::string_view line,
                        const std::shared_ptr<Subscriber>& caller) {
  json req;
  try {
    req = parse_line(line);
  } catch (const ProtocolError& e) {
    service.stats().requests++;
    ServiceMetrics::get().requests.inc();
    count_error(service, e.code());
    return dump(error_response(nullptr, e));
  }
  if (req.is_array()) {
    if (req.empty()) {
      return dump(
          error_response(nullptr, ProtocolError(kInvalidRequest, "batch", "must not be empty")));
    }
    if (req.size() > kMaxBatch) {
      return dump(error_response(
          nullptr, ProtocolError(kLimitExceeded, "batch",
                                 "at most " + std::to_string(kMaxBatch) + " members (got " +
                                     std::to_string(req.size()) + "); nothing was run")));
    }
    json out = json::array();
    for (const json& member : req) {
      json r = handle_one(service, member, caller);
      if (!r.is_null()) out.push_back(std::move(r));
    }
    return out.empty() ? std::string() : dump(out);
  }
  json r = handle_one(service, req, caller);
  return r.is_null() ? std::string() : dump(r);
}

std::string oversized_line_error(std::size_t limit) {
  return dump(error_response(nullptr, ProtocolError(kInvalidRequest, "request",
                                                    "line longer than " + std::to_string(limit) +
                                                        " bytes; the rest of it was discarded")));
}

}  // namespace uavroute::server
