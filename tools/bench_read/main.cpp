// bench_read_log LOG [--repeats N] [--lenient]: reads a whole CARMEN log with the
// streaming CarmenReader N times (messages discarded after counting) and prints the
// message counts, the median wall time and the process's peak resident memory.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "app/run_main.hpp"
#include "io/carmen_reader.hpp"

namespace {

using umbra::io::CarmenMessage;
using umbra::io::CarmenReader;
using umbra::io::CarmenReadOptions;
using umbra::io::CarmenReadStats;

struct Run {
  double seconds = 0.0;
  CarmenReadStats stats;
  std::uint64_t beams = 0;
};

Run read_once(const std::string& path, const CarmenReadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CarmenReader reader(path, options);
  CarmenMessage message;
  Run run;
  while (reader.next(&message))
    if (const auto* scan = std::get_if<umbra::LaserScan>(&message)) run.beams += scan->size();
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.stats = reader.stats();
  return run;
}

double peak_rss_mib() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
}

int bench(int argc, char** argv) {
  umbra::app::Options options("bench_read_log", "LOG [--repeats N] [--lenient]",
                              "Reads a CARMEN log (plain, gzip or - for stdin) with the streaming reader N times and "
                              "prints message counts, the median wall time and the peak resident memory.");
  std::string log, repeats_text = "5";
  bool lenient = false;
  options.positional("LOG", "CARMEN 0.7 log, plain or gzip; - reads standard input (then --repeats must be 1)", &log);
  options.value("repeats", "N", "number of complete reads (default 5); the median is reported", &repeats_text);
  options.flag("lenient", "skip and count malformed lines instead of stopping at the first", &lenient);
  if (!options.parse(argc, argv)) return 0;
  const int repeats = umbra::app::parse_int("repeats", repeats_text);
  if (repeats < 1) throw umbra::app::UsageError("option --repeats: expected at least 1, got " + repeats_text);
  if (log == "-" && repeats != 1) throw umbra::app::UsageError("standard input can be read once: use --repeats 1");

  CarmenReadOptions read_options;
  read_options.lenient = lenient;
  std::vector<Run> runs;
  for (int k = 0; k < repeats; ++k) runs.push_back(read_once(log, read_options));
  std::vector<double> times;
  for (const Run& r : runs) times.push_back(r.seconds);
  std::sort(times.begin(), times.end());
  const double median =
      times.size() % 2 ? times[times.size() / 2] : 0.5 * (times[times.size() / 2 - 1] + times[times.size() / 2]);
  const CarmenReadStats& s = runs.front().stats;
  std::printf("log: %s\n", log.c_str());
  std::printf("lines: %llu (comments %llu, unknown %llu, malformed %llu)\n", static_cast<unsigned long long>(s.lines),
              static_cast<unsigned long long>(s.comments), static_cast<unsigned long long>(s.unknown),
              static_cast<unsigned long long>(s.malformed));
  std::printf(
      "messages: scans %llu (ROBOTLASER1 %llu, FLASER %llu, %llu beams), odometry %llu, gps %llu, params %llu\n",
      static_cast<unsigned long long>(s.scans()), static_cast<unsigned long long>(s.robotlaser),
      static_cast<unsigned long long>(s.flaser), static_cast<unsigned long long>(runs.front().beams),
      static_cast<unsigned long long>(s.odometry), static_cast<unsigned long long>(s.gps),
      static_cast<unsigned long long>(s.params));
  std::printf("dropped: non-increasing timestamps %llu; invalid ranges %llu\n",
              static_cast<unsigned long long>(s.non_increasing), static_cast<unsigned long long>(s.invalid_ranges));
  std::printf("read time: median %.4f s over %d repeats (min %.4f s, max %.4f s), %.0f scans/s\n", median, repeats,
              times.front(), times.back(), median > 0 ? static_cast<double>(s.scans()) / median : 0.0);
  std::printf("peak RSS: %.1f MiB\n", peak_rss_mib());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return umbra::app::run_main("bench_read_log", [&] { return bench(argc, argv); });
}
