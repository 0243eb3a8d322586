#pragma once
// Number formatting for the text writers (std::to_chars: locale independent, no
// iostreams). Private to io/.
#include <charconv>
#include <string>

namespace umbra::io::detail {

/// Fixed-point with `decimals` digits after the point ("nan", "inf" as such).
inline void append_fixed(std::string* out, double v, int decimals) {
  char buf[400];  // enough for any double in fixed notation
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, decimals);
  out->append(buf, r.ptr);
}

/// The shortest text that reads back as exactly `v`.
inline void append_exact(std::string* out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out->append(buf, r.ptr);
}

inline void append_int(std::string* out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out->append(buf, r.ptr);
}

}  // namespace umbra::io::detail
