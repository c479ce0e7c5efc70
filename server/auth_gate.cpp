#include "server/auth_gate.hpp"

#include <nlohmann/json.hpp>

#include "server/protocol/errors.hpp"
#include "server/protocol/line.hpp"

namespace uavroute::server {

namespace {

using nlohmann::json;

// Ids are echoed only when they are what JSON-RPC allows.
json id_of(const json& req) {
  if (!req.is_object() || !req.contains("id")) return nullptr;
  const json& id = req.at("id");
  return id.is_string() || id.is_number() || id.is_null() ? id : json(nullptr);
}

json error(const json& id, int code, const std::string& field, const std::string& reason) {
  return {{"jsonrpc", "2.0"},
          {"id", id},
          {"error", protocol::error_to_json(protocol::ProtocolError(code, field, reason))}};
}

json unauthorized(const json& id) {
  return error(id, protocol::kUnauthorized, "",
               "unauthorized: call session.auth with a token first");
}

std::string line_of(const json& j) {
  return protocol::dump(j);  // never throws
}

}  // namespace

AuthGate::Outcome AuthGate::screen(std::string_view line) {
  Outcome out;
  const bool mentions = line.find("session.auth") != std::string_view::npos;
  if (authenticated_ && !mentions) {
    out.pass = true;
    return out;
  }
  json req;
  try {
    req = protocol::parse_line(line);
  } catch (const protocol::ProtocolError& e) {
    // After authentication the service answers it as it answers any bad line.
    out.pass = authenticated_;
    if (!out.pass) {
      out.reply =
          line_of({{"jsonrpc", "2.0"}, {"id", nullptr}, {"error", protocol::error_to_json(e)}});
    }
    return out;
  }
  if (req.is_object() && req.contains("method") && req.at("method") == "session.auth") {
    return authenticate(req);
  }
  if (authenticated_) {
    out.pass = true;
    return out;
  }
  if (req.is_array()) {
    json replies = json::array();
    for (const json& member : req) {
      if (!member.is_object() || member.contains("id")) {
        replies.push_back(unauthorized(id_of(member)));
      }
    }
    if (req.empty()) replies.push_back(unauthorized(nullptr));
    if (!replies.empty()) out.reply = line_of(replies);
    return out;
  }
  if (!req.is_object() || req.contains("id")) {
    out.reply = line_of(unauthorized(id_of(req)));
  }
  return out;  // a notification: no answer, and nothing done
}

AuthGate::Outcome AuthGate::authenticate(const json& req) {
  Outcome out;
  const json id = id_of(req);
  const bool answer = req.contains("id");
  auto reply = [&](const json& j) {
    if (answer) out.reply = line_of(j);
  };
  if (!req.contains("jsonrpc") || req.at("jsonrpc") != "2.0") {
    reply(error(id, protocol::kInvalidRequest, "jsonrpc", "must be \"2.0\""));
    return out;
  }
  const json* params = req.contains("params") ? &req.at("params") : nullptr;
  if (tokens_ != nullptr && params && params->is_object()) {
    for (const auto& [field, value] : params->items()) {
      if (field != "token") {
        reply(error(id, protocol::kInvalidParams, field, "unknown field"));
        return out;  // not an attempt: nothing counted, nothing authenticated
      }
    }
  }
  const json* token =
      params && params->is_object() && params->contains("token") ? &params->at("token") : nullptr;
  bool ok = tokens_ == nullptr;  // no token configured: anyone is welcome
  if (!ok && token && token->is_string()) {
    ok = tokens_->accepts(token->get_ref<const std::string&>());
  }
  if (ok) {
    authenticated_ = true;
    reply({{"jsonrpc", "2.0"}, {"id", id}, {"result", {{"authenticated", true}}}});
    return out;
  }
  ++failures_;
  out.failed = true;
  out.close = failures_ >= kMaxFailures;
  const bool given = token && token->is_string();
  std::string why = given ? "unauthorized: wrong token" : "unauthorized: expected a string";
  if (out.close) why += "; closing after " + std::to_string(kMaxFailures) + " failed attempts";
  reply(error(id, protocol::kUnauthorized, given ? "" : "token", why));
  return out;
}

}  // namespace uavroute::server
