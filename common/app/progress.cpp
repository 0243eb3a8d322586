#include "app/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace umbra::app {

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(std::size_t done) {
  if (!enabled_ || finished_ || total_ == 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < 1.0) return;
  const double frac = static_cast<double>(done) / static_cast<double>(total_);
  if (tty_) {
    if (std::chrono::duration<double>(now - last_draw_).count() < 0.1 && done < total_) return;
    last_draw_ = now;
    const int width = 30;
    const int filled = static_cast<int>(frac * width + 0.5);
    const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : 0.0;
    std::fprintf(stderr, "\r%-18s [%.*s%*s] %3.0f%%  %zu/%zu  %.1fs left ", label_.c_str(), filled,
                 "##############################", width - filled, "", 100.0 * frac, done, total_, eta);
    shown_ = true;
  } else {
    const int decile = static_cast<int>(frac * 10.0);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "%s: %3.0f%% (%zu/%zu, %.1fs)\n", label_.c_str(), 100.0 * frac, done, total_, elapsed);
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (shown_ && tty_) std::fprintf(stderr, "\r%*s\r", 80, "");
}

}  // namespace umbra::app
