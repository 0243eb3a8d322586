// The shared option parsers (app/options.hpp): a non-negative 64-bit integer (seeds), and
// the reason naming the option when the text is not one.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "app/options.hpp"

namespace umbra::app {
namespace {

TEST(OptionParse, UnsignedTakesTheWhole64BitRange) {
  EXPECT_EQ(parse_unsigned("seed", "0"), 0u);
  EXPECT_EQ(parse_unsigned("seed", "7"), 7u);
  EXPECT_EQ(parse_unsigned("seed", "18446744073709551615"), UINT64_MAX);
}

TEST(OptionParse, UnsignedRejectsSignsGarbageAndOverflowNamingTheOption) {
  for (const std::string bad : {"-1", "", "1.5", "12x", "18446744073709551616", " 3"}) {
    try {
      parse_unsigned("seed", bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()), "option --seed: expected a non-negative integer, got '" + bad + "'");
    }
  }
}

TEST(OptionParse, NumberListOfAnyLengthAndOfAGivenOne) {
  EXPECT_TRUE(parse_number_list("gaps", "").empty());
  const std::vector<double> v = parse_number_list("gaps", "1,2.5,34");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[1], 2.5);
  EXPECT_THROW(parse_number_list("gaps", "1,,2"), UsageError);
  EXPECT_THROW(parse_number_list("gaps", "1,x"), UsageError);
  EXPECT_EQ(parse_number_list("xy", "3,4", 2).size(), 2u);
  EXPECT_THROW(parse_number_list("xy", "3,4,5", 2), UsageError);
}

// --print-config prints and exits, so a missing required option is no error with it; it
// still is without it.
TEST(OptionParse, PrintConfigNeedsNoRequiredOption) {
  std::string log;
  std::vector<std::string> files, sets;
  bool print_config = false;
  const auto options = [&] {
    Options o("tool", "--log LOG", "test");
    o.value("log", "LOG", "a log", &log, true);
    o.config_options(&files, &sets, &print_config);
    return o;
  };
  char program[] = "tool", print[] = "--print-config";
  char* with[] = {program, print};
  Options a = options();
  EXPECT_TRUE(a.parse(2, with));
  EXPECT_TRUE(print_config);
  char* without[] = {program};
  Options b = options();
  EXPECT_THROW(b.parse(1, without), UsageError);
}

}  // namespace
}  // namespace umbra::app
