// The length of the tests' long random streams (changes, points, search
// iterations): what the test asks for, or a share of it when the
// environment variable UAVROUTE_TEST_STREAM_PERCENT says so. The sanitizer
// stage of scripts/test sets it (docs/testing.md): there every step costs
// ten to thirty times more, and the same checks on a shorter stream find
// the same memory and undefined-behaviour errors. The release run leaves it
// unset and runs every stream in full.
#pragma once

#include <algorithm>
#include <cstdlib>

namespace uavroute::test {

/// `full`, or UAVROUTE_TEST_STREAM_PERCENT (1..100) per cent of it, at
/// least 1. Any other value of the variable is ignored (the full length).
template <typename Int>
Int stream_length(Int full) {
  const char* text = std::getenv("UAVROUTE_TEST_STREAM_PERCENT");
  if (text == nullptr) return full;
  char* end = nullptr;
  const long percent = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || percent < 1 || percent > 100) return full;
  const long long scaled = static_cast<long long>(full) * percent / 100;
  return static_cast<Int>(std::max(1LL, scaled));
}

}  // namespace uavroute::test
