// libFuzzer target: the input as a map file decoded by io::decode_map, as it is and
// with its checksums recomputed (tests/support/map_bytes.hpp), so that mutations of the contents
// reach the plausibility checks. The documented failure is MapFormatError naming the
// section, frame and field; any other exception escaping, a crash, a leak, an
// allocation out of proportion to the input, UB or a hang is a bug.
//
// Property: what decodes re-encodes. A map the reader accepts must be one the writer
// accepts (encode_map throws std::invalid_argument for maps the reader would reject),
// and decoding that encoding gives the same frames and points.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/error.hpp"
#include "io/map_file.hpp"
#include "support/map_bytes.hpp"

namespace {

[[noreturn]] void fail(const char* why, const std::string& detail) {
  std::fprintf(stderr, "fuzz_map: %s: %s\n", why, detail.c_str());
  std::abort();
}

std::size_t point_count(const umbra::Map& m) {
  std::size_t n = 0;
  for (const auto& f : m.frames) n += f.scan.size();
  return n;
}

void decode(const std::vector<std::uint8_t>& bytes) {
  umbra::Map map;
  try {
    map = umbra::io::decode_map(bytes, "fuzz.umap");
  } catch (const umbra::MapFormatError&) {
    return;  // documented
  }
  std::vector<std::uint8_t> again;
  try {
    again = umbra::io::encode_map(map);
  } catch (const std::invalid_argument& e) {
    fail("the reader accepted a map the writer rejects", e.what());
  }
  umbra::Map reread;
  try {
    reread = umbra::io::decode_map(again, "re-encoded.umap");
  } catch (const umbra::MapFormatError& e) {
    fail("a re-encoded accepted map does not decode", e.what());
  }
  if (reread.frames.size() != map.frames.size() || point_count(reread) != point_count(map) ||
      reread.provenance != map.provenance)
    fail("a decode / encode / decode round trip changed the map", "");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  decode(bytes);
  umbra::map_bytes::reseal(bytes);
  decode(bytes);
  return 0;
}
