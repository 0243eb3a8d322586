#include <gtest/gtest.h>

#include <fstream>

#include "config/param_set.hpp"
#include "io/error.hpp"

namespace umbra::config {
namespace {

struct Demo {
  double max_range_m = 80.0;
  int max_iterations = 30;
  bool enabled = true;
  std::string mode = "point_to_line";
  std::vector<double> sigma = {0.1, 0.2};
};

ParamSet bind(Demo& d) {
  ParamSet p;
  p.add("laser.max_range_m", &d.max_range_m, {0.1, 500.0}, "m", "maximum range");
  p.add("icp.max_iterations", &d.max_iterations, {1, 200}, "count", "iteration cap");
  p.add("icp.enabled", &d.enabled, "run ICP");
  p.add("icp.mode", &d.mode, {"point_to_point", "point_to_line"}, "error metric");
  p.add("icp.sigma", &d.sigma, 2, {0.0, 10.0}, "m", "two sigmas");
  return p;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParamSet, LoadsNestedYamlAndOverrides) {
  Demo d;
  ParamSet p = bind(d);
  p.load_string("laser:\n  max_range_m: 30\nicp:\n  max_iterations: 12\n  mode: point_to_point\n  sigma: [1, 2.5]\n",
                "test.yaml");
  p.set_assignment("icp.enabled=false");
  EXPECT_DOUBLE_EQ(d.max_range_m, 30.0);
  EXPECT_EQ(d.max_iterations, 12);
  EXPECT_FALSE(d.enabled);
  EXPECT_EQ(d.mode, "point_to_point");
  ASSERT_EQ(d.sigma.size(), 2u);
  EXPECT_DOUBLE_EQ(d.sigma[1], 2.5);
}

TEST(ParamSet, RejectsUnknownKeyNamingKeyFileAndLine) {
  Demo d;
  ParamSet p = bind(d);
  const std::string msg = error_of([&] { p.load_string("icp:\n  max_iteration: 3\n", "cfg.yaml"); });
  EXPECT_NE(msg.find("cfg.yaml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("icp.max_iteration"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean icp.max_iterations"), std::string::npos) << msg;
}

TEST(ParamSet, RejectsOutOfRangeAndMalformedValues) {
  Demo d;
  ParamSet p = bind(d);
  std::string msg = error_of([&] { p.load_string("laser:\n  max_range_m: -1\n", "a.yaml"); });
  EXPECT_NE(msg.find("laser.max_range_m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  EXPECT_DOUBLE_EQ(d.max_range_m, 80.0);  // unchanged on error
  msg = error_of([&] { p.set_assignment("icp.max_iterations=2.5"); });
  EXPECT_NE(msg.find("expected an integer"), std::string::npos) << msg;
  msg = error_of([&] { p.set_assignment("icp.mode=bogus"); });
  EXPECT_NE(msg.find("not one of"), std::string::npos) << msg;
  msg = error_of([&] { p.set_assignment("icp.sigma=[1]"); });
  EXPECT_NE(msg.find("expected 2 numbers"), std::string::npos) << msg;
  msg = error_of([&] { p.set_assignment("nonsense"); });
  EXPECT_NE(msg.find("key=value"), std::string::npos) << msg;
  msg = error_of([&] { p.load_string("laser: [unclosed\n", "b.yaml"); });
  EXPECT_NE(msg.find("not valid YAML"), std::string::npos) << msg;
  msg = error_of([&] { p.set_assignment("laser.max_range_m=nan"); });
  EXPECT_NE(msg.find("expected a number"), std::string::npos) << msg;
}

TEST(ParamSet, WrittenYamlLoadsBackToTheSameValues) {
  Demo d;
  d.max_range_m = 12.25;
  d.sigma = {0.5, 0.125};
  ParamSet p = bind(d);
  const std::string yaml = p.to_yaml("demo");
  Demo e;
  ParamSet q = bind(e);
  q.load_string(yaml, "roundtrip");
  EXPECT_DOUBLE_EQ(e.max_range_m, 12.25);
  EXPECT_DOUBLE_EQ(e.sigma[1], 0.125);
  EXPECT_NE(yaml.find("[m]"), std::string::npos);
}

TEST(ParamSet, MissingFileIsAFileError) {
  Demo d;
  ParamSet p = bind(d);
  EXPECT_THROW(p.load_file("/nonexistent/umbra.yaml"), FileError);
}

}  // namespace
}  // namespace umbra::config
