#pragma once
// Line-at-a-time reading of plain or gzip text (zlib reads plain files
// transparently), or of standard input ("-"). A fixed buffer is reused, so memory
// does not grow with the file; a line may not exceed max_line_bytes. Private to io/.
// Standard input is read as data arrives (read(2), gzip inflated incrementally), so a
// live pipe's lines are delivered at once: gzread would wait for a whole buffer.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

struct gzFile_s;

namespace umbra::io {

class LineReader {
 public:
  static constexpr std::size_t kDefaultMaxLineBytes = 64u << 20;

  /// Opens `path` ("-" = stdin). Throws FileError when it cannot be opened.
  explicit LineReader(const std::string& path, std::size_t max_line_bytes = kDefaultMaxLineBytes);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// The next line without its "\n" (or "\r\n"); valid until the next call. False at
  /// the end. Throws FileError on a read error, or on a truncated gzip stream once
  /// its complete lines have been returned; ParseError on a line longer than
  /// max_line_bytes.
  bool next(std::string_view* line);
  /// 1-based number of the line last returned (0 before the first).
  std::uint64_t line_number() const { return line_number_; }
  /// The path as given, or "<stdin>".
  const std::string& name() const { return name_; }
  /// Share of the file read so far, in [0, 1] (of the compressed bytes for gzip); -1
  /// for standard input.
  double fraction_read() const;

 private:
  bool fill();
  void make_room();     ///< space for one more chunk at the end of the buffer
  bool fill_stream();   ///< fill() for standard input
  void open_stream();

  struct StreamInflate;
  std::string name_;
  gzFile_s* file_ = nullptr;
  int stream_fd_ = -1;                     ///< standard input (dup), read as data arrives
  std::unique_ptr<StreamInflate> inflate_;  ///< gzip on standard input
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0, scanned_ = 0;
  std::size_t max_line_bytes_;
  bool eof_ = false;
  bool truncated_ = false;  ///< gzip stream cut short: reported after the last complete line
  std::uint64_t line_number_ = 0;
  std::int64_t file_bytes_ = 0;  ///< size on disk (0: unknown)
};

/// Output side: plain or gzip (path ending in ".gz"), or stdout ("-"). Throws
/// FileError naming the file on any failure.
class LineWriter {
 public:
  explicit LineWriter(const std::string& path);
  ~LineWriter();  ///< closes; errors are swallowed (call close() to see them)
  LineWriter(const LineWriter&) = delete;
  LineWriter& operator=(const LineWriter&) = delete;

  void write(std::string_view text);
  void flush();
  void close();
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  gzFile_s* file_ = nullptr;
};

}  // namespace umbra::io
