#include "io/pose_file.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "core/angles.hpp"
#include "io/carmen_fields.hpp"
#include "io/error.hpp"
#include "io/line_reader.hpp"
#include "io/text_format.hpp"

namespace umbra::io {
namespace {

constexpr const char* kCsvColumns[] = {"timestamp", "x", "y", "heading", "latitude", "longitude"};
constexpr std::size_t kCsvFixedColumns = 6;
constexpr const char* kTumColumns[] = {"timestamp", "x", "y", "z", "qx", "qy", "qz", "qw"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool blank(std::string_view line) { return trim(line).empty(); }
bool comment_or_blank(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> out;
  for (;;) {
    const std::size_t comma = line.find(',');
    out.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return out;
    line.remove_prefix(comma + 1);
  }
}

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> out;
  detail::Fields f(line);
  for (std::string_view t = f.token(); !t.empty(); t = f.token()) out.push_back(t);
  return out;
}

bool equals_nan(std::string_view t) {
  return t.size() == 3 && (t[0] == 'n' || t[0] == 'N') && (t[1] == 'a' || t[1] == 'A') && (t[2] == 'n' || t[2] == 'N');
}

/// Reading context for error messages.
struct Where {
  const LineReader& lines;
  [[noreturn]] void fail(const std::string& field, const std::string& reason) const {
    throw ParseError(lines.name(), lines.line_number(), field, reason);
  }
  double finite(std::string_view text, const char* column) const {
    double v = 0.0;
    if (!detail::Fields::parse_double(text, &v) || !std::isfinite(v))
      fail(std::string("column '") + column + "'", "expected a finite number, got " + detail::quoted(text));
    return v;
  }
  /// Empty or "nan" = unknown; otherwise a number with |value| <= limit.
  double optional_angle(std::string_view text, const char* column, double limit) const {
    if (text.empty() || equals_nan(text)) return kNaN;
    const double v = finite(text, column);
    if (std::abs(v) > limit)
      fail(std::string("column '") + column + "'", "out of range [-" + std::to_string(static_cast<int>(limit)) + ", " +
                                                       std::to_string(static_cast<int>(limit)) + "]");
    return v;
  }
};

std::vector<std::string> parse_csv_header(std::string_view line, const Where& w) {
  const auto cols = split_csv(line);
  bool ok = cols.size() >= kCsvFixedColumns;
  for (std::size_t k = 0; ok && k < kCsvFixedColumns; ++k) ok = cols[k] == kCsvColumns[k];
  if (!ok)
    w.fail("header",
           "expected the columns 'timestamp,x,y,heading,latitude,longitude' first, got " + detail::quoted(line));
  std::vector<std::string> extra;
  for (std::size_t k = kCsvFixedColumns; k < cols.size(); ++k) {
    if (cols[k].empty()) w.fail("header", "column " + std::to_string(k + 1) + " has no name");
    extra.emplace_back(cols[k]);
  }
  return extra;
}

PoseRow parse_csv_row(std::string_view line, std::size_t columns, const Where& w) {
  const auto cols = split_csv(line);
  if (cols.size() != columns)
    w.fail("", "expected " + std::to_string(columns) + " columns as in the header, got " + std::to_string(cols.size()));
  PoseRow row;
  row.timestamp_s = w.finite(cols[0], "timestamp");
  row.pose = Pose2(w.finite(cols[1], "x"), w.finite(cols[2], "y"), wrap_angle(w.finite(cols[3], "heading")));
  row.latitude_deg = w.optional_angle(cols[4], "latitude", 90.0);
  row.longitude_deg = w.optional_angle(cols[5], "longitude", 180.0);
  for (std::size_t k = kCsvFixedColumns; k < cols.size(); ++k) row.extra.emplace_back(cols[k]);
  return row;
}

/// CSV whose header line is `header` (already read from `lines`).
PoseTable parse_csv(LineReader& lines, std::string_view header) {
  const Where w{lines};
  PoseTable table;
  table.extra_columns = parse_csv_header(header, w);
  const std::size_t columns = kCsvFixedColumns + table.extra_columns.size();
  std::string_view line;
  while (lines.next(&line))
    if (!blank(line)) table.rows.push_back(parse_csv_row(line, columns, w));
  return table;
}

// Yaw of a quaternion that need not be normalised:
// atan2(2 (qw qz + qx qy), qw^2 + qx^2 - qy^2 - qz^2), which for a unit quaternion is
// the usual atan2(2 (qw qz + qx qy), 1 - 2 (qy^2 + qz^2)).
TimedPose parse_tum_row(std::string_view line, const Where& w) {
  const auto cols = split_whitespace(line);
  if (cols.size() != 8)
    w.fail("", "expected 8 numbers (timestamp x y z qx qy qz qw), got " + std::to_string(cols.size()));
  double v[8];
  for (int k = 0; k < 8; ++k) v[k] = w.finite(cols[static_cast<std::size_t>(k)], kTumColumns[k]);
  const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
  if (qx * qx + qy * qy + qz * qz + qw * qw < 1e-12) w.fail("column 'qw'", "the quaternion is zero");
  TimedPose p;
  p.timestamp_s = v[0];
  p.pose = Pose2(v[1], v[2], std::atan2(2.0 * (qw * qz + qx * qy), qw * qw + qx * qx - qy * qy - qz * qz));
  return p;
}

/// TUM whose first content line is `first` (empty: none read yet).
Trajectory parse_tum(LineReader& lines, std::string_view first) {
  const Where w{lines};
  Trajectory out;
  if (!first.empty()) out.push_back(parse_tum_row(first, w));
  std::string_view line;
  while (lines.next(&line))
    if (!comment_or_blank(line)) out.push_back(parse_tum_row(line, w));
  return out;
}

bool next_content(LineReader& lines, std::string_view* line, bool allow_comments) {
  while (lines.next(line))
    if (allow_comments ? !comment_or_blank(*line) : !blank(*line)) return true;
  return false;
}

// --- writing ---

void require_text_column(const std::string& s, const char* what) {
  if (s.find_first_of(",\r\n") != std::string::npos)
    throw std::invalid_argument(std::string("pose CSV: ") + what + " must not contain ',' or a line break: '" + s +
                                "'");
}

void require_finite_pose(double t, const Pose2& p) {
  if (!std::isfinite(t) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading))
    throw std::invalid_argument("pose file: timestamp and pose must be finite");
}

void append_optional(std::string* out, double v) {
  if (std::isfinite(v))
    detail::append_fixed(out, v, 9);
  else
    *out += "nan";
}

}  // namespace

PoseTable read_pose_csv(const std::string& path) {
  LineReader lines(path);
  std::string_view header;
  if (!next_content(lines, &header, false))
    throw ParseError(lines.name(), 0, "header", "empty file, expected a header");
  return parse_csv(lines, header);
}

Trajectory read_tum(const std::string& path) {
  LineReader lines(path);
  return parse_tum(lines, {});
}

PoseTable read_poses(const std::string& path) {
  LineReader lines(path);
  std::string_view first;
  if (!next_content(lines, &first, true)) return {};
  if (trim(first).substr(0, 10) == "timestamp,") return parse_csv(lines, first);
  PoseTable table;
  for (const TimedPose& p : parse_tum(lines, first)) {
    PoseRow row;
    row.timestamp_s = p.timestamp_s;
    row.pose = p.pose;
    table.rows.push_back(row);
  }
  return table;
}

void write_pose_csv(const std::string& path, const PoseTable& table) {
  PoseCsvWriter w(path, table.extra_columns);
  for (const PoseRow& row : table.rows) w.write(row);
  w.close();
}

void write_tum(const std::string& path, const Trajectory& trajectory) {
  TumWriter w(path);
  for (const TimedPose& p : trajectory) w.write(p);
  w.close();
}

PoseCsvWriter::PoseCsvWriter(const std::string& path, const std::vector<std::string>& extra_columns, bool line_buffered)
    : extra_count_(extra_columns.size()) {
  std::string header = "timestamp,x,y,heading,latitude,longitude";
  for (const std::string& c : extra_columns) {
    if (c.empty()) throw std::invalid_argument("pose CSV: an extra column has no name");
    require_text_column(c, "a column name");
    header += ',' + c;
  }
  header += '\n';
  out_ = std::make_unique<TextOutput>(path, line_buffered);
  out_->write(header);
}

// timestamps %.6f, x/y %.4f, heading %.6f, latitude/longitude %.9f ("nan" unknown)
void PoseCsvWriter::write(const PoseRow& row) {
  require_finite_pose(row.timestamp_s, row.pose);
  if (row.extra.size() != extra_count_)
    throw std::invalid_argument("pose CSV: expected " + std::to_string(extra_count_) + " extra values, got " +
                                std::to_string(row.extra.size()));
  std::string line;
  detail::append_fixed(&line, row.timestamp_s, 6), line += ',';
  detail::append_fixed(&line, row.pose.x, 4), line += ',';
  detail::append_fixed(&line, row.pose.y, 4), line += ',';
  detail::append_fixed(&line, row.pose.heading, 6), line += ',';
  append_optional(&line, row.latitude_deg), line += ',';
  append_optional(&line, row.longitude_deg);
  for (const std::string& e : row.extra) {
    require_text_column(e, "an extra value");
    line += ',' + e;
  }
  line += '\n';
  out_->write(line);
}

void PoseCsvWriter::close() { out_->close(); }

TumWriter::TumWriter(const std::string& path, bool line_buffered) : out_(path, line_buffered) {}

// timestamp x y z qx qy qz qw with z = 0, qx = qy = 0, qz = sin(h/2), qw = cos(h/2).
void TumWriter::write(const TimedPose& p) {
  require_finite_pose(p.timestamp_s, p.pose);
  std::string line;
  detail::append_fixed(&line, p.timestamp_s, 6), line += ' ';
  detail::append_fixed(&line, p.pose.x, 4), line += ' ';
  detail::append_fixed(&line, p.pose.y, 4), line += " 0 0 0 ";
  detail::append_fixed(&line, std::sin(p.pose.heading / 2.0), 9), line += ' ';
  detail::append_fixed(&line, std::cos(p.pose.heading / 2.0), 9), line += '\n';
  out_.write(line);
}

void TumWriter::close() { out_.close(); }

// One line "latitude longitude altitude"; '#' comments and blank lines allowed.
geo::GeodeticPoint read_origin(const std::string& path) {
  LineReader lines(path);
  const Where w{lines};
  std::string_view line;
  if (!next_content(lines, &line, true))
    throw ParseError(lines.name(), 0, "", "empty file, expected 'latitude longitude altitude'");
  const auto cols = split_whitespace(line);
  if (cols.size() != 3)
    w.fail("", "expected 'latitude longitude altitude', got " + std::to_string(cols.size()) + " fields");
  geo::GeodeticPoint o;
  o.latitude_deg = w.finite(cols[0], "latitude");
  o.longitude_deg = w.finite(cols[1], "longitude");
  o.altitude_m = w.finite(cols[2], "altitude");
  if (std::abs(o.latitude_deg) > 90.0) w.fail("column 'latitude'", "out of range [-90, 90]");
  if (std::abs(o.longitude_deg) > 180.0) w.fail("column 'longitude'", "out of range [-180, 180]");
  if (next_content(lines, &line, true)) w.fail("", "unexpected second line; an origin file holds one point");
  return o;
}

void write_origin(const std::string& path, const geo::GeodeticPoint& origin) {
  if (!std::isfinite(origin.latitude_deg) || !std::isfinite(origin.longitude_deg) || !std::isfinite(origin.altitude_m))
    throw std::invalid_argument("write_origin: the origin must be finite");
  std::string line;
  detail::append_fixed(&line, origin.latitude_deg, 9), line += ' ';
  detail::append_fixed(&line, origin.longitude_deg, 9), line += ' ';
  detail::append_fixed(&line, origin.altitude_m, 3), line += '\n';
  LineWriter out(path);
  out.write(line);
  out.close();
}

}  // namespace umbra::io
