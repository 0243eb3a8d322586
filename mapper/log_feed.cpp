#include "mapper/log_feed.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/cpu_time.hpp"

namespace umbra::mapper {

MemoryUse memory_use() {
  MemoryUse m;
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    std::istringstream in(line);
    std::string key;
    double kb = 0.0;
    in >> key >> kb;
    if (key == "VmRSS:") m.resident_mb = kb / 1024.0;
    if (key == "VmHWM:") m.peak_mb = kb / 1024.0;
  }
  return m;
}

void add_log_fixes(DriveSet* set, const std::string& log, const MapperConfig& config,
                   const io::LogOptions& log_options) {
  add_log_drive(set, collect_fixes(log, config, log_options), log);
}

mapping::StreamLayout stream_layout(const DriveSet& set, const mapping::GpsAnchorConfig& config) {
  mapping::StreamLayout layout;
  layout.drives = std::max(set.drives(), 1);
  if (layout.drives <= 1) return layout;
  for (std::size_t d = 0; d < set.loaded_drives && d < set.frames_per_drive.size(); ++d)
    if (set.frames_per_drive[d] == 0) layout.frameless_drives.push_back(static_cast<int>(d));
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto n = static_cast<std::size_t>(layout.drives);
  std::vector<double> first(n, kInf), last(n, -kInf);
  auto extend = [&](int d, double t) {
    if (d < 0 || d >= layout.drives) return;
    first[static_cast<std::size_t>(d)] = std::min(first[static_cast<std::size_t>(d)], t);
    last[static_cast<std::size_t>(d)] = std::max(last[static_cast<std::size_t>(d)], t);
  };
  for (const auto& f : set.frames) extend(f.drive, f.timestamp_s);  // an earlier map's
  for (std::size_t k = 0; k < set.logs.size(); ++k) {
    const int d = static_cast<int>(set.loaded_drives + k);
    if (set.logs[k].scans > 0) extend(d, set.logs[k].first_s), extend(d, set.logs[k].last_s);
  }
  for (const auto& g : set.gps) extend(g.drive, g.timestamp_s);
  layout.timeline = mapping::make_timeline(first, last, mapping::timeline_gap_s(config));
  return layout;
}

LogFeed::LogFeed(DriveSet* set, const std::vector<std::string>& logs, const MapperConfig& config,
                 const io::LogOptions& log_options, StreamProgress progress)
    : set_(set), logs_(logs), config_(config), log_options_(log_options), progress_(progress),
      start_(std::chrono::steady_clock::now()), last_report_(start_) {}

bool LogFeed::next(mapping::KeyFrame* out) {
  if (old_next_ < set_->frames.size()) {  // an earlier map's frames, moved out as they go
    *out = std::move(set_->frames[old_next_++]);
    if (old_next_ == set_->frames.size()) std::vector<mapping::KeyFrame>().swap(set_->frames);
    ++handed_;
    return true;
  }
  while (log_ < logs_.size()) {
    if (next_of_log(out)) {
      ++handed_;
      report(false);
      return true;
    }
  }
  return false;
}

bool LogFeed::next_of_log(mapping::KeyFrame* out) {
  if (!reader_) reader_ = std::make_unique<DriveReader>(logs_[log_], config_, log_options_);
  if (reader_->next_frame(out)) {
    out->drive = static_cast<int>(set_->loaded_drives + log_);
    return true;
  }
  end_of_log();
  return false;
}

// A log is read: its statistics (the first pass's fixes stay in the set), the check that
// it gave frames enough, its line.
void LogFeed::end_of_log() {
  CollectedDrive& read = reader_->drive();
  const std::string& log = logs_[log_];
  report(true);
  report_log_read(log, read);
  CollectedDrive& kept = set_->logs[log_];
  if (read.fixes_accepted != kept.fixes_accepted)
    throw std::runtime_error(log + ": the second pass read " + std::to_string(read.fixes_accepted) +
                             " GPS fixes, the first " + std::to_string(kept.fixes_accepted));
  read.gps.clear();
  read.frames.clear();
  kept = std::move(read);
  set_->frames_per_drive[set_->loaded_drives + log_] = kept.frame_count;
  reader_.reset();
  ++log_;
}

void LogFeed::report(bool force) {
  if (!progress_.enabled || !reader_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && std::chrono::duration<double>(now - last_report_).count() < progress_.interval_s) return;
  last_report_ = now;
  const double share = reader_->fraction_read();
  const MemoryUse m = memory_use();
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  const double cpu_s = process_cpu_s();
  const std::string read = share >= 0.0 ? std::to_string(static_cast<int>(std::floor(100.0 * share))) + "% read, " : "";
  std::fprintf(stderr,
               "mapper: %s: %s%zu frames from %llu scans (%zu in all) after %.0f s (CPU %.0f s), memory %.0f MB "
               "(peak %.0f MB)\n",
               logs_[log_].c_str(), read.c_str(), reader_->drive().frame_count,
               static_cast<unsigned long long>(reader_->drive().scans), handed_, wall_s, cpu_s, m.resident_mb,
               m.peak_mb);
}

}  // namespace umbra::mapper
