#include "clients/cli/cli_support.hpp"

#include <unistd.h>

#include <boost/system/system_error.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "clients/cli/online_support.hpp"
#include "core/error.hpp"

namespace uavroute::cli {

namespace {

// Parses all of `s` as a double; false when any of it is not a number.
bool parse_double(const std::string& s, double& out) {
  const char* end = s.data() + s.size();
  const auto res = std::from_chars(s.data(), end, out);
  return res.ec == std::errc() && res.ptr == end;
}

std::string format_bound(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

void print_error(const std::string& message, const std::string& hint = "") {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  if (!hint.empty()) std::fprintf(stderr, "hint: %s\n", hint.c_str());
}

// The exit status and hint for an error the server returned.
int rpc_failure(const client::RpcError& e) {
  switch (e.code()) {
    case protocol::kParseError:
    case protocol::kInvalidRequest:
    case protocol::kInvalidParams:
      print_error(e.what());
      return kBadInput;
    case protocol::kUnknownMission:
      print_error(e.what(), "'uavroute mission list' shows the missions on the server");
      return kFailed;
    case protocol::kUnauthorized:
      print_error(e.what(), "the server wants a token: --token-file FILE, or UAVROUTE_TOKEN");
      return kFailed;
    default:
      print_error(e.what());
      return kFailed;
  }
}

// Lists subcommands by their summary: the first line of the description.
class SummaryFormatter : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override {
    const std::string& d = sub->get_description();
    std::stringstream out;
    CLI::detail::format_help(out, sub->get_display_name(true), d.substr(0, d.find('\n')),
                             get_column_width());
    return out.str();
  }
  // A blank line between a description of several lines and the usage.
  std::string make_description(const CLI::App* app) const override {
    const std::string d = CLI::Formatter::make_description(app);
    return app->get_description().find('\n') == std::string::npos ? d : d + "\n";
  }
};

// The deepest command given on the command line ("uav", then "add"...).
CLI::App* deepest(CLI::App* app) {
  for (;;) {
    const auto subs = app->get_subcommands();
    if (subs.empty()) return app;
    app = subs.back();
  }
}

std::string command_path(const CLI::App* app) {
  std::string path;
  for (; app != nullptr; app = app->get_parent())
    path = app->get_name() + (path.empty() ? "" : " " + path);
  return path;
}

// Every subcommand `app` defines (parsed or not).
std::vector<const CLI::App*> defined_subcommands(const CLI::App* app) {
  return app->get_subcommands(std::function<bool(const CLI::App*)>{});
}

std::string subcommand_names(const CLI::App* app) {
  std::string names;
  for (const CLI::App* sub : defined_subcommands(app)) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return names;
}

}  // namespace

int report_parse_error(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
  CLI::App* cmd = deepest(&app);
  std::string message = e.what();
  const auto extras = app.remaining(true);
  const bool wants_command = !defined_subcommands(cmd).empty() && cmd->get_subcommands().empty();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr && !extras.empty()) {
    message = (cmd == &app ? "unknown command '" : "unexpected argument '") + extras.front() + "'";
  } else if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr && wants_command) {
    message = cmd->get_name() + ": " +
              (extras.empty() ? "expected a command" : "unknown command '" + extras.front() + "'") +
              " (one of " + subcommand_names(cmd) + ")";
  } else if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
    // Name the first required argument not given, as every other error does.
    for (const CLI::Option* opt : cmd->get_options()) {
      if (opt->get_required() && opt->count() == 0) {
        message = opt->get_name() + ": missing";
        break;
      }
    }
  }
  std::fprintf(stderr, "error: %s\nhint: '%s --help' shows the usage\n", message.c_str(),
               command_path(cmd).c_str());
  return kBadInput;
}

void name_command_groups(CLI::App& app, const std::string& group) {
  for (CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) {
    if (sub->get_group() == "Subcommands") sub->group(group);
    name_command_groups(*sub, "Commands");
  }
}

int report_no_command(CLI::App& app) {
  std::fputs(app.help().c_str(), stderr);
  return kBadInput;
}

void use_summary_formatter(CLI::App& app) {
  auto f = std::make_shared<SummaryFormatter>();
  f->column_width(24);
  f->label("SUBCOMMAND", "COMMAND");
  f->label("SUBCOMMANDS", "COMMANDS");
  app.formatter(f);
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0.0;
        if (!parse_double(s, v)) {
          // from_chars reports 1e999 as out of range: a number, but not finite.
          if (std::from_chars(s.data(), s.data() + s.size(), v).ec ==
              std::errc::result_out_of_range)
            return "must be a finite number";
          return "not a number: '" + s + "'";
        }
        if (!std::isfinite(v)) return "must be a finite number";
        return "";
      },
      "", "finite number");
}

CLI::Validator number_in(double lo, double hi) {
  const CLI::Validator finite = finite_number();
  return CLI::Validator(
      [finite, lo, hi](std::string& s) -> std::string {
        std::string reason = finite(s);
        if (!reason.empty()) return reason;
        double v = 0.0;
        parse_double(s, v);
        if (v < lo || v > hi) return "must be from " + format_bound(lo) + " to " + format_bound(hi);
        return "";
      },
      "", "number in range");
}

CLI::Validator whole_number(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        long long v = 0;
        const char* end = s.data() + s.size();
        const auto res = std::from_chars(s.data(), end, v);
        if (res.ec != std::errc() || res.ptr != end) return "not a whole number: '" + s + "'";
        if (v < lo || v > hi)
          return "must be from " + std::to_string(lo) + " to " + std::to_string(hi);
        return "";
      },
      "", "whole number");
}

CLI::Validator host_port() {
  return CLI::Validator(
      [](std::string& list) -> std::string {
        // One address, or several servers on one store: "a:7878,b:7878".
        for (std::size_t start = 0;;) {
          const std::size_t comma = list.find(',', start);
          const std::string s =
              list.substr(start, comma == std::string::npos ? comma : comma - start);
          const auto colon = s.rfind(':');
          if (colon == std::string::npos || colon == 0)
            return "expected HOST:PORT, got '" + s + "'";
          const std::string port = s.substr(colon + 1);
          long long p = 0;
          const auto res = std::from_chars(port.data(), port.data() + port.size(), p);
          if (res.ec != std::errc() || res.ptr != port.data() + port.size() || p < 1 || p > 65535)
            return "port must be a whole number from 1 to 65535, got '" + port + "'";
          if (comma == std::string::npos) return "";
          start = comma + 1;
        }
      },
      "", "host:port");
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    print_error(e.what());
    return kBadInput;
  } catch (const Error& e) {  // core errors name their field too
    print_error(e.what());
    return kBadInput;
  } catch (const nlohmann::json::exception& e) {
    print_error(std::string("not valid JSON: ") + e.what());
    return kBadInput;
  } catch (const protocol::ProtocolError& e) {  // the protocol's readers, on bad input
    print_error(e.what());
    return e.code() == protocol::kInternalError ? kInternal : kBadInput;
  } catch (const Failure& e) {
    print_error(e.what(), e.hint());
    return kFailed;
  } catch (const client::RpcError& e) {
    return rpc_failure(e);
  } catch (const boost::system::system_error& e) {
    print_error("server: the connection failed: " + e.code().message());
    return kFailed;
  } catch (const std::exception& e) {
    print_error(std::string("internal: ") + e.what());
    return kInternal;
  }
}

void on_run(CLI::App* command, Context& ctx, std::function<int()> body) {
  command->callback([&ctx, body = std::move(body)] { ctx.status = guarded(body); });
}

std::string read_text_file(const std::string& path, const std::string& field) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(field, "cannot open '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw InputError(field, "cannot read '" + path + "'");
  return ss.str();
}

void write_text_file(const std::string& path, const std::string& field, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f || !(f << text) || !f.flush()) throw InputError(field, "cannot write '" + path + "'");
}

std::string read_stdin() {
  std::ostringstream ss;
  ss << std::cin.rdbuf();
  return ss.str();
}

bool stdin_is_terminal() {
  return ::isatty(STDIN_FILENO) == 1;
}

void add_online_footer(CLI::App* command) {
  command->footer(
      "The server is --server HOST:PORT (before or after the command), else\n"
      "$UAVROUTE_SERVER, else 127.0.0.1:7878; a list HOST:PORT,HOST:PORT names\n"
      "servers sharing a store, tried in turn.\n"
      "Exit status: 0 done, 1 refused by the server or the server unreachable,\n"
      "2 bad input ('error: FIELD: reason').");
}

}  // namespace uavroute::cli
