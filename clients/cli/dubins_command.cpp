// `uavroute dubins`: one shortest Dubins path per input line.
#include <charconv>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "clients/cli/commands.hpp"
#include "core/dubins.hpp"
#include "core/error.hpp"

namespace uavroute::cli {

namespace {

constexpr const char* kHelp =
    "usage: uavroute dubins < INPUT\n"
    "\n"
    "Reads lines 'x0 y0 th0 x1 y1 th1 r' (metres, radians counter-clockwise\n"
    "from +x, turning radius r > 0) and prints 'LENGTH WORD' for each: the\n"
    "length of the shortest Dubins path and its word (LSL, LSR, RSL, RSR,\n"
    "RLR, LRL). Blank lines and lines starting with '#' are skipped. A line\n"
    "that fails prints 'error: line N: reason' on stderr and the run goes on;\n"
    "the exit status is 1 if any line failed.\n";

constexpr const char* kFieldNames[7] = {"x0", "y0", "th0", "x1", "y1", "th1", "r"};

// Splits on blanks and parses exactly seven numbers; throws a message naming
// the field at fault.
std::vector<double> parse_line(const std::string& line) {
  std::vector<double> v;
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
      ++j;
    if (v.size() == 7) throw std::string("more than 7 fields");
    double x = 0.0;
    const auto res = std::from_chars(line.data() + i, line.data() + j, x);
    if (res.ec != std::errc() || res.ptr != line.data() + j) {
      throw std::string(kFieldNames[v.size()]) + ": not a number: '" + line.substr(i, j - i) + "'";
    }
    v.push_back(x);
    i = j;
  }
  if (v.size() < 7) {
    throw std::string("expected 7 fields (x0 y0 th0 x1 y1 th1 r), got ") + std::to_string(v.size());
  }
  return v;
}

}  // namespace

int dubins_command(Args args) {
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    std::fprintf(stderr, "uavroute dubins: unknown option '%.*s'\n", static_cast<int>(a.size()),
                 a.data());
    return 2;
  }
  std::string line;
  long line_no = 0;
  bool failed = false;
  while (std::getline(std::cin, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    try {
      const auto v = parse_line(line);
      const DubinsPath p = dubins_shortest({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6]);
      const auto w = word_name(p.word());
      std::printf("%.15g %.*s\n", p.length(), static_cast<int>(w.size()), w.data());
    } catch (const std::string& reason) {
      std::fprintf(stderr, "error: line %ld: %s\n", line_no, reason.c_str());
      failed = true;
    } catch (const Error& e) {
      // Core errors name the core's own fields; say which input columns they are.
      std::string field = e.field();
      if (field.rfind("from.", 0) == 0) field = field.substr(5) + "0";
      if (field.rfind("to.", 0) == 0) field = field.substr(3) + "1";
      if (field == "heading0") field = "th0";
      if (field == "heading1") field = "th1";
      if (field == "turn_radius") field = "r";
      const std::string what = e.what();
      const auto colon = what.find(": ");
      const std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
      std::fprintf(stderr, "error: line %ld: %s: %s\n", line_no, field.c_str(), reason.c_str());
      failed = true;
    }
  }
  std::fflush(stdout);
  return failed ? 1 : 0;
}

}  // namespace uavroute::cli
