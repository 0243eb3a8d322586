// Inputs fuzz_config found (fuzz/corpus/config/regression-*.yaml): each must be a
// ConfigError naming the origin and line, never another exception, a hang or a crash.
#include <gtest/gtest.h>

#include <string>

#include "config/param_set.hpp"
#include "io/error.hpp"

namespace umbra::config {
namespace {

struct Demo {
  int max_iterations = 30;
  double gate_m = 1.0;
};

ParamSet bind(Demo& d) {
  ParamSet p;
  p.add("icp.max_iterations", &d.max_iterations, {1, 200}, "count", "iteration cap");
  p.add("icp.gate_m", &d.gate_m, {0.0, 10.0}, "m", "gate");
  return p;
}

/// The ConfigError message for `yaml`; a test failure for anything else.
std::string rejection(const std::string& yaml) {
  Demo d;
  ParamSet p = bind(d);
  try {
    p.load_string(yaml, "f.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ConfigError: " << e.what();
    return "<other exception>";
  }
  ADD_FAILURE() << "accepted: " << yaml;
  return "<accepted>";
}

// Was: unbounded recursion through the alias, the dotted key growing until the
// process ran out of memory (fuzz_config, out-of-memory at 2 GB).
TEST(ParamSetFuzzRegression, RecursiveAliasIsRejected) {
  const std::string e = rejection("base: &b\n  icp: *b\n");
  EXPECT_NE(e.find("f.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("recursive alias"), std::string::npos) << e;
}

// Was: YAML::TypedBadConversion escaping load_string (the program would have said
// "internal error", exit 1, instead of naming the bad input, exit 2).
TEST(ParamSetFuzzRegression, KeysThatAreNotNamesAreRejected) {
  for (const std::string yaml : {"icp:\n  [a, b]: 3\n", "? {a: 1}\n: 2\n", "icp:\n  ~: 3\n"}) {
    const std::string e = rejection(yaml);
    EXPECT_NE(e.find("f.yaml:"), std::string::npos) << yaml << " -> " << e;
    EXPECT_NE(e.find("plain name"), std::string::npos) << yaml << " -> " << e;
  }
}

TEST(ParamSetFuzzRegression, OrdinaryNestingStillLoads) {
  Demo d;
  ParamSet p = bind(d);
  p.load_string("icp:\n  max_iterations: 12\n  gate_m: 2.5\n", "f.yaml");
  EXPECT_EQ(d.max_iterations, 12);
  EXPECT_NEAR(d.gate_m, 2.5, 1e-12);
}

}  // namespace
}  // namespace umbra::config
