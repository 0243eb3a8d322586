// libFuzzer target: the input as a YAML configuration loaded by config::ParamSet into
// the real mapper configuration (mapper::bind). The documented failure is ConfigError
// naming the origin, line and key; any other exception escaping (it would make the
// program report an internal error, exit 1, instead of bad input, exit 2), a crash, a
// leak, UB or a hang is a bug.
//
// Property: what loads also round-trips. The registry's YAML (--print-config) after a
// successful load must load into a fresh registry and write the same YAML again.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "config/param_set.hpp"
#include "io/error.hpp"
#include "mapper/mapper_config.hpp"

namespace {
[[noreturn]] void fail(const char* why, const std::string& detail) {
  std::fprintf(stderr, "fuzz_config: %s\n%s\n", why, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  umbra::mapper::MapperConfig config;
  umbra::config::ParamSet params = umbra::mapper::bind(config);
  try {
    params.load_string(yaml, "fuzz.yaml");
  } catch (const umbra::ConfigError&) {
    return 0;
  }
  const std::string written = params.to_yaml("round trip");
  umbra::mapper::MapperConfig again;
  umbra::config::ParamSet reread = umbra::mapper::bind(again);
  try {
    reread.load_string(written, "round-trip.yaml");
  } catch (const umbra::ConfigError& e) {
    fail("an accepted configuration does not load back from its own YAML", e.what());
  }
  if (reread.to_yaml("round trip") != written) fail("the configuration changed in a YAML round trip", written);
  return 0;
}
