// Damaged maps and a mapper killed while writing. Documented behaviour (localizer
// --help, io/map_file.hpp): a map that is missing, truncated, corrupted or of another
// version is refused with exit 2 and one line naming the file (and the section, frame
// and byte), before any work: the log is not read, no output is written. Map writing is
// atomic: a kill mid-write never damages the map already at the path.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include "faults/runs.hpp"
#include "io/map_file.hpp"

namespace umbra::faults {
namespace {

struct BadMap {
  std::string name;
  std::string bytes;
};

std::vector<BadMap> bad_maps(const std::string& good, const std::string& not_a_map) {
  std::string flipped = good;
  flipped[flipped.size() / 3] = static_cast<char>(flipped[flipped.size() / 3] ^ 0x40);
  std::string version = good;
  version.replace(0, 11, "UMBRA-MAP 9");
  return {{"empty", ""},
          {"magic-only", good.substr(0, 5)},
          {"half", good.substr(0, good.size() / 2)},
          {"no-end-section", good.substr(0, good.size() - 10)},
          {"flipped-byte", flipped},
          {"other-version", version},
          {"a-log-not-a-map", not_a_map}};
}

// The localizer reads the log from a pipe that stays open and empty: a localizer that
// touched the log before checking the map would block there and time out.
TEST(BadMap, LocalizerRefusesBeforeAnyWork) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  const std::string good = read_text(s.map);
  ASSERT_EQ(good.rfind("UMBRA-MAP 1\n", 0), 0u);
  for (const BadMap& m : bad_maps(good, read_text(s.loc_log))) {
    SCOPED_TRACE(m.name);
    const std::string path = dir + m.name + ".umap";
    const std::string poses = dir + m.name + "-poses.csv";
    write_text(path, m.bytes);
    int fds[2];
    ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
    RunResult r;
    {
      Child child({bin("localizer"), "--map", path, "--log", "-", "--config", sensor_config(), "--poses", poses,
                   "--nmea", dir + m.name + ".nmea"},
                  "/dev/null", dir + m.name + ".err", fds[0]);
      ::close(fds[0]);
      r = child.wait(60.0);
    }
    ::close(fds[1]);
    expect_clear_error(r, "localizer", path);
    EXPECT_FALSE(fs::exists(poses)) << "output written for a bad map";
    EXPECT_FALSE(fs::exists(dir + m.name + ".nmea")) << "output written for a bad map";
    report("bad map " + m.name + " (localizer)", r.err.substr(0, r.err.size() - 1));
    const RunResult v = run({bin("umbra-map"), "validate", path});
    EXPECT_EQ(v.exit_code, 2) << v.describe() << "\n" << v.err;
  }
}

std::vector<std::string> temporaries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().string());
  return out;
}

// The mapper rewrites an existing map (same log under another name, so the new map's
// provenance differs) and is killed with SIGKILL at spread-out moments of its run, and
// once as soon as its temporary file appears (mid-write). After every kill the map at the
// path must be whole: byte-identical to the old one, or, when the kill landed after the
// rename (while the mapper was syncing the directory or exiting), byte-identical to the
// new one an uninterrupted run writes (the mapper is deterministic). Never anything else.
// Finally an uninterrupted run must replace the old map, which shows the test would see a
// changed file.
TEST(MapperKilledMidWrite, PreviousMapStaysIntactAndLoads) {
  const StreetBaseline& s = street();
  ASSERT_FALSE(HasFailure());
  const std::string dir = test_dir();
  const std::string target = dir + "street.map";
  fs::copy_file(s.map, target);
  fs::copy_file(s.map_log, dir + "again.log.gz");
  const std::string before = read_text(target);
  const std::size_t frames_before = io::read_map(target).frames.size();
  const std::vector<std::string> argv = {bin("mapper"), "--log", dir + "again.log.gz", "--config", sensor_config(),
                                         "--out", target, "--no-picture", "--quiet"};
  // The clean run's time now, not the suite's cached baseline: the machine's load changes
  // it, and kills timed by a slower run's clock land after a faster run has finished.
  const RunResult clean = run(argv);
  expect_success(clean);
  const std::string after = read_text(target);
  ASSERT_FALSE(after == before) << "the clean run did not replace the map";
  fs::copy_file(s.map, target, fs::copy_options::overwrite_existing);
  ASSERT_EQ(read_text(target), before);
  // Fractions of the clean run's time; < 0: kill when the temporary map file appears.
  const std::vector<double> moments = {0.1, 0.3, 0.5, 0.7, 0.85, 0.95, 1.0, -1.0, -1.0};
  int killed = 0, mid_write = 0, finished = 0, after_rename = 0;
  for (const double f : moments) {
    Child child(argv, dir + "out.txt", dir + "err.txt");
    if (f >= 0) {
      while (child.running() && child.elapsed() < f * clean.seconds)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    } else {
      while (child.running() && temporaries(dir).empty() && child.elapsed() < kRunTimeout_s)
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    child.kill(SIGKILL);
    const RunResult r = child.wait();
    const std::vector<std::string> left = temporaries(dir);
    if (r.signal == SIGKILL) {
      ++killed;
      mid_write += !left.empty();
      const std::string now = read_text(target);
      const bool replaced = now == after;
      after_rename += replaced;
      EXPECT_TRUE(now == before || replaced)
          << "after a kill at " << r.seconds << " s the map is neither the previous one nor the new one";
      Map map;
      EXPECT_NO_THROW(map = io::read_map(target)) << "after a kill at " << r.seconds << " s";
      EXPECT_EQ(map.frames.size(), frames_before);
      if (replaced) fs::copy_file(s.map, target, fs::copy_options::overwrite_existing);
    } else {  // it finished first: the map must be the complete new one
      ++finished;
      expect_success(r);
      EXPECT_NO_THROW(io::read_map(target));
      fs::copy_file(s.map, target, fs::copy_options::overwrite_existing);
    }
    for (const auto& t : left) fs::remove(t);  // the dead writer's; nothing else removes them
  }
  report("mapper killed mid-write", std::to_string(killed) + " kills (" + std::to_string(mid_write) +
                                        " while the temporary map was being written, " + std::to_string(after_rename) +
                                        " after the new map had replaced the old), " + std::to_string(finished) +
                                        " runs finished before the kill; the map whole after every kill");
  EXPECT_GE(killed, 6);
  EXPECT_GE(killed - after_rename, 3) << "too few kills landed before the rename to test the previous map";
  EXPECT_GE(mid_write, 1) << "no kill landed while the map was being written";
  const RunResult r = run(argv);
  expect_success(r);
  EXPECT_TRUE(read_text(target) == after) << "an uninterrupted run did not write the clean run's map";
  EXPECT_EQ(io::read_map(target).frames.size(), frames_before);
  EXPECT_TRUE(temporaries(dir).empty());
}

}  // namespace
}  // namespace umbra::faults
