// The uavroute commands that talk to a running uavrouted (--server HOST:PORT).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "clients/cli/commands.hpp"
#include "clients/client/client.hpp"

namespace uavroute::cli {

namespace {

using client::Client;
using nlohmann::json;

constexpr const char* kOnlineHelp =
    "commands against a server (--server HOST:PORT, default 127.0.0.1:7878):\n"
    "  mission create NAME [--in FILE]      FILE: {\"uavs\":[...],\"destinations\":[...]}\n"
    "  mission list | mission delete NAME\n"
    "  add MISSION ID X Y [ID X Y ...]      add destinations\n"
    "  remove MISSION ID [ID ...]           cancel destinations\n"
    "  uav add MISSION ID X Y HEADING RADIUS\n"
    "  uav remove MISSION ID\n"
    "  uav update MISSION ID X Y HEADING [--visited ID,ID,...]\n"
    "  routes MISSION [--json]              the current routes (a table, or raw JSON)\n"
    "  watch MISSION [--count N] [--timeout SECONDS]\n"
    "  verify MISSION                       rebuild from scratch and compare\n"
    "  replay SCENARIO [--mission NAME] [--speed X]   stream a scenario (JSON lines)\n";

struct Parsed {
  std::string server = "127.0.0.1:7878";
  std::vector<std::string> words;
  std::map<std::string, std::string> options;
};

Parsed parse(Args args, std::initializer_list<const char*> valued,
             std::initializer_list<const char*> flags) {
  Parsed p;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string a(args[i]);
    bool known = false;
    for (const char* v : valued) {
      if (a == v) {
        if (i + 1 >= args.size()) throw std::invalid_argument(a + ": needs a value");
        p.options[a] = std::string(args[++i]);
        known = true;
      }
    }
    for (const char* f : flags) {
      if (a == f) p.options[a] = "1", known = true;
    }
    if (a == "--server") {
      if (i + 1 >= args.size()) throw std::invalid_argument("--server: needs HOST:PORT");
      p.server = std::string(args[++i]);
      known = true;
    }
    if (!known) {
      if (a.rfind("--", 0) == 0) throw std::invalid_argument("unknown option '" + a + "'");
      p.words.push_back(a);
    }
  }
  return p;
}

double number(const std::string& s, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size())
    throw std::invalid_argument(std::string(what) + ": not a number: '" + s + "'");
  return v;
}

void need(const Parsed& p, std::size_t n, const char* usage) {
  if (p.words.size() < n) throw std::invalid_argument(std::string("usage: uavroute ") + usage);
}

void print_routes(const json& r) {
  std::printf("mission %s  version %lld  cost %.1f m  lower bound %.1f m",
              r.value("mission", std::string("?")).c_str(), r["version"].get<long long>(),
              r["cost"].get<double>(), r["lower_bound"].get<double>());
  if (r["gap"].is_number()) std::printf("  gap %.1f%%", 100.0 * r["gap"].get<double>());
  std::printf("\n%-12s %6s %12s  %s\n", "uav", "stops", "length (m)", "sequence");
  for (const auto& route : r["routes"]) {
    std::string seq;
    std::size_t shown = 0;
    for (const auto& d : route["sequence"]) {
      if (shown++ == 12) {
        seq += " ...";
        break;
      }
      seq += (seq.empty() ? "" : " ") + d.get<std::string>();
    }
    std::printf("%-12s %6zu %12.1f  %s\n", route["uav"].get<std::string>().c_str(),
                route["sequence"].size(), route["length"].get<double>(), seq.c_str());
  }
}

void print_verify(const json& v) {
  std::printf(
      "verify: %s (incremental W %.3f, rebuilt W %.3f; served %.1f m, MVA %.1f m; %.2f ms "
      "to rebuild)%s%s\n",
      v["ok"].get<bool>() ? "ok" : "FAILED", v["incremental_weight"].get<double>(),
      v["rebuilt_weight"].get<double>(), v["served_cost"].get<double>(),
      v["mva_cost"].get<double>(), v["rebuild_ms"].get<double>(),
      v["detail"].get<std::string>().empty() ? "" : " ", v["detail"].get<std::string>().c_str());
}

json read_json_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument(path + ": cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return json::parse(ss.str());
}

int replay(Client& c, const Parsed& p) {
  need(p, 2, "replay SCENARIO [--mission NAME] [--speed X]");
  const std::string mission = p.options.count("--mission") ? p.options.at("--mission") : "demo";
  const double speed =
      p.options.count("--speed") ? number(p.options.at("--speed"), "--speed") : 1.0;
  std::ifstream in(p.words[1]);
  if (!in) throw std::invalid_argument(p.words[1] + ": cannot open the scenario");
  std::vector<json> steps;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) steps.push_back(json::parse(line));
  }
  const auto start = std::chrono::steady_clock::now();
  long long version = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double t = steps[i].value("t", 0.0);
    if (speed > 0) {
      std::this_thread::sleep_until(start + std::chrono::duration<double>(t / speed));
    }
    json params = steps[i]["params"];
    params["mission"] = mission;
    const json r = c.call(steps[i]["method"], params);
    if (r.contains("version")) version = r["version"];
    if ((i + 1) % 20 == 0 || i + 1 == steps.size()) {
      std::printf("[t=%6.1f s] %zu/%zu changes applied, mission version %lld\n", t, i + 1,
                  steps.size(), version);
      std::fflush(stdout);
    }
  }
  print_routes(c.call("routes.get", {{"mission", mission}}));
  const json v = c.call("mission.verify", {{"mission", mission}});
  print_verify(v);
  return v["ok"].get<bool>() ? 0 : 1;
}

}  // namespace

int online_command(std::string_view cmd, Args args) {
  try {
    Parsed p = parse(args, {"--in", "--visited", "--count", "--timeout", "--mission", "--speed"},
                     {"--json", "--help"});
    if (p.options.count("--help")) {
      std::fputs(kOnlineHelp, stdout);
      return 0;
    }
    p.words.insert(p.words.begin(), std::string(cmd));
    Client c(p.server);
    const auto& w = p.words;
    if (cmd == "mission") {
      need(p, 2, "mission create|list|delete ...");
      if (w[1] == "list") {
        const json list = c.call("mission.list");  // kept alive for the loop
        for (const auto& m : list["missions"]) {
          std::printf("%-20s version %-6lld uavs %-3zu destinations %-6zu cost %.1f m\n",
                      m["mission"].get<std::string>().c_str(), m["version"].get<long long>(),
                      m["uavs"].get<std::size_t>(), m["destinations"].get<std::size_t>(),
                      m["cost"].get<double>());
        }
        return 0;
      }
      need(p, 3, "mission create|delete NAME");
      if (w[1] == "create") {
        json params =
            p.options.count("--in") ? read_json_file(p.options.at("--in")) : json::object();
        params["mission"] = w[2];
        std::printf("created %s, version %lld\n", w[2].c_str(),
                    c.call("mission.create", params)["version"].get<long long>());
      } else if (w[1] == "delete") {
        c.call("mission.delete", {{"mission", w[2]}});
        std::printf("deleted %s\n", w[2].c_str());
      } else {
        throw std::invalid_argument("mission: create, list or delete");
      }
      return 0;
    }
    if (cmd == "add") {
      need(p, 5, "add MISSION ID X Y [ID X Y ...]");
      if ((w.size() - 2) % 3 != 0) throw std::invalid_argument("add: destinations come as ID X Y");
      json dests = json::array();
      for (std::size_t i = 2; i + 2 < w.size(); i += 3) {
        dests.push_back({{"id", w[i]}, {"x", number(w[i + 1], "X")}, {"y", number(w[i + 2], "Y")}});
      }
      const json r = c.call("destinations.add", {{"mission", w[1]}, {"destinations", dests}});
      std::printf("version %lld; routes changed: %s\n", r["version"].get<long long>(),
                  r["changed"].dump().c_str());
      return 0;
    }
    if (cmd == "remove") {
      need(p, 3, "remove MISSION ID [ID ...]");
      const json r =
          c.call("destinations.remove",
                 {{"mission", w[1]}, {"ids", std::vector<std::string>(w.begin() + 2, w.end())}});
      std::printf("version %lld; routes changed: %s\n", r["version"].get<long long>(),
                  r["changed"].dump().c_str());
      return 0;
    }
    if (cmd == "uav") {
      need(p, 4, "uav add|remove|update MISSION ID ...");
      json r;
      if (w[1] == "add") {
        need(p, 8, "uav add MISSION ID X Y HEADING RADIUS");
        r = c.call("uavs.add", {{"mission", w[2]},
                                {"uav",
                                 {{"id", w[3]},
                                  {"x", number(w[4], "X")},
                                  {"y", number(w[5], "Y")},
                                  {"heading", number(w[6], "HEADING")},
                                  {"turn_radius", number(w[7], "RADIUS")}}}});
      } else if (w[1] == "remove") {
        r = c.call("uavs.remove", {{"mission", w[2]}, {"id", w[3]}});
      } else if (w[1] == "update") {
        need(p, 7, "uav update MISSION ID X Y HEADING [--visited ID,...]");
        std::vector<std::string> visited;
        if (p.options.count("--visited")) {
          std::stringstream ss(p.options.at("--visited"));
          std::string id;
          while (std::getline(ss, id, ','))
            visited.push_back(id);
        }
        r = c.call("uavs.update", {{"mission", w[2]},
                                   {"uav",
                                    {{"id", w[3]},
                                     {"x", number(w[4], "X")},
                                     {"y", number(w[5], "Y")},
                                     {"heading", number(w[6], "HEADING")}}},
                                   {"visited", visited}});
      } else {
        throw std::invalid_argument("uav: add, remove or update");
      }
      std::printf("version %lld; routes changed: %s\n", r["version"].get<long long>(),
                  r["changed"].dump().c_str());
      return 0;
    }
    if (cmd == "routes") {
      need(p, 2, "routes MISSION [--json]");
      const json r = c.call("routes.get", {{"mission", w[1]}});
      if (p.options.count("--json")) {
        std::printf("%s\n", r.dump(2).c_str());
      } else {
        print_routes(r);
      }
      return 0;
    }
    if (cmd == "verify") {
      need(p, 2, "verify MISSION");
      const json v = c.call("mission.verify", {{"mission", w[1]}});
      print_verify(v);
      return v["ok"].get<bool>() ? 0 : 1;
    }
    if (cmd == "watch") {
      need(p, 2, "watch MISSION [--count N] [--timeout SECONDS]");
      const long count = p.options.count("--count")
                             ? static_cast<long>(number(p.options.at("--count"), "--count"))
                             : -1;
      const double timeout =
          p.options.count("--timeout") ? number(p.options.at("--timeout"), "--timeout") : 1e9;
      // A mission that does not exist yet is waited for (a replay may be
      // about to create it).
      for (bool told = false;;) {
        try {
          c.call("mission.subscribe", {{"mission", w[1]}});
          break;
        } catch (const client::RpcError& e) {
          if (e.code() != -32001) throw;
          if (!told) std::printf("waiting for mission %s\n", w[1].c_str()), told = true;
          std::fflush(stdout);
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
        }
      }
      std::printf("watching %s\n", w[1].c_str());
      std::fflush(stdout);
      for (long seen = 0; count < 0 || seen < count; ++seen) {
        const auto n =
            c.next_notification(std::chrono::milliseconds(static_cast<long long>(timeout * 1000)));
        if (!n) break;
        const json& q = (*n)["params"];
        if ((*n)["method"] != "routes.changed") {
          std::printf("%s\n", n->dump().c_str());
          break;
        }
        std::string uavs;
        for (const auto& r : q["routes"])
          uavs += (uavs.empty() ? "" : ",") + r["uav"].get<std::string>();
        std::printf("version %lld  cost %.1f m  lower bound %.1f m  changed: %s%s\n",
                    q["version"].get<long long>(), q["cost"].get<double>(),
                    q["lower_bound"].get<double>(), uavs.c_str(),
                    q["removed"].empty() ? "" : ("  removed: " + q["removed"].dump()).c_str());
        std::fflush(stdout);
      }
      return 0;
    }
    if (cmd == "replay") return replay(c, p);
    throw std::invalid_argument("unknown command");
  } catch (const client::RpcError& e) {
    std::fprintf(stderr, "error: %d %s\n", e.code(), e.what());
    return 1;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}

const char* online_help() {
  return kOnlineHelp;
}

}  // namespace uavroute::cli
