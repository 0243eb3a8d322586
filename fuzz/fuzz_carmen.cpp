// libFuzzer target: the input as a CARMEN log (plain, or gzip when it starts with the
// gzip magic: zlib detects it) read message by message by io::CarmenReader, once
// strict and once lenient with every check relaxed. The documented failures are
// InputError subclasses (ParseError for a malformed line, FileError for a truncated or
// corrupted gzip stream); anything else escaping, a crash, a leak, UB or a hang is a bug.
//
// The reader takes a path, so the bytes go into a memfd read through /proc/self/fd/N:
// no file system traffic, no change to io/.
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/carmen_reader.hpp"
#include "io/error.hpp"

namespace {

[[noreturn]] void fail(const char* why) {
  std::fprintf(stderr, "fuzz_carmen: %s\n", why);
  std::abort();
}

/// The input as a file: one memfd, rewritten for every input.
const std::string& input_path(const std::uint8_t* data, std::size_t size) {
  static const int fd = memfd_create("fuzz_carmen", MFD_CLOEXEC);
  static const std::string path = "/proc/self/fd/" + std::to_string(fd);
  if (fd < 0 || ftruncate(fd, 0) != 0) fail("cannot reset the memfd");
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = pwrite(fd, data + done, size - done, static_cast<off_t>(done));
    if (n <= 0) fail("cannot write the memfd");
    done += static_cast<std::size_t>(n);
  }
  return path;
}

/// Touches what the reader returned, so that a bad pointer or size shows up here.
double consume(const umbra::io::CarmenMessage& m) {
  double sum = 0.0;
  if (const auto* s = std::get_if<umbra::LaserScan>(&m)) {
    for (const float r : s->ranges_m) sum += std::isfinite(r) ? static_cast<double>(r) : 0.0;
    for (const float r : s->remissions) sum += std::isfinite(r) ? static_cast<double>(r) : 0.0;
    if (!s->remissions.empty() && s->remissions.size() != s->ranges_m.size())
      fail("a scan with remissions of another count than its ranges");
    if (!(s->max_range_m > 0.0)) fail("a scan whose maximum range is not positive");
  } else if (const auto* p = std::get_if<umbra::io::CarmenParam>(&m)) {
    sum += static_cast<double>(p->name.size() + p->value.size());
  }
  return sum;
}

void read_all(const std::string& path, const umbra::io::CarmenReadOptions& options) {
  try {
    umbra::io::CarmenReader reader(path, options);
    umbra::io::CarmenMessage message;
    double sum = 0.0;
    while (reader.next(&message)) sum += consume(message);
    (void)reader.mounting();
    if (reader.stats().warnings.size() > options.max_warnings) fail("more warnings kept than max_warnings");
    if (std::isnan(sum)) fail("a non-finite value passed the reader's checks");
  } catch (const umbra::InputError&) {
    // documented: ParseError / FileError naming the file and line
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = input_path(data, size);
  read_all(path, {});
  umbra::io::CarmenReadOptions relaxed;
  relaxed.lenient = true;
  relaxed.drop_non_increasing_timestamps = false;
  relaxed.max_warnings = 3;
  relaxed.max_range_limit_m = HUGE_VAL;
  read_all(path, relaxed);
  return 0;
}
