// write_map is atomic: a failed or killed write never leaves half a map and never
// damages the map already at the path, and a failed write leaves no temporary file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "io/error.hpp"
#include "io/map_file.hpp"
#include "mapio/map_test_util.hpp"

namespace umbra {
namespace {

using namespace mapio::test;
namespace fs = std::filesystem;

std::vector<std::string> temporaries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().string());
  return out;
}

Map tagged(std::size_t frames, std::size_t points, const std::string& which, unsigned seed) {
  Map m = make_map(frames, points, seed);
  m.provenance.emplace_back("which", which);
  return m;
}

std::string which(const Map& m) {
  for (const auto& [k, v] : m.provenance)
    if (k == "which") return v;
  return "";
}

TEST(MapAtomicWrite, ReplacesAnExistingMap) {
  const std::string dir = test_dir();
  io::write_map(dir + "m.umap", tagged(3, 4, "A", 1));
  io::write_map(dir + "m.umap", tagged(5, 6, "B", 2));
  const Map m = io::read_map(dir + "m.umap");
  EXPECT_EQ(which(m), "B");
  EXPECT_EQ(m.frames.size(), 5u);
  EXPECT_TRUE(temporaries(dir).empty());
}

TEST(MapAtomicWrite, FailedRenameLeavesNoTemporaryFile) {
  const std::string dir = test_dir();
  const std::string target = dir + "taken";
  fs::create_directories(target);
  write_file(target + "/keep", {1, 2, 3});
  try {
    io::write_map(target, tagged(3, 4, "A", 1));
    ADD_FAILURE() << "wrote over a directory";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot replace"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(read_file(target + "/keep"), (Bytes{1, 2, 3}));
  EXPECT_TRUE(temporaries(dir).empty());
}

TEST(MapAtomicWrite, MissingDirectoryIsAFileError) {
  const std::string path = test_dir() + "no/such/dir/m.umap";
  try {
    io::write_map(path, tagged(1, 1, "A", 1));
    ADD_FAILURE() << "written";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

/// The file size limit makes write() fail part way through, as a full disk would.
TEST(MapAtomicWrite, AFailureMidWriteKeepsThePreviousMap) {
  const std::string dir = test_dir();
  const std::string path = dir + "m.umap";
  io::write_map(path, tagged(3, 4, "A", 1));
  const Bytes before = read_file(path);
  const Map big = tagged(200, 100, "B", 2);
  ASSERT_GT(io::encode_map(big).size(), 300000u);

  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  if (old.rlim_max != RLIM_INFINITY && old.rlim_max < 65536) GTEST_SKIP() << "file size hard limit too low";
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ASSERT_EQ(::sigaction(SIGXFSZ, &ignore, &previous), 0);
  rlimit small = old;
  small.rlim_cur = 65536;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  try {
    io::write_map(path, big);
  } catch (const FileError& e) {
    error = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::sigaction(SIGXFSZ, &previous, nullptr);

  EXPECT_NE(error.find("cannot write"), std::string::npos) << "'" << error << "'";
  EXPECT_EQ(read_file(path), before);
  EXPECT_EQ(which(io::read_map(path)), "A");
  EXPECT_TRUE(temporaries(dir).empty());
}

/// A writer killed at random moments: the path always holds one complete map.
TEST(MapAtomicWrite, KilledWritersNeverLeaveAHalfMap) {
  const std::string dir = test_dir();
  const std::string path = dir + "m.umap";
  const Map a = tagged(300, 300, "A", 1);
  const Map b = tagged(300, 300, "B", 2);
  io::write_map(path, a);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> delay_us(1000, 100000);
  constexpr int kTrials = 40;
  int seen_a = 0, seen_b = 0, killed_mid_write = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        for (unsigned i = 0;; ++i) io::write_map(path, i % 2 ? a : b);
      } catch (...) {
      }
      ::_exit(1);
    }
    ::usleep(static_cast<useconds_t>(delay_us(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer stopped on its own";
    const Map m = io::read_map(path);  // throws if half a map were there
    const std::string w = which(m);
    ASSERT_TRUE(w == "A" || w == "B") << w;
    const Map& expected = w == "A" ? a : b;
    ASSERT_EQ(m.frames.size(), expected.frames.size());
    EXPECT_TRUE(same_bits(m.frames.back().pose.x, expected.frames.back().pose.x));
    (w == "A" ? seen_a : seen_b)++;
    const std::vector<std::string> left = temporaries(dir);  // a kill mid-write leaves one behind
    killed_mid_write += left.empty() ? 0 : 1;
    for (const std::string& t : left) fs::remove(t);
  }
  EXPECT_EQ(seen_a + seen_b, kTrials);
  // Only worth something if kills really landed inside writes (about 1 in 5 do here).
  EXPECT_GE(killed_mid_write, 1) << "no kill landed between creating and renaming the temporary file";
  std::cout << "[          ] kills mid-write: " << killed_mid_write << " of " << kTrials << ", A " << seen_a << ", B "
            << seen_b
            << "\n";
}

}  // namespace
}  // namespace umbra
