#pragma once
// Whitespace-separated fields of one log line, parsed with std::from_chars. A bad
// field throws FieldError (field name + reason); the caller adds file and line.
// Private to io/.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace umbra::io::detail {

struct FieldError {
  std::string field;
  std::string reason;
};

/// A field's name, with an index for repeated fields ("range 17"); built into a
/// string only when there is an error.
struct FieldName {
  const char* name;
  long index = -1;
  std::string str() const { return index < 0 ? std::string(name) : std::string(name) + " " + std::to_string(index); }
};

/// The token for an error message: at most 40 bytes, bytes that are not printable ASCII
/// as \xNN (a corrupted log must not put control characters into the one-line reason).
inline std::string quoted(std::string_view token) {
  constexpr std::size_t kMax = 40;
  static const char* digits = "0123456789abcdef";
  std::string q = "'";
  for (const char ch : token.substr(0, kMax)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f && c != '\\')
      q += ch;
    else
      q += std::string("\\x") + digits[c >> 4] + digits[c & 0xF];
  }
  if (token.size() > kMax) q += "...";
  return q + "'";
}

class Fields {
 public:
  explicit Fields(std::string_view text) : rest_(text) {}

  /// The next token, empty at the end of the line.
  std::string_view token() {
    std::size_t b = 0;
    while (b < rest_.size() && is_space(rest_[b])) ++b;
    std::size_t e = b;
    while (e < rest_.size() && !is_space(rest_[e])) ++e;
    const std::string_view t = rest_.substr(b, e - b);
    rest_.remove_prefix(e);
    return t;
  }

  std::string_view required(FieldName f) {
    const std::string_view t = token();
    if (t.empty()) throw FieldError{f.str(), "missing field"};
    return t;
  }

  /// Any number, including nan and inf (ranges are judged by the caller).
  double number(FieldName f) {
    const std::string_view t = required(f);
    double v = 0.0;
    if (!parse_double(t, &v)) throw FieldError{f.str(), "expected a number, got " + quoted(t)};
    return v;
  }

  double finite(FieldName f) {
    const std::string_view t = required(f);
    double v = 0.0;
    if (!parse_double(t, &v)) throw FieldError{f.str(), "expected a number, got " + quoted(t)};
    if (!std::isfinite(v)) throw FieldError{f.str(), "expected a finite number, got " + quoted(t)};
    return v;
  }

  long integer(FieldName f) {
    const std::string_view t = required(f);
    long v = 0;
    const char* b = t.data();
    if (*b == '+') ++b;
    const auto r = std::from_chars(b, t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
      throw FieldError{f.str(), "expected an integer, got " + quoted(t)};
    return v;
  }

  long count(FieldName f, long lo, long hi) {
    const long v = integer(f);
    if (v < lo || v > hi)
      throw FieldError{f.str(), "expected a count in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                    std::to_string(v)};
    return v;
  }

  bool at_end() {
    std::size_t b = 0;
    while (b < rest_.size() && is_space(rest_[b])) ++b;
    rest_.remove_prefix(b);
    return rest_.empty();
  }

  static bool parse_double(std::string_view t, double* v) {
    const char* b = t.data();
    const char* e = t.data() + t.size();
    if (b != e && *b == '+') ++b;
    const auto r = std::from_chars(b, e, *v);
    return r.ec == std::errc() && r.ptr == e && b != e;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  std::string_view rest_;
};

}  // namespace umbra::io::detail
