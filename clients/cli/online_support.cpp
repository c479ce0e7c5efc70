#include "clients/cli/online_support.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace uavroute::cli {

client::ClientOptions client_options(const Context& ctx) {
  client::ClientOptions o;
  if (!ctx.token_file.empty()) {
    try {
      o.token = client::read_token_file(ctx.token_file);
    } catch (const std::runtime_error& e) {
      throw InputError("--token-file", e.what());
    }
  } else if (const char* t = std::getenv("UAVROUTE_TOKEN"); t && *t) {
    o.token = std::string(t);
  }
  // Several servers on one store: a call follows its mission's server and
  // fails over to the next while the owner's lease runs out
  // (docs/deployment.md).
  if (ctx.server.find(',') != std::string::npos) o.failover = std::chrono::seconds(10);
  if (ctx.tls || !ctx.tls_ca.empty()) {
    o.tls = client::TlsOptions{};
    o.tls->ca_file = ctx.tls_ca;
  }
  return o;
}

client::Client connect(const Context& ctx) {
  const client::ClientOptions options = client_options(ctx);
  try {
    return client::Client(ctx.server, options);
  } catch (const client::RpcError&) {
    throw;  // the server answered and refused (a wrong token): not a connection failure
  } catch (const std::runtime_error& e) {
    throw Failure(e.what(),
                  "is uavrouted running there? 'scripts/serve' starts one on 127.0.0.1:7878; "
                  "--server HOST:PORT or UAVROUTE_SERVER names another");
  }
}

namespace {

// Appends one page's routes to `into`; a page that resumes a route (its
// `offset` > 0) continues the last route.
void join_page(nlohmann::json& into, nlohmann::json& page_routes) {
  for (auto& r : page_routes) {
    const bool resumes = r.value("offset", 0) > 0;
    r.erase("offset");
    r.erase("legs_total");
    if (resumes && !into.empty() && into.back().at("uav") == r.at("uav")) {
      auto& last = into.back();
      for (auto& id : r.at("sequence"))
        last["sequence"].push_back(std::move(id));
      for (auto& leg : r.at("legs"))
        last["legs"].push_back(std::move(leg));
    } else {
      into.push_back(std::move(r));
    }
  }
}

}  // namespace

nlohmann::json get_routes(client::Client& c, const std::string& mission,
                          const std::vector<std::string>& uavs) {
  nlohmann::json params = {{"mission", mission}};
  if (!uavs.empty()) params["uavs"] = uavs;
  // A mission that changes between pages is read again from the start; a
  // few tries, then the pages' own versions would disagree: say so.
  for (int attempt = 0; attempt < 5; ++attempt) {
    nlohmann::json first = c.call("routes.get", params);
    nlohmann::json routes = nlohmann::json::array();
    join_page(routes, first["routes"]);
    bool same_version = true;
    for (nlohmann::json at = first.value("next", nlohmann::json()); !at.is_null();) {
      nlohmann::json more = params;
      more["after"] = at;
      nlohmann::json page = c.call("routes.get", more);
      if (page.at("version") != first.at("version")) {
        same_version = false;
        break;
      }
      join_page(routes, page["routes"]);
      at = page.value("next", nlohmann::json());
    }
    if (!same_version) continue;
    first["routes"] = std::move(routes);
    first.erase("next");
    return first;
  }
  throw Failure("routes.get: mission '" + mission + "' changed while its routes were read",
                "try again when it changes less often");
}

std::string id_list(const nlohmann::json& ids) {
  std::string out;
  for (const auto& id : ids)
    out += (out.empty() ? "" : ", ") + id.get<std::string>();
  return out.empty() ? "none" : out;
}

void print_change(const nlohmann::json& reply) {
  std::printf("version %lld; routes changed: %s\n", reply.at("version").get<long long>(),
              id_list(reply.at("changed")).c_str());
}

std::vector<std::string> split_ids(const std::string& text, const std::string& field) {
  std::vector<std::string> ids;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    const std::string id = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (id.empty()) throw InputError(field, "empty id in '" + text + "'");
    ids.push_back(id);
    if (comma == std::string::npos) return ids;
    start = comma + 1;
  }
}

void print_json(const nlohmann::json& j) {
  std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace uavroute::cli
