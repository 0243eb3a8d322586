#pragma once
// Shared by the fault-injection suite (CTest label `faults`): running the real programs
// under a timeout, reading and writing CARMEN logs as lines, scoring with the evaluate
// program, and the clean street drive every case is compared with.
//
// The clean drive (simulate --world config/worlds/street.yaml --seed 1, its map and its
// localization, both scored) is made once per build tree, in BUILD/faults-baseline, and
// reused by every test process while the programs and the world file are unchanged
// (ctest runs each test in its own process; a file lock serialises the first ones).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace umbra::faults {

namespace fs = std::filesystem;
using Lines = std::vector<std::string>;

/// Every program run is bounded by this: a run that takes longer is a hang. The clean
/// runs take about a second (several under the sanitizers).
inline constexpr double kRunTimeout_s = 240.0;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

inline std::string bin(const std::string& program) { return std::string(UMBRA_BIN_DIR) + "/" + program; }
inline std::string source(const std::string& relative) { return std::string(UMBRA_SOURCE_DIR) + "/" + relative; }
inline std::string sensor_config() { return source("config/sensors/simulated-lms291.yaml"); }

// ---------------------------------------------------------------- files

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

/// A CARMEN log (plain or gzip) as lines without their "\n".
inline Lines read_lines(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path);
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  Lines lines;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t nl = std::min(text.find('\n', at), text.size());
    lines.push_back(text.substr(at, nl - at));
    at = nl + 1;
  }
  return lines;
}

inline std::string join_lines(const Lines& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

/// Writes lines as a log: gzip when the path ends in ".gz", else plain.
inline void write_lines(const std::string& path, const Lines& lines) {
  const std::string text = join_lines(lines);
  if (path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0) {
    gzFile f = gzopen(path.c_str(), "wb6");
    if (!f || gzwrite(f, text.data(), static_cast<unsigned>(text.size())) != static_cast<int>(text.size()) ||
        gzclose(f) != Z_OK)
      throw std::runtime_error("cannot write " + path);
  } else {
    write_text(path, text);
  }
}

/// Folders made by test_dir(), removed when the test program exits normally (set
/// UMBRA_KEEP_FAULTS=1 to keep them for a look).
inline std::vector<std::string>& made_dirs() {
  static struct Holder {
    std::vector<std::string> dirs;
    ~Holder() {
      if (std::getenv("UMBRA_KEEP_FAULTS")) return;
      for (const auto& d : dirs) {
        std::error_code ignored;
        fs::remove_all(d, ignored);
      }
    }
  } holder;
  return holder.dirs;
}

/// A fresh folder for the running test, with a trailing '/'.
inline std::string test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "umbra_faults_" + std::to_string(::getpid()) + "_" +
                          info->test_suite_name() + "_" + info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  made_dirs().push_back(dir);
  return dir + "/";
}

// ---------------------------------------------------------------- processes

struct RunResult {
  int exit_code = -1;  ///< -1 when killed by a signal or timed out
  int signal = 0;      ///< the signal that ended it, 0 if it exited
  bool timed_out = false;
  double seconds = 0.0;
  std::string err;  ///< standard error
  bool exited() const { return !timed_out && signal == 0; }
  std::string describe() const {
    if (timed_out) return "timed out after " + std::to_string(seconds) + " s";
    if (signal) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
    return "exit " + std::to_string(exit_code) + " after " + std::to_string(seconds) + " s";
  }
};

/// A program running in the background, its stdout and stderr in files. Killed and
/// reaped on destruction if still running.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& stdout_path, const std::string& stderr_path,
        int stdin_fd = -1)
      : stderr_path_(stderr_path), start_(std::chrono::steady_clock::now()) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      const int in = stdin_fd >= 0 ? stdin_fd : ::open("/dev/null", O_RDONLY);
      const int out = ::open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || out < 0 || err < 0) ::_exit(127);
      ::dup2(in, 0), ::dup2(out, 1), ::dup2(err, 2);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// True while the program runs (it is reaped, and the result kept, when it ends).
  bool running() {
    if (done_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) finish(status);
    return !done_;
  }
  void kill(int sig) {
    if (!done_) ::kill(pid_, sig);
  }
  /// Waits for the end; kills it after timeout_s (then timed_out is set).
  RunResult wait(double timeout_s = kRunTimeout_s) {
    while (running()) {
      if (elapsed() > timeout_s) {
        ::kill(pid_, SIGKILL);
        int status = 0;
        ::waitpid(pid_, &status, 0);
        finish(status);
        result_.timed_out = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    result_.err = read_text(stderr_path_);
    return result_;
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  void finish(int status) {
    done_ = true;
    result_.seconds = elapsed();
    if (WIFEXITED(status)) result_.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result_.signal = WTERMSIG(status);
  }

  std::string stderr_path_;
  std::chrono::steady_clock::time_point start_;
  pid_t pid_ = -1;
  bool done_ = false;
  RunResult result_;
};

/// Runs a program to its end (or its timeout); stdout goes to `stdout_path`.
inline RunResult run(const std::vector<std::string>& argv, const std::string& stdout_path = "/dev/null",
                     double timeout_s = kRunTimeout_s) {
  static int counter = 0;
  const std::string err = ::testing::TempDir() + "umbra_faults_stderr_" + std::to_string(::getpid()) + "_" +
                          std::to_string(counter++);
  RunResult r;
  {
    Child child(argv, stdout_path, err);
    r = child.wait(timeout_s);
  }
  std::remove(err.c_str());
  return r;
}

// ---------------------------------------------------------------- what the programs say

/// The integer written just before `phrase` in `text` ("130 non-increasing time"), -1 if absent.
inline long count_before(const std::string& text, const std::string& phrase) {
  const std::size_t at = text.find(phrase);
  if (at == std::string::npos || at < 2) return -1;
  std::size_t end = at;
  while (end > 0 && text[end - 1] == ' ') --end;
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(text[begin - 1]))) --begin;
  return begin == end ? -1 : std::stol(text.substr(begin, end - begin));
}

/// The documented bad-input failure: exit 2, one line on stderr naming the program and
/// `file` (and ":line:" when line > 0), printable, nothing else.
inline void expect_clear_error(const RunResult& r, const std::string& program, const std::string& file,
                               long line = 0) {
  EXPECT_TRUE(r.exited()) << r.describe();
  EXPECT_EQ(r.exit_code, 2) << r.describe() << "\n" << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line:\n" << r.err;
  EXPECT_EQ(r.err.rfind(program + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << "does not name " << file << ": " << r.err;
  if (line > 0) {
    EXPECT_NE(r.err.find(":" + std::to_string(line) + ":"), std::string::npos) << r.err;
  }
  for (const char c : r.err.substr(0, r.err.size() - 1))
    EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "unprintable byte " << static_cast<int>(static_cast<unsigned char>(c))
                                       << " in: " << r.err;
}

inline void expect_success(const RunResult& r) {
  EXPECT_TRUE(r.exited()) << r.describe() << "\n" << r.err;
  EXPECT_EQ(r.exit_code, 0) << r.describe() << "\n" << r.err;
}

// ---------------------------------------------------------------- scores

/// What `evaluate --json` says about one estimate: absolute errors, no alignment.
struct Score {
  bool ok = false;
  std::string error;  ///< evaluate's stderr when it failed
  long poses = 0;
  long matched = 0;
  double rmse_m = kNaN, p95_m = kNaN, max_m = kNaN, heading_rmse_deg = kNaN;
};

/// The number after "key": at or after `from` in a JSON text (NaN if absent).
inline double json_number(const std::string& text, const std::string& key, std::size_t from, std::size_t* at = nullptr) {
  const std::size_t k = text.find("\"" + key + "\":", from);
  if (k == std::string::npos) return kNaN;
  const char* start = text.c_str() + k + key.size() + 3;
  char* end = nullptr;
  const double v = std::strtod(start, &end);
  if (at) *at = k;
  return end == start ? kNaN : v;
}

inline Score evaluate(const std::string& ground_truth, const std::string& origin, const std::string& poses,
                      const std::string& work_dir) {
  const std::string out = work_dir + "evaluate-" + fs::path(poses).filename().string() + ".json";
  const RunResult r = run({bin("evaluate"), ground_truth, origin, poses, "--json"}, out);
  Score s;
  if (!r.exited() || r.exit_code != 0) {
    s.error = r.describe() + ": " + r.err;
    return s;
  }
  const std::string j = read_text(out);
  std::size_t at = j.find("\"estimates\"");
  if (at == std::string::npos) return s;
  s.poses = static_cast<long>(json_number(j, "poses", at));
  s.matched = static_cast<long>(json_number(j, "matched", at));
  std::size_t absolute = 0;  // "absolute": {"position_m": {..., "rmse": ...}, "heading_deg": {...}}
  json_number(j, "absolute", at, &absolute);
  s.rmse_m = json_number(j, "rmse", absolute);
  s.p95_m = json_number(j, "p95", absolute);
  s.max_m = json_number(j, "max", absolute);
  std::size_t heading = 0;
  json_number(j, "heading_deg", absolute, &heading);
  s.heading_rmse_deg = json_number(j, "rmse", heading);
  s.ok = std::isfinite(s.rmse_m) && std::isfinite(s.max_m) && s.poses > 0;
  return s;
}

inline std::string describe(const Score& s) {
  if (!s.ok) return "no score (" + s.error + ")";
  char buf[200];
  std::snprintf(buf, sizeof buf, "%ld poses, RMSE %.3f m, p95 %.3f m, max %.3f m, heading RMSE %.3f deg", s.poses,
                s.rmse_m, s.p95_m, s.max_m, s.heading_rmse_deg);
  return buf;
}

}  // namespace umbra::faults
