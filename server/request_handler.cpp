#include "server/request_handler.hpp"

#include <chrono>

#include "core/error.hpp"
#include "server/rpc_error.hpp"

namespace uavroute::server {

namespace {

json error_object(int code, const std::string& message, const std::string& field = {}) {
  json e = {{"code", code}, {"message", message}};
  if (!field.empty()) e["data"] = {{"field", field}};
  return e;
}

json error_response(const json& id, int code, const std::string& message,
                    const std::string& field = {}) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", error_object(code, message, field)}};
}

// One request object → its response (null json for a notification).
json handle_one(Service& service, const json& req, const std::shared_ptr<Subscriber>& caller) {
  const auto t0 = std::chrono::steady_clock::now();
  service.stats().requests++;
  if (!req.is_object()) {
    service.stats().errors++;
    return error_response(nullptr, kInvalidRequest, "request: expected an object");
  }
  const bool has_id = req.contains("id");
  const json id = has_id ? req.at("id") : json(nullptr);
  if (has_id && !(id.is_string() || id.is_number() || id.is_null())) {
    service.stats().errors++;
    return error_response(nullptr, kInvalidRequest, "id: must be a string, a number or null");
  }
  auto fail = [&](int code, const std::string& msg, const std::string& field = {}) -> json {
    service.stats().errors++;
    return has_id ? error_response(id, code, msg, field) : json(nullptr);
  };
  if (!req.contains("jsonrpc") || req.at("jsonrpc") != "2.0") {
    return fail(kInvalidRequest, "jsonrpc: must be \"2.0\"", "jsonrpc");
  }
  if (!req.contains("method") || !req.at("method").is_string()) {
    return fail(kInvalidRequest, "method: must be a string", "method");
  }
  for (const auto& [key, v] : req.items()) {
    if (key != "jsonrpc" && key != "method" && key != "params" && key != "id") {
      return fail(kInvalidRequest, key + ": unknown member of a request", key);
    }
  }
  const std::string method = req.at("method").get<std::string>();
  const json params = req.contains("params") ? req.at("params") : json(nullptr);
  if (!params.is_null() && !params.is_object()) {
    return fail(kInvalidParams, "params: expected an object", "params");
  }
  json response;
  try {
    json result = service.call(method, params, caller);
    response = has_id ? json{{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}}
                      : json(nullptr);
  } catch (const RpcError& e) {
    const std::string what = e.what();
    const auto colon = what.find(": ");
    response = fail(e.code(), what, colon == std::string::npos ? "" : what.substr(0, colon));
  } catch (const Error& e) {
    response = fail(rpc_code(e.code()), e.what(), e.field());
  } catch (const json::exception& e) {
    response = fail(kInvalidParams, std::string("params: ") + e.what());
  } catch (const std::exception& e) {
    response = fail(kInternalError, std::string("internal: ") + e.what());
  }
  service.record_latency(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  return response;
}

}  // namespace

std::string handle_line(Service& service, std::string_view line,
                        const std::shared_ptr<Subscriber>& caller) {
  json req;
  try {
    req = json::parse(line);
  } catch (const json::exception& e) {
    service.stats().requests++;
    service.stats().errors++;
    return error_response(nullptr, kParseError, std::string("parse error: ") + e.what()).dump();
  }
  if (req.is_array()) {
    if (req.empty()) {
      return error_response(nullptr, kInvalidRequest, "batch: must not be empty").dump();
    }
    json out = json::array();
    for (const json& member : req) {
      json r = handle_one(service, member, caller);
      if (!r.is_null()) out.push_back(std::move(r));
    }
    return out.empty() ? std::string() : out.dump();
  }
  json r = handle_one(service, req, caller);
  return r.is_null() ? std::string() : r.dump();
}

std::string oversized_line_error(std::size_t limit) {
  return error_response(nullptr, kInvalidRequest,
                        "request: line longer than " + std::to_string(limit) +
                            " bytes; the rest of it was discarded")
      .dump();
}

}  // namespace uavroute::server
