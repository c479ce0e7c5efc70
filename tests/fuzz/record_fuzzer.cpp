// libFuzzer harness over the store's record decoder: any bytes either are
// refused with DecodeError or decode to a command (or snapshot) that the
// encoder writes back. A body of the current format must come back as
// exactly those bytes; a body of an older format (still read, its missing
// fields at their defaults) comes back in the current format, and that
// record must decode and encode to itself. Nothing else may happen.
#include <cstdint>
#include <cstdlib>

#include "server/store/record_codec.hpp"

using namespace uavroute;
using namespace uavroute::server;

namespace {

template <class Decode, class Encode>
void round_trip(const Bytes& body, Decode decode, Encode encode) {
  Bytes again;
  try {
    again = encode(decode(body));
  } catch (const DecodeError&) {
    return;
  }
  if (again.empty() || again[0] != kRecordFormat) std::abort();
  if (body[0] == kRecordFormat) {
    if (again != body) std::abort();
  } else if (encode(decode(again)) != again) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Bytes body(data, data + size);
  round_trip(
      body, [](const Bytes& b) { return decode_command(b); },
      [](const Command& c) { return encode_command(c); });
  round_trip(
      body, [](const Bytes& b) { return decode_snapshot(b); },
      [](const MissionSnapshot& s) { return encode_snapshot(s); });
  return 0;
}
