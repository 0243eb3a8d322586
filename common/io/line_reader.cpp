#include "io/line_reader.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "io/error.hpp"

namespace umbra::io {
namespace {

constexpr std::size_t kChunkBytes = 1u << 18;  // 256 KiB per gzread
constexpr unsigned kGzBufferBytes = 1u << 17;  // zlib's own input buffer

std::string zlib_message(gzFile file) {
  int code = Z_OK;
  const char* msg = gzerror(file, &code);
  if (code == Z_ERRNO) return std::strerror(errno);
  return msg && *msg ? msg : "zlib error " + std::to_string(code);
}

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

}  // namespace

struct LineReader::StreamInflate {
  z_stream z{};
  std::vector<unsigned char> in = std::vector<unsigned char>(1u << 16);
  bool input_eof = false;
  bool member_done = false;  ///< the last gzip member ended (more may follow)
  ~StreamInflate() { inflateEnd(&z); }
};

LineReader::LineReader(const std::string& path, std::size_t max_line_bytes)
    : name_(path == "-" ? "<stdin>" : path), max_line_bytes_(max_line_bytes) {
  buffer_.resize(kChunkBytes);
  if (path == "-") {
    open_stream();
    return;
  }
  errno = 0;
  file_ = gzopen(path.c_str(), "rb");
  if (!file_)
    throw FileError(name_, 0, "", std::string("cannot open: ") + (errno ? std::strerror(errno) : "out of memory"));
  gzbuffer(file_, kGzBufferBytes);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) file_bytes_ = static_cast<std::int64_t>(st.st_size);
}

double LineReader::fraction_read() const {
  if (!file_ || file_bytes_ <= 0) return -1.0;
  const z_off_t at = gzoffset(file_);
  return at < 0 ? -1.0 : std::min(1.0, static_cast<double>(at) / static_cast<double>(file_bytes_));
}

LineReader::~LineReader() {
  if (file_) gzclose_r(file_);
  if (stream_fd_ >= 0) ::close(stream_fd_);
}

namespace {
// read(2) of whatever is available (at least one byte unless at the end); -1 on error.
long read_some(int fd, void* out, std::size_t n) {
  for (;;) {
    const ssize_t got = ::read(fd, out, n);
    if (got >= 0 || errno != EINTR) return static_cast<long>(got);
  }
}
}  // namespace

// Standard input: the first bytes tell gzip (1f 8b) from plain text.
void LineReader::open_stream() {
  stream_fd_ = dup(STDIN_FILENO);
  if (stream_fd_ < 0) throw FileError(name_, 0, "", std::string("cannot read standard input: ") + std::strerror(errno));
  std::size_t have = 0;
  while (have < 2) {
    const long got = read_some(stream_fd_, buffer_.data() + have, 2 - have);
    if (got < 0) throw FileError(name_, 0, "", std::string("read error: ") + std::strerror(errno));
    if (got == 0) break;
    have += static_cast<std::size_t>(got);
  }
  const auto* b = reinterpret_cast<const unsigned char*>(buffer_.data());
  if (have == 2 && b[0] == 0x1f && b[1] == 0x8b) {
    inflate_ = std::make_unique<StreamInflate>();
    if (inflateInit2(&inflate_->z, 15 + 16) != Z_OK) throw FileError(name_, 0, "", "zlib: cannot start inflating");
    std::memcpy(inflate_->in.data(), b, 2);
    inflate_->z.next_in = inflate_->in.data();
    inflate_->z.avail_in = 2;
  } else {
    end_ = have;
    eof_ = have < 2;
  }
}

// Moves the unread tail to the front and grows the buffer when a line fills it.
void LineReader::make_room() {
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_, scanned_ -= begin_, begin_ = 0;
  }
  if (buffer_.size() - end_ < kChunkBytes / 2) {
    if (buffer_.size() >= max_line_bytes_ + kChunkBytes)
      throw ParseError(name_, line_number_ + 1, "", "line longer than " + std::to_string(max_line_bytes_) + " bytes");
    buffer_.resize(buffer_.size() * 2);
  }
}

// Standard input: appends what has arrived (plain), or what it inflates to (gzip).
bool LineReader::fill_stream() {
  char* out = buffer_.data() + end_;
  const std::size_t room = buffer_.size() - end_;
  if (!inflate_) {
    const long got = read_some(stream_fd_, out, room);
    if (got < 0) throw FileError(name_, 0, "", std::string("read error: ") + std::strerror(errno));
    if (got == 0) eof_ = true;
    end_ += static_cast<std::size_t>(got);
    return got > 0;
  }
  StreamInflate& s = *inflate_;
  for (;;) {
    if (s.z.avail_in == 0 && !s.input_eof) {
      const long got = read_some(stream_fd_, s.in.data(), s.in.size());
      if (got < 0) throw FileError(name_, 0, "", std::string("read error: ") + std::strerror(errno));
      s.input_eof = got == 0;
      s.z.next_in = s.in.data();
      s.z.avail_in = static_cast<unsigned>(got);
    }
    if (s.member_done && s.z.avail_in > 0) inflateReset(&s.z), s.member_done = false;  // concatenated members
    if (s.z.avail_in == 0 && s.input_eof) {
      truncated_ = !s.member_done;
      eof_ = true;
      return false;
    }
    if (s.member_done) continue;
    s.z.next_out = reinterpret_cast<unsigned char*>(out);
    s.z.avail_out = static_cast<unsigned>(room);
    const int ret = inflate(&s.z, Z_NO_FLUSH);
    if (ret != Z_OK && ret != Z_STREAM_END && ret != Z_BUF_ERROR)
      throw FileError(name_, 0, "", std::string("gzip error: ") + (s.z.msg ? s.z.msg : std::to_string(ret)));
    s.member_done = ret == Z_STREAM_END;
    const std::size_t produced = room - s.z.avail_out;
    end_ += produced;
    if (produced > 0) return true;
  }
}

// Appends one chunk. False at the end of the input.
bool LineReader::fill() {
  if (eof_) return false;
  make_room();
  if (stream_fd_ >= 0) return fill_stream();
  const unsigned want = static_cast<unsigned>(buffer_.size() - end_);
  const int got = gzread(file_, buffer_.data() + end_, want);
  if (got < 0) throw FileError(name_, 0, "", "read error: " + zlib_message(file_));
  end_ += static_cast<std::size_t>(got);
  if (static_cast<unsigned>(got) < want) {
    // Short read: the end of the input, or a gzip stream cut short (Z_BUF_ERROR).
    int code = Z_OK;
    gzerror(file_, &code);
    // The complete lines read so far are still delivered; next() reports the cut.
    if (code == Z_BUF_ERROR)
      truncated_ = eof_ = true;
    else if (code != Z_OK)
      throw FileError(name_, 0, "", "read error: " + zlib_message(file_));
    if (got == 0) eof_ = true;
  }
  return got > 0 || !eof_;
}

bool LineReader::next(std::string_view* line) {
  for (;;) {
    const char* start = buffer_.data() + scanned_;
    const void* nl = std::memchr(start, '\n', end_ - scanned_);
    if (nl) {
      const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(nl) - buffer_.data());
      std::size_t len = at - begin_;
      if (len > 0 && buffer_[at - 1] == '\r') --len;
      *line = std::string_view(buffer_.data() + begin_, len);
      begin_ = scanned_ = at + 1;
      ++line_number_;
      return true;
    }
    scanned_ = end_;
    if (!fill()) break;
  }
  if (truncated_)  // the last, partial line is not delivered
    throw FileError(name_, 0, "",
                    "truncated gzip stream (unexpected end of file after line " + std::to_string(line_number_) + ")");
  if (begin_ == end_) return false;
  std::size_t len = end_ - begin_;  // a last line without "\n"
  if (buffer_[end_ - 1] == '\r') --len;
  *line = std::string_view(buffer_.data() + begin_, len);
  begin_ = scanned_ = end_;
  ++line_number_;
  return true;
}

LineWriter::LineWriter(const std::string& path) : name_(path == "-" ? "<stdout>" : path) {
  // "T": transparent (uncompressed) writing through the same interface.
  const char* mode = ends_with(path, ".gz") ? "wb6" : "wbT";
  if (path == "-") {
    const int fd = dup(STDOUT_FILENO);
    if (fd < 0) throw FileError(name_, 0, "", std::string("cannot write standard output: ") + std::strerror(errno));
    file_ = gzdopen(fd, "wbT");
    if (!file_) ::close(fd);
  } else {
    errno = 0;
    file_ = gzopen(path.c_str(), mode);
  }
  if (!file_)
    throw FileError(name_, 0, "",
                    std::string("cannot open for writing: ") + (errno ? std::strerror(errno) : "out of memory"));
  gzbuffer(file_, kGzBufferBytes);
}

LineWriter::~LineWriter() {
  if (file_) gzclose_w(file_);
}

void LineWriter::write(std::string_view text) {
  if (!file_) throw FileError(name_, 0, "", "write after close");
  if (text.empty()) return;
  const int n = gzwrite(file_, text.data(), static_cast<unsigned>(text.size()));
  if (n <= 0 || static_cast<std::size_t>(n) != text.size())
    throw FileError(name_, 0, "", "write failed: " + zlib_message(file_));
}

void LineWriter::flush() {
  if (!file_) return;
  if (gzflush(file_, Z_SYNC_FLUSH) != Z_OK) throw FileError(name_, 0, "", "write failed: " + zlib_message(file_));
}

void LineWriter::close() {
  if (!file_) return;
  gzFile f = file_;
  file_ = nullptr;
  errno = 0;
  const int rc = gzclose_w(f);
  if (rc != Z_OK)
    throw FileError(name_, 0, "",
                    std::string("write failed on close: ") +
                        (rc == Z_ERRNO && errno ? std::strerror(errno) : "zlib error " + std::to_string(rc)));
}

}  // namespace umbra::io
