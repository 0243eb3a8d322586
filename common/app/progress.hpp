#pragma once
// A progress bar on stderr for stages that take more than a second. It stays silent
// for the first second and when stderr is not a terminal it prints at most one line
// per 10 % so logs stay readable.
#include <chrono>
#include <cstddef>
#include <string>

namespace umbra::app {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled = true);
  ~Progress();
  void update(std::size_t done);
  void finish();

 private:
  std::string label_;
  std::size_t total_;
  bool enabled_;
  bool tty_;
  bool shown_ = false;
  bool finished_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace umbra::app
