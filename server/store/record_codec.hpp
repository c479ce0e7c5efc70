// The store's own record format (docs/storage.md): typed commands and
// mission snapshots as bytes, independent of the wire JSON.
//
// Little-endian; strings as a u32 byte count and the bytes; doubles as their
// IEEE-754 bits (so a replay sees exactly the values that were applied);
// counts as u32. Every body starts with a format byte and a tag. Decoding is
// bounds-checked and refuses trailing bytes: a body either decodes to what
// was encoded or throws DecodeError. A CRC-32 over the row (mission key,
// sequence number, version, body) is stored beside each body.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "incremental/commands.hpp"
#include "incremental/mission.hpp"

namespace uavroute::server {

using Bytes = std::vector<std::uint8_t>;

class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Format of bodies written by this version. Format 3: the fleet's fields
/// (a UAV's speed and range, a destination's priority, the mission's
/// objective, a range in uavs.update, mission.set_objective), landing
/// sites (terminals.add/remove, a create with sites, a snapshot's sites
/// after its frame) and, closing create records and snapshots, the
/// mission's frame. Format 4: a mission's cap on the UAVs it flies
/// (max_uavs: a create record of its own tag, a snapshot's section after
/// its frame). Format 3 bodies read as format 4 (no cap); format 2 bodies
/// (the frame, no fleet fields) and format 1 bodies (neither) still decode,
/// the missing fields at their defaults.
inline constexpr std::uint8_t kRecordFormat = 4;

Bytes encode_command(const Command& command);
Command decode_command(const Bytes& body);

Bytes encode_snapshot(const MissionSnapshot& snapshot);
MissionSnapshot decode_snapshot(const Bytes& body);

/// CRC-32 (IEEE 802.3) of the row's identity and body.
std::uint32_t row_crc(std::int64_t mission, std::uint64_t seq, std::uint64_t version,
                      const Bytes& body);

}  // namespace uavroute::server
