// libFuzzer harness over the store's record decoder: any bytes either decode
// to a command (or snapshot) that encodes back to exactly those bytes, or
// are refused with DecodeError. Nothing else may happen.
#include <cstdint>
#include <cstdlib>

#include "server/store/record_codec.hpp"

using namespace uavroute::server;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Bytes body(data, data + size);
  try {
    if (encode_command(decode_command(body)) != body) std::abort();
  } catch (const DecodeError&) {
  }
  try {
    if (encode_snapshot(decode_snapshot(body)) != body) std::abort();
  } catch (const DecodeError&) {
  }
  return 0;
}
