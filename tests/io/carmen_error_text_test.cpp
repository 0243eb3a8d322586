// A corrupted log line must give a one-line, printable reason: bytes of the bad field
// that are not printable ASCII are written as \xNN (found by the fault-injection suite,
// tests/faults: garbage bytes in a scan reached stderr as raw control characters).
#include <gtest/gtest.h>

#include <string>

#include "io/carmen_reader.hpp"
#include "io/error.hpp"
#include "io/io_test_util.hpp"

namespace umbra::io {
namespace {

std::string parse_error(const std::string& log_text) {
  const std::string path = test::write_text(test::test_dir() + "bad.log", log_text);
  try {
    CarmenReader reader(path);
    CarmenMessage m;
    while (reader.next(&m)) {
    }
  } catch (const ParseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ParseError";
  return "";
}

TEST(CarmenErrorText, UnprintableBytesAreEscaped) {
  const std::string garbage = std::string("1.5\x1b[2J\x01\x7f", 9) + std::string(1, '\0') + "\xe9\xff";
  const std::string e = parse_error("ODOM 0 0 0 0 0 0 1.0 nohost 1.0\nODOM " + garbage + " 0 0 0 0 0 2.0 nohost 2.0\n");
  EXPECT_NE(e.find(":2: ODOM field 'x'"), std::string::npos) << e;
  EXPECT_NE(e.find("'1.5\\x1b[2J\\x01\\x7f\\x00\\xe9\\xff'"), std::string::npos) << e;
  for (const char c : e) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "byte " << static_cast<int>(c) << " in " << e;
}

TEST(CarmenErrorText, PrintableTokensAreQuotedAsTheyAre) {
  const std::string e = parse_error("ODOM 0 abc 0 0 0 0 1.0 nohost 1.0\n");
  EXPECT_NE(e.find(":1: ODOM field 'y': expected a number, got 'abc'"), std::string::npos) << e;
}

}  // namespace
}  // namespace umbra::io
