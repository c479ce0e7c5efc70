#include "server/protocol/line.hpp"

#include <cfloat>
#include <optional>
#include <vector>

#include "server/protocol/errors.hpp"

namespace uavroute::protocol {

using nlohmann::json;

namespace {

// Builds the DOM from SAX events (nlohmann's own parser, iterative), with a
// depth limit, and remembers where a number overflowed.
class Builder {
 public:
  json result;
  std::optional<std::size_t> overflow_at;  // chars read when a number overflowed
  std::string error;

  bool null() { return put(json(nullptr)); }
  bool boolean(bool v) { return put(json(v)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return put(json(v)); }
  bool string(json::string_t& v) { return put(json(std::move(v))); }
  bool binary(json::binary_t&) { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool key(json::string_t& k) {
    key_ = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string&, const json::exception& e) {
    if (e.id == 406) {
      overflow_at = position;  // "number overflow"
    } else {
      // The parser's own text, cut before it quotes what it last read (the
      // client's bytes).
      std::string why = e.what();
      if (const auto quoted = why.find("; last read:"); quoted != std::string::npos) {
        why.resize(quoted);
      }
      error = "not JSON at byte " + std::to_string(position) + ": " + printable(why, 200);
    }
    return false;
  }

 private:
  bool fail(std::string why) {
    error = std::move(why);
    return false;
  }
  // Places a value where the parser is: the root, an array member, or the
  // member named by the last key.
  json* place(json v) {
    if (stack_.empty()) {
      result = std::move(v);
      return &result;
    }
    json& top = *stack_.back();
    if (top.is_array()) {
      top.push_back(std::move(v));
      return &top.back();
    }
    json& slot = top[key_];
    slot = std::move(v);
    return &slot;
  }
  bool put(json v) {
    place(std::move(v));
    return true;
  }
  bool open(json v) {
    if (stack_.size() >= kMaxDepth) {
      return fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    stack_.push_back(place(std::move(v)));
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  std::vector<json*> stack_;
  std::string key_;
};

bool number_char(char c) {
  return (c >= '0' && c <= '9') || c == 'e' || c == 'E' || c == '+' || c == '-' || c == '.';
}

}  // namespace

std::string printable(std::string_view text, std::size_t most) {
  std::string out;
  for (char c : text.substr(0, most)) {
    const auto u = static_cast<unsigned char>(c);
    out.push_back(u >= 0x20 && u < 0x7f ? c : '?');
  }
  if (text.size() > most) out += "...";
  return out;
}

json parse_line(std::string_view line) {
  if (const auto nul = line.find('\0'); nul != std::string_view::npos) {
    throw ProtocolError(kParseError, "",
                        "not JSON: a raw NUL byte at byte " + std::to_string(nul + 1));
  }
  std::string text(line);
  // Each pass replaces one overflowing number literal by ±DBL_MAX; a line of
  // 1 MiB holds at most a few hundred thousand of them, so bound the passes.
  for (int pass = 0; pass < 1000; ++pass) {
    Builder b;
    const bool ok = json::sax_parse(text.begin(), text.end(), &b);
    if (ok) return std::move(b.result);
    if (!b.overflow_at) {
      throw ProtocolError(kParseError, "", b.error.empty() ? "not JSON" : b.error);
    }
    // The literal ends where the lexer stopped; it starts after the last
    // character that cannot be part of a number.
    std::size_t end = std::min(*b.overflow_at, text.size());
    while (end < text.size() && number_char(text[end]))
      ++end;
    std::size_t start = std::min(*b.overflow_at, text.size());
    while (start > 0 && number_char(text[start - 1]))
      --start;
    const bool negative = start < end && text[start] == '-';
    text.replace(start, end - start,
                 negative ? "-1.7976931348623157e308" : "1.7976931348623157e308");
  }
  throw ProtocolError(kParseError, "", "not JSON: too many numbers out of range");
}

std::string dump(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace uavroute::protocol
