#pragma once
// A map file's bytes read independently of io/ (maps/README.md), for the map tests and
// the map fuzzer: little-endian fields, CRC-32, section tags, and reseal(), which
// recomputes the checksums after bytes were changed on purpose. io/ is not used, so a
// mistake in the decoder cannot hide behind the same mistake here.
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace umbra::map_bytes {

using Bytes = std::vector<std::uint8_t>;

inline std::uint32_t u32_at(const Bytes& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}
inline std::uint64_t u64_at(const Bytes& b, std::size_t at) {
  return static_cast<std::uint64_t>(u32_at(b, at)) | static_cast<std::uint64_t>(u32_at(b, at + 4)) << 32;
}
inline void set_u32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (std::size_t k = 0; k < 4; ++k) b[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
}
inline void set_u64(Bytes& b, std::size_t at, std::uint64_t v) {
  for (std::size_t k = 0; k < 8; ++k) b[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
}
/// zlib's CRC-32 of [from, to).
inline std::uint32_t crc(const Bytes& b, std::size_t from, std::size_t to) {
  return static_cast<std::uint32_t>(::crc32(0, b.data() + from, static_cast<uInt>(to - from)));
}
/// A section tag ("HEAD", "END ", ...) as the u32 the file stores.
inline std::uint32_t tag(const char* s) {
  std::uint32_t t = 0;
  for (std::size_t k = 0; k < 4; ++k) t |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[k])) << (8 * k);
  return t;
}

/// Frame records of the FRMS payload [from, to): each u32 body length, body, u32 CRC of both.
inline void reseal_frames(Bytes& b, std::size_t from, std::size_t to) {
  for (std::size_t at = from; to - at >= 8;) {
    const std::uint64_t body = u32_at(b, at);
    if (body > to - at - 8) return;
    const std::size_t crc_at = at + 4 + static_cast<std::size_t>(body);
    set_u32(b, crc_at, crc(b, at, crc_at));
    at = crc_at + 4;
  }
}

/// Rewrites every frame, section and whole-file checksum (and END's byte count) that the
/// layout lets it find, walking leniently: sections and frame records by their lengths,
/// stopping wherever a length runs past the end. Leaves the bytes alone where there is
/// no magic line.
inline void reseal(Bytes& b) {
  const void* nl = b.empty() ? nullptr : std::memchr(b.data(), '\n', b.size() < 32 ? b.size() : 32);
  if (!nl) return;
  std::size_t at = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nl) - b.data()) + 1;
  while (b.size() - at >= 20) {  // header 16 + CRC 4
    const std::uint32_t t = u32_at(b, at);
    const std::uint64_t length = u64_at(b, at + 8);
    if (length > b.size() - at - 20) return;
    const std::size_t payload = at + 16;
    const std::size_t crc_at = payload + static_cast<std::size_t>(length);
    if (t == tag("FRMS")) reseal_frames(b, payload, crc_at);
    if (t == tag("END ") && length >= 12) {
      set_u64(b, payload, at);
      set_u32(b, payload + 8, crc(b, 0, at));
    }
    set_u32(b, crc_at, crc(b, at, crc_at));
    at = crc_at + 4;
  }
}

}  // namespace umbra::map_bytes
