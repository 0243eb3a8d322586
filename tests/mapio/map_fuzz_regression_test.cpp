// Inputs fuzz_map found (fuzz/corpus/map/regression-*.umap): each must be a
// MapFormatError, and the decoder must not touch memory it does not own on the way
// (the sanitizer build, tools/scripts/sanitize-tests.sh, checks the latter).
#include <gtest/gtest.h>

#include <string>

#include "io/error.hpp"
#include "io/map_file.hpp"
#include "mapio/map_test_util.hpp"

namespace umbra {
namespace {

using namespace mapio::test;

// Was: a section claiming 0 payload bytes made the decoder memcpy into the null data()
// of an empty buffer (UBSan: null pointer passed as argument 1 of memcpy).
TEST(MapFuzzRegression, SectionWithAnEmptyPayloadIsRejected) {
  Bytes b = io::encode_map(make_map(2, 3));
  const std::size_t head = 12;  // "UMBRA-MAP 1\n", then HEAD's section header
  ASSERT_EQ(u32_at(b, head), tag("HEAD"));
  set_u64(b, head + 8, 0);
  try {
    io::decode_map(b, "t.umap");
    FAIL() << "accepted";
  } catch (const MapFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("HEAD"), std::string::npos) << e.what();
  }
  set_u32(b, head + 16, crc(b, head, head + 16));  // the same with a valid checksum reaches the size check
  try {
    io::decode_map(b, "t.umap");
    FAIL() << "accepted";
  } catch (const MapFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("needs at least 72"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace umbra
