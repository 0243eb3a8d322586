// mapper streams a log file into the map builder (issue 11, item 4): the map is the one
// it builds from the same log read into memory first (standard input is read that way),
// the summary says how many frames that are no map frame freed their scans or kept them
// for the self-check, and it reports its progress (share of the log read, frames, memory) unless
// --quiet. The synthetic city block driven twice round: the second lap revisits.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "io/map_file.hpp"
#include "mapper/block_drive_log.hpp"
#include "support/synthetic_world.hpp"
#include "support/tool_run.hpp"

namespace umbra {
namespace {

namespace fs = std::filesystem;
const std::string kBin = UMBRA_BIN_DIR;

/// The line of `text` that contains `part` (empty when none). No std::regex: it trips
/// GCC 12's -Wmaybe-uninitialized under the sanitizers.
std::string line_with(const std::string& text, const std::string& part) {
  const std::size_t at = text.find(part);
  if (at == std::string::npos) return {};
  const std::size_t begin = text.rfind('\n', at), end = text.find('\n', at);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end == std::string::npos ? std::string::npos
                                                                                            : end - (begin == std::string::npos ? 0 : begin + 1));
}

using testing::slurp;

/// Twice round the block, 1 m per scan, odometry 2 % long, RTK fixes over the first and
/// last 12 m.
void write_log(const fs::path& path) {
  testing::BlockDriveLog spec;
  spec.comment = "synthetic city block, two laps";
  testing::write_block_drive_log(path, spec);
}

class StreamedMapper : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("umbra_stream_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write_log(dir_ / "laps.log");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static int run(const std::string& cmd, std::string* err) {
    return testing::run_keeping_stderr(cmd, dir_ / "stderr.txt", err);
  }
  static std::string p(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
};
fs::path StreamedMapper::dir_;

TEST_F(StreamedMapper, MakesTheMapOfTheLogInMemoryAndSaysWhatItFreed) {
  std::string streamed_err, memory_err;
  ASSERT_EQ(run(kBin + "/mapper --no-picture --log " + p("laps.log") + " --out " + p("s.map") + " --poses " +
                    p("s.csv"),
                &streamed_err),
            0)
      << streamed_err;
  ASSERT_EQ(run("cat " + p("laps.log") + " | " + kBin + "/mapper --no-picture --quiet --log - --out " + p("m.map") +
                    " --poses " + p("m.csv"),
                &memory_err),
            0)
      << memory_err;
  EXPECT_EQ(slurp(p("s.csv")), slurp(p("m.csv")));  // the same frames, poses and sigmas, digit for digit
  const Map s = io::read_map(p("s.map")), m = io::read_map(p("m.map"));
  ASSERT_EQ(s.frames.size(), m.frames.size());
  for (std::size_t k = 0; k < s.frames.size(); ++k) {
    EXPECT_EQ(s.frames[k].timestamp_s, m.frames[k].timestamp_s);
    EXPECT_LT(translation_distance(s.frames[k].pose, m.frames[k].pose), 1e-9);
    EXPECT_EQ(s.frames[k].scan.points, m.frames[k].scan.points);
  }
  // The first pass, the progress (not --quiet), and the frames freed.
  EXPECT_NE(streamed_err.find("GPS fixes accepted in"), std::string::npos) << streamed_err;
  const std::string progress = line_with(streamed_err, "laps.log: 100% read, ");
  ASSERT_FALSE(progress.empty()) << streamed_err;
  int frames = 0, scans = 0;
  ASSERT_EQ(std::sscanf(progress.c_str() + progress.find("100% read, "), "100%% read, %d frames from %d scans", &frames,
                        &scans), 2)
      << streamed_err;
  EXPECT_GT(frames, 0);
  EXPECT_GE(scans, frames);
  for (const char* part : {" after ", " s (CPU ", " s), memory ", " MB"})
    EXPECT_NE(progress.find(part), std::string::npos) << part << " in " << progress;
  // Fewer revisits than the self-check keeps (StreamLayout::max_revisit_scans): none freed,
  // the second lap's frames kept for the self-check (mapping/streamed_build_test.cpp frees).
  const std::string memory = line_with(streamed_err, "frames that are no map frame freed");
  ASSERT_FALSE(memory.empty()) << streamed_err;
  int freed = -1, kept = -1;
  ASSERT_EQ(std::sscanf(memory.c_str(), " memory %d frames that are no map frame freed", &freed), 1) << memory;
  const std::size_t comma = memory.rfind(", ", memory.find(" kept theirs"));
  ASSERT_NE(comma, std::string::npos) << memory;
  ASSERT_EQ(std::sscanf(memory.c_str() + comma, ", %d kept theirs", &kept), 1) << memory;
  EXPECT_EQ(freed, 0);
  EXPECT_GT(kept, 50);  // most of the second lap
  EXPECT_EQ(memory_err.find("% read"), std::string::npos);  // --quiet, and standard input has no share
}

}  // namespace
}  // namespace umbra
