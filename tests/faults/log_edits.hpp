#pragma once
// Fault injection by rewriting CARMEN log lines (CARMEN 0.7 as the simulator writes it:
// ROBOTLASER1 ... N r_1..r_N M ... timestamp host logger_timestamp; NMEAGGA gpsnr utc
// lat N lon E quality ...). Every function returns the edited copy.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/geodetic.hpp"
#include "faults/fault_support.hpp"
#include "geo/local_frame.hpp"

namespace umbra::faults {

inline bool is_type(const std::string& line, const char* type) {
  const std::size_t n = std::strlen(type);
  return line.size() > n && line.compare(0, n, type) == 0 && line[n] == ' ';
}
inline bool is_scan(const std::string& line) { return is_type(line, "ROBOTLASER1"); }

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string t; in >> t;) f.push_back(t);
  return f;
}
inline std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (std::size_t i = 0; i < f.size(); ++i) s += (i ? " " : "") + f[i];
  return s;
}

/// ipc timestamp (third field from the end).
inline double timestamp_of(const std::string& line) {
  const auto f = split(line);
  return std::stod(f.at(f.size() - 3));
}
inline std::string with_timestamp(const std::string& line, double t) {
  auto f = split(line);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  f.at(f.size() - 3) = buf;
  f.at(f.size() - 1) = buf;
  return join(f);
}

inline long count_scans(const Lines& lines) {
  long n = 0;
  for (const auto& l : lines) n += is_scan(l);
  return n;
}

/// Removes every `every`-th scan.
inline Lines drop_every_nth_scan(const Lines& in, int every) {
  Lines out;
  int k = 0;
  for (const auto& l : in)
    if (!is_scan(l) || ++k % every != 0) out.push_back(l);
  return out;
}

/// Removes the scans with a timestamp in [from_s, from_s + duration_s): the laser is
/// silent, odometry and GPS go on.
inline Lines drop_scans_between(const Lines& in, double from_s, double duration_s) {
  Lines out;
  for (const auto& l : in) {
    if (is_scan(l)) {
      const double t = timestamp_of(l);
      if (t >= from_s && t < from_s + duration_s) continue;
    }
    out.push_back(l);
  }
  return out;
}

/// After every `every`-th scan, the same line again (same timestamp, same data).
inline Lines duplicate_every_nth_scan(const Lines& in, int every) {
  Lines out;
  int k = 0;
  for (const auto& l : in) {
    out.push_back(l);
    if (is_scan(l) && ++k % every == 0) out.push_back(l);
  }
  return out;
}

/// After every `every`-th scan, the following scan's data with this scan's timestamp
/// (a logger stamping two different scans with one time).
inline Lines same_time_different_scan(const Lines& in, int every) {
  Lines out;
  int k = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    out.push_back(in[i]);
    if (!is_scan(in[i]) || ++k % every != 0) continue;
    for (std::size_t j = i + 1; j < in.size(); ++j)
      if (is_scan(in[j])) {
        out.push_back(with_timestamp(in[j], timestamp_of(in[i])));
        break;
      }
  }
  return out;
}

/// Every `every`-th scan gets a time `back_s` older than its own (older than the scans
/// before it).
inline Lines reverse_every_nth_scan_time(const Lines& in, int every, double back_s) {
  Lines out;
  int k = 0;
  for (const auto& l : in) out.push_back(is_scan(l) && ++k % every == 0 ? with_timestamp(l, timestamp_of(l) - back_s) : l);
  return out;
}

/// Index of the `n`-th scan line (0-based n).
inline std::size_t nth_scan_line(const Lines& lines, long n) {
  long k = 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (is_scan(lines[i]) && k++ == n) return i;
  throw std::out_of_range("no such scan");
}

// ---------------------------------------------------------------- ranges

/// ROBOTLASER1: the N ranges are fields 9 .. 9+N-1 (field 8 is N).
template <typename Edit>
std::string edit_ranges(const std::string& line, Edit edit) {
  auto f = split(line);
  const std::size_t n = std::stoul(f.at(8));
  for (std::size_t i = 0; i < n; ++i) edit(i, &f.at(9 + i));
  return join(f);
}

struct RangeFaultCounts {
  long nan_scans = 0, negative_scans = 0, all_missing_scans = 0, bad_values = 0;
};

/// Per 10 scans: the 3rd has 30 % of its beams "nan", the 6th 20 % negative, the 9th
/// every beam at the no-return value (`no_return_m`): all missing. Seeded.
inline Lines range_faults(const Lines& in, double no_return_m, unsigned seed, RangeFaultCounts* counts) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  char nr[32];
  std::snprintf(nr, sizeof nr, "%.3f", no_return_m);
  Lines out;
  int k = 0;
  for (const auto& l : in) {
    if (!is_scan(l)) {
      out.push_back(l);
      continue;
    }
    const int phase = ++k % 10;
    if (phase == 3) {
      ++counts->nan_scans;
      out.push_back(edit_ranges(l, [&](std::size_t, std::string* r) {
        if (u(rng) < 0.3) *r = "nan", ++counts->bad_values;
      }));
    } else if (phase == 6) {
      ++counts->negative_scans;
      out.push_back(edit_ranges(l, [&](std::size_t, std::string* r) {
        if (u(rng) >= 0.2) return;
        char buf[32];
        std::snprintf(buf, sizeof buf, "-%.3f", 0.1 + 20.0 * u(rng));
        *r = buf, ++counts->bad_values;
      }));
    } else if (phase == 9) {
      ++counts->all_missing_scans;
      out.push_back(edit_ranges(l, [&](std::size_t, std::string* r) { *r = nr; }));
    } else {
      out.push_back(l);
    }
  }
  return out;
}

// ---------------------------------------------------------------- GPS

inline bool is_good_fix(const std::string& line) {
  if (!is_type(line, "NMEAGGA")) return false;
  const auto f = split(line);
  return f.size() > 7 && f[7] != "0";
}

/// Indices of the lines holding fixes with a position (quality > 0).
inline std::vector<std::size_t> good_fix_lines(const Lines& lines) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (is_good_fix(lines[i])) idx.push_back(i);
  return idx;
}

/// ddmm.mmmmm (or dddmm.mmmmm) with its hemisphere to signed degrees, and back.
inline double nmea_to_degrees(const std::string& v, const std::string& hemisphere) {
  const double x = std::stod(v);
  const double deg = std::floor(x / 100.0);
  const double d = deg + (x - 100.0 * deg) / 60.0;
  return hemisphere == "S" || hemisphere == "W" ? -d : d;
}
inline std::string degrees_to_nmea(double d, bool longitude) {
  const double a = std::abs(d);
  const double deg = std::floor(a);
  char buf[32];
  std::snprintf(buf, sizeof buf, longitude ? "%03d%08.5f" : "%02d%08.5f", static_cast<int>(deg), (a - deg) * 60.0);
  return buf;
}

/// A multipath jump: the fix moved by (east_m, north_m), its quality flag untouched.
inline std::string shift_fix(const std::string& line, double east_m, double north_m) {
  auto f = split(line);
  const GeodeticPoint p{nmea_to_degrees(f.at(3), f.at(4)), nmea_to_degrees(f.at(5), f.at(6)), 0.0};
  const geo::LocalFrame frame(p);
  const GeodeticPoint q = frame.to_geodetic(Eigen::Vector2d(east_m, north_m));
  f.at(3) = degrees_to_nmea(q.latitude_deg, false), f.at(4) = q.latitude_deg < 0 ? "S" : "N";
  f.at(5) = degrees_to_nmea(q.longitude_deg, true), f.at(6) = q.longitude_deg < 0 ? "W" : "E";
  return join(f);
}

}  // namespace umbra::faults
