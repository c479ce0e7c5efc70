#include "server/store/record_codec.hpp"

#include <array>
#include <bit>
#include <cstring>
#include <optional>

#include "core/error.hpp"
#include "core/limits.hpp"

namespace uavroute::server {

namespace {

enum Tag : std::uint8_t {
  kCreate = 1,
  kAddDestinations = 2,
  kRemoveDestinations = 3,
  kAddUav = 4,
  kRemoveUav = 5,
  kUpdateUav = 6,
  kSetHome = 7,
  kSetObjective = 8,
  kAddTerminals = 9,
  kRemoveTerminals = 10,
  kCreateLanding = 11,  // mission.create with landing sites: kCreate's, the sites before the frame
  kCreateCapped = 12,   // mission.create with max_uavs: kCreate's, u32 max_uavs before the frame
  kSnapshot = 100,
};
constexpr std::uint8_t kOriginMark = 0x6f;  // 'o'
// What may follow a snapshot's frame: a landing mission's sites (format 3)
// or a capped mission's max_uavs (format 4).
constexpr std::uint8_t kLandingSection = 1;
constexpr std::uint8_t kCapSection = 2;

class Writer {
 public:
  Bytes out;
  void u8(std::uint8_t v) { out.push_back(v); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
      out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i)
      out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out.insert(out.end(), s.begin(), s.end());
  }
  void point(const Point& p) { f64(p.x), f64(p.y); }
  void pose(const Pose& p) { f64(p.x), f64(p.y), f64(p.heading); }
  void uav(const Uav& u) {
    str(u.id);
    pose(u.pose);
    f64(u.turn_radius);
    u8(u.home ? 1 : 0);
    if (u.home) pose(*u.home);
    f64(u.speed);  // format 3
    range(u.max_length);
  }
  void range(const std::optional<double>& r) {
    u8(r ? 1 : 0);
    if (r) f64(*r);
  }
  void objective(ObjectiveKind k) { u8(k == ObjectiveKind::makespan ? 1 : 0); }
  void strings(const std::vector<std::string>& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    for (const auto& s : v)
      str(s);
  }
  void destinations(const std::vector<Destination>& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    for (const auto& d : v)
      str(d.id), point(d.at), u32(d.priority);
  }
  // The frame closes a create record and a snapshot (formats 2, 3): 0 for the
  // plane, or the mark and a WGS84 mission's origin.
  void origin(const std::optional<LatLon>& o) {
    if (!o) return u8(0);
    u8(kOriginMark), f64(o->lat), f64(o->lon);
  }
  void terminals(const std::vector<Terminal>& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    for (const auto& t : v)
      str(t.id), point(t.at);
  }
};

class Reader {
 public:
  explicit Reader(const Bytes& b) : b_(b) {}
  /// Bodies of formats 1 and 2 (before the fleet's fields) have no speeds,
  /// ranges, priorities or objectives: they read as the defaults.
  void set_format(std::uint8_t f) { format_ = f; }
  bool fleet() const { return format_ >= 3; }
  bool capped() const { return format_ >= 4; }  // max_uavs came with format 4
  std::uint8_t u8() {
    need(1);
    return b_[at_++];
  }
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<std::uint32_t>(b_[at_++]) << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i)
      v |= static_cast<std::uint64_t>(b_[at_++]) << (8 * i);
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string str() {
    const std::uint32_t n = u32();
    need(n);
    std::string s(reinterpret_cast<const char*>(b_.data() + at_), n);
    at_ += n;
    return s;
  }
  // A count of items each at least `least` bytes long (bounds the allocation).
  std::size_t count(std::size_t least) {
    const std::uint32_t n = u32();
    if (static_cast<std::uint64_t>(n) * least > b_.size() - at_) fail("count beyond the body");
    return n;
  }
  Point point() { return {f64(), f64()}; }
  Pose pose() { return {f64(), f64(), f64()}; }
  Uav uav() {
    Uav u;
    u.id = str();
    u.pose = pose();
    u.turn_radius = f64();
    const std::uint8_t has_home = u8();
    if (has_home > 1) fail("bad home flag");
    if (has_home) u.home = pose();
    if (fleet()) {
      u.speed = f64();
      u.max_length = range();
    }
    return u;
  }
  std::optional<double> range() {
    const std::uint8_t has = u8();
    if (has > 1) fail("bad range flag");
    if (!has) return std::nullopt;
    return f64();
  }
  ObjectiveKind objective() {
    const std::uint8_t k = u8();
    if (k > 1) fail("bad objective");
    return k == 1 ? ObjectiveKind::makespan : ObjectiveKind::total;
  }
  std::vector<std::string> strings() {
    std::vector<std::string> v(count(4));
    for (auto& s : v)
      s = str();
    return v;
  }
  std::vector<Destination> destinations() {
    std::vector<Destination> v(count(20));
    for (auto& d : v) {
      d.id = str(), d.at = point();
      if (fleet()) d.priority = u32();
    }
    return v;
  }
  // What Writer::origin wrote (a format 1 body has no frame: the plane).
  std::optional<LatLon> origin(std::uint8_t format) {
    if (format < 2) return std::nullopt;
    const std::uint8_t frame = u8();
    if (frame == 0) return std::nullopt;
    if (frame != kOriginMark) fail("bad frame");
    LatLon o{f64(), f64()};
    try {
      check_lat_lon(o, "origin");
    } catch (const Error&) {
      fail("origin out of range");
    }
    return o;
  }
  std::vector<Terminal> terminals() {
    std::vector<Terminal> v(count(20));
    for (auto& t : v)
      t.id = str(), t.at = point();
    return v;
  }
  std::size_t max_uavs() {
    const std::uint32_t p = u32();
    if (p < 1 || p > limits::kMaxUavs) fail("max_uavs out of range");
    return p;
  }
  bool done() const { return at_ == b_.size(); }
  void end() const {
    if (at_ != b_.size()) fail("trailing bytes");
  }
  [[noreturn]] static void fail(const std::string& why) { throw DecodeError("record: " + why); }

 private:
  void need(std::size_t n) const {
    if (b_.size() - at_ < n) fail("cut short");
  }
  const Bytes& b_;
  std::size_t at_ = 0;
  std::uint8_t format_ = kRecordFormat;
};

struct Encode {
  Writer& w;
  void operator()(const CreateMission& c) const {
    // A mission has landing sites or a cap, never both (validation).
    w.u8(!c.terminals.empty() ? kCreateLanding : c.max_uavs ? kCreateCapped : kCreate);
    w.u32(static_cast<std::uint32_t>(c.uavs.size()));
    for (const Uav& u : c.uavs)
      w.uav(u);
    w.destinations(c.destinations);
    w.objective(c.objective);
    if (!c.terminals.empty()) w.terminals(c.terminals);
    if (c.terminals.empty() && c.max_uavs) w.u32(static_cast<std::uint32_t>(*c.max_uavs));
    w.origin(c.origin);
  }
  void operator()(const AddDestinations& c) const {
    w.u8(kAddDestinations), w.destinations(c.destinations);
  }
  void operator()(const RemoveDestinations& c) const {
    w.u8(kRemoveDestinations), w.strings(c.ids);
  }
  void operator()(const AddUav& c) const { w.u8(kAddUav), w.uav(c.uav); }
  void operator()(const RemoveUav& c) const { w.u8(kRemoveUav), w.str(c.id); }
  void operator()(const UpdateUav& c) const {
    w.u8(kUpdateUav), w.str(c.id), w.pose(c.pose), w.strings(c.visited), w.range(c.max_length);
  }
  void operator()(const SetHome& c) const { w.u8(kSetHome), w.str(c.id), w.pose(c.home); }
  void operator()(const SetObjective& c) const { w.u8(kSetObjective), w.objective(c.objective); }
  void operator()(const AddTerminals& c) const { w.u8(kAddTerminals), w.terminals(c.terminals); }
  void operator()(const RemoveTerminals& c) const { w.u8(kRemoveTerminals), w.strings(c.ids); }
};

// Formats 1 (no frame, no fleet fields) and 2 (the frame, no fleet fields)
// are still read; see kRecordFormat.
std::uint8_t check_format(Reader& r) {
  const std::uint8_t format = r.u8();
  if (format < 1 || format > kRecordFormat) {
    Reader::fail("unknown format " + std::to_string(format));
  }
  r.set_format(format);
  return format;
}

}  // namespace

Bytes encode_command(const Command& command) {
  Writer w;
  w.u8(kRecordFormat);
  std::visit(Encode{w}, command);
  return std::move(w.out);
}

Command decode_command(const Bytes& body) {
  Reader r(body);
  const std::uint8_t format = check_format(r);
  Command out;
  const std::uint8_t tag = r.u8();
  switch (tag) {
    case kCreate:
    case kCreateLanding:
    case kCreateCapped: {
      CreateMission c;
      c.uavs.resize(r.count(37));
      for (auto& u : c.uavs)
        u = r.uav();
      c.destinations = r.destinations();
      if (r.fleet()) c.objective = r.objective();
      if (tag == kCreateLanding) {
        if (!r.fleet()) Reader::fail("unknown command tag");
        c.terminals = r.terminals();
        if (c.terminals.empty()) Reader::fail("a landing mission without sites");
      }
      if (tag == kCreateCapped) {
        if (!r.capped()) Reader::fail("unknown command tag");
        c.max_uavs = r.max_uavs();
      }
      c.origin = r.origin(format);
      out = std::move(c);
      break;
    }
    case kAddTerminals:  // landing sites came with format 3
      if (!r.fleet()) Reader::fail("unknown command tag");
      out = AddTerminals{r.terminals()};
      break;
    case kRemoveTerminals:
      if (!r.fleet()) Reader::fail("unknown command tag");
      out = RemoveTerminals{r.strings()};
      break;
    case kAddDestinations:
      out = AddDestinations{r.destinations()};
      break;
    case kRemoveDestinations:
      out = RemoveDestinations{r.strings()};
      break;
    case kAddUav:
      out = AddUav{r.uav()};
      break;
    case kRemoveUav:
      out = RemoveUav{r.str()};
      break;
    case kUpdateUav: {
      UpdateUav c;
      c.id = r.str();
      c.pose = r.pose();
      c.visited = r.strings();
      if (r.fleet()) c.max_length = r.range();
      out = std::move(c);
      break;
    }
    case kSetHome: {
      SetHome c;
      c.id = r.str();
      c.home = r.pose();
      out = std::move(c);
      break;
    }
    case kSetObjective:
      if (!r.fleet()) Reader::fail("unknown command tag");
      out = SetObjective{r.objective()};
      break;
    default:
      Reader::fail("unknown command tag");
  }
  r.end();
  return out;
}

Bytes encode_snapshot(const MissionSnapshot& s) {
  Writer w;
  w.u8(kRecordFormat);
  w.u8(kSnapshot);
  w.u64(s.version);
  w.objective(s.objective);
  w.u32(static_cast<std::uint32_t>(s.uavs.size()));
  for (const auto& u : s.uavs) {
    w.uav(u.uav);
    w.u64(u.vertex);
    w.point(u.anchor);
  }
  w.u32(static_cast<std::uint32_t>(s.destinations.size()));
  for (const auto& d : s.destinations) {
    w.str(d.destination.id);
    w.point(d.destination.at);
    w.u32(d.destination.priority);
    w.u64(d.vertex);
  }
  w.origin(s.origin);
  if (s.landing) {
    // Landing sites after the rest (a snapshot without them ends above).
    w.u8(kLandingSection);
    w.u32(static_cast<std::uint32_t>(s.terminals.size()));
    for (const auto& t : s.terminals) {
      w.str(t.terminal.id);
      w.point(t.terminal.at);
      w.u8(t.in_use ? 1 : 0);
    }
  } else if (s.max_uavs) {
    w.u8(kCapSection);
    w.u32(static_cast<std::uint32_t>(*s.max_uavs));
  }
  return std::move(w.out);
}

MissionSnapshot decode_snapshot(const Bytes& body) {
  Reader r(body);
  const std::uint8_t format = check_format(r);
  if (r.u8() != kSnapshot) Reader::fail("not a snapshot");
  MissionSnapshot s;
  s.version = r.u64();
  if (r.fleet()) s.objective = r.objective();
  s.uavs.resize(r.count(61));
  for (auto& u : s.uavs) {
    u.uav = r.uav();
    u.vertex = r.u64();
    u.anchor = r.point();
  }
  s.destinations.resize(r.count(28));
  for (auto& d : s.destinations) {
    d.destination.id = r.str();
    d.destination.at = r.point();
    if (r.fleet()) d.destination.priority = r.u32();
    d.vertex = r.u64();
  }
  s.origin = r.origin(format);
  const std::optional<std::uint8_t> section =
      r.fleet() && !r.done() ? std::optional<std::uint8_t>(r.u8()) : std::nullopt;
  if (section == kCapSection && r.capped()) {
    s.max_uavs = r.max_uavs();
  } else if (section) {
    if (*section != kLandingSection) Reader::fail("bad section after the frame");
    s.landing = true;
    s.terminals.resize(r.count(21));
    for (auto& t : s.terminals) {
      t.terminal.id = r.str();
      t.terminal.at = r.point();
      const std::uint8_t in_use = r.u8();
      if (in_use > 1) Reader::fail("bad in-use flag");
      t.in_use = in_use == 1;
    }
  }
  r.end();
  return s;
}

std::uint32_t row_crc(std::int64_t mission, std::uint64_t seq, std::uint64_t version,
                      const Bytes& body) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k)
        c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xffffffffu;
  auto feed = [&](const std::uint8_t* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      crc = table[(crc ^ p[i]) & 0xffu] ^ (crc >> 8);
  };
  Writer head;
  head.u64(static_cast<std::uint64_t>(mission));
  head.u64(seq);
  head.u64(version);
  feed(head.out.data(), head.out.size());
  feed(body.data(), body.size());
  return crc ^ 0xffffffffu;
}

}  // namespace uavroute::server
