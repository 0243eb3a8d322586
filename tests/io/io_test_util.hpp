#pragma once
// Temporary files for the io tests (one folder per test under ::testing::TempDir()) and
// reading a whole CARMEN log back.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/carmen_reader.hpp"

namespace umbra::io::test {

/// A fresh folder for the running test (removed and re-created).
inline std::string test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string dir = ::testing::TempDir() + "umbra_io_" + std::to_string(getpid()) + "_" + info->test_suite_name() +
                    "_" + info->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir + "/";
}

inline std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

inline std::string write_gzip(const std::string& path, const std::string& text) {
  gzFile f = gzopen(path.c_str(), "wb");
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
  return path;
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string read_gzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  std::string out;
  char buf[4096];
  int n;
  while ((n = gzread(f, buf, sizeof(buf))) > 0) out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return out;
}

inline std::string datasets() { return UMBRA_DATASETS; }

inline bool exists(const std::string& path) { return std::filesystem::exists(path); }

/// Every message of a log, in order; the reader's counts into *stats when given.
inline std::vector<CarmenMessage> read_all(const std::string& path, const CarmenReadOptions& options = {},
                                           CarmenReadStats* stats = nullptr) {
  CarmenReader r(path, options);
  std::vector<CarmenMessage> out;
  CarmenMessage m;
  while (r.next(&m)) out.push_back(m);
  if (stats) *stats = r.stats();
  return out;
}

}  // namespace umbra::io::test
