#pragma once
// A text output for the row-at-a-time writers (pose CSV, TUM, NMEA): a file opened for
// writing, or standard output for "-"; each write optionally flushed (line-buffered
// streaming). Failures throw FileError naming the path ("<stdout>" for "-").
#include <cstdio>
#include <string>

namespace umbra::io {

class TextOutput {
 public:
  TextOutput(const std::string& path, bool line_buffered);
  ~TextOutput();  ///< closes; errors are swallowed (call close() to see them)
  TextOutput(const TextOutput&) = delete;
  TextOutput& operator=(const TextOutput&) = delete;

  void write(const std::string& text);
  /// Closes a file, flushes standard output; a second close does nothing.
  void close();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  bool owns_ = false;
  bool line_buffered_ = false;
};

}  // namespace umbra::io
