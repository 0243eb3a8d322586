// Map files on disk: atomic writing and validated reading (maps/README.md).
#include "io/map_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/error.hpp"
#include "io/map_format.hpp"

namespace umbra::io {
namespace {

using detail::map_format::ByteSource;

std::string errno_text(int err) { return std::strerror(err); }

/// A regular file read through stdio, its size taken when it is opened.
class FileSource : public ByteSource {
 public:
  /// Opened without blocking (a FIFO would wait for a writer) and checked to be a
  /// regular file before anything is read.
  explicit FileSource(const std::string& path) : path_(path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw FileError(path, 0, "", "cannot open: " + errno_text(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
      const int err = errno;
      ::close(fd);
      throw FileError(path, 0, "", "cannot stat: " + errno_text(err));
    }
    if (!S_ISREG(st.st_mode)) {  // O_NONBLOCK has no effect on a regular file
      ::close(fd);
      throw FileError(path, 0, "", S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file");
    }
    file_ = ::fdopen(fd, "rb");
    if (!file_) {
      const int err = errno;
      ::close(fd);
      throw FileError(path, 0, "", "cannot open: " + errno_text(err));
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~FileSource() override { std::fclose(file_); }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  void read(std::uint8_t* out, std::size_t n) override {
    if (std::fread(out, 1, n, file_) != n) {
      const bool error = std::ferror(file_) != 0;
      throw FileError(path_, 0, "", error ? "read failed at byte " + std::to_string(offset_) + ": " + errno_text(errno)
                                          : "the file shrank while it was read");
    }
    offset_ += n;
  }
  void seek(std::uint64_t offset) override {
    if (::fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0)
      throw FileError(path_, 0, "", "cannot seek to byte " + std::to_string(offset) + ": " + errno_text(errno));
    offset_ = offset;
  }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

Map assemble(MapInfo&& info, std::vector<MapFrame>&& frames, MapInfo* info_out) {
  Map map;
  map.georeferenced = info.georeferenced;
  map.origin = info.origin;
  map.mounting = info.mounting;
  map.frames = std::move(frames);
  map.provenance = info.provenance;
  if (info_out) *info_out = std::move(info);
  return map;
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

/// Creates a new file beside `path` (never an existing one): returns its name and fd.
int create_temporary(const std::string& path, std::string* tmp) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    *tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const int fd = ::open(tmp->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    if (errno != EEXIST)
      throw FileError(path, 0, "", "cannot create a temporary file in " + directory_of(path) + ": " + errno_text(errno));
  }
  throw FileError(path, 0, "", "cannot create a temporary file in " + directory_of(path) + ": all names taken");
}

void write_all(int fd, const std::vector<std::uint8_t>& bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t k = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) throw FileError(path, 0, "", "cannot write: " + errno_text(k < 0 ? errno : EIO));
    done += static_cast<std::size_t>(k);
  }
}

/// Writes the temporary file completely and durably; removes it on any failure.
void write_temporary(int fd, const std::string& tmp, const std::vector<std::uint8_t>& bytes, const std::string& path) {
  try {
    write_all(fd, bytes, path);
    if (::fsync(fd) != 0) throw FileError(path, 0, "", "cannot sync: " + errno_text(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw FileError(path, 0, "", "cannot write: " + errno_text(err));
  }
}

/// Makes the rename itself durable. File systems that cannot sync a directory say so
/// with EINVAL; that is not an error of the write.
void sync_directory(const std::string& dir, const std::string& path) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && err != EINVAL && err != ENOTSUP)
    throw FileError(path, 0, "", "written, but its directory could not be synced: " + errno_text(err));
}

void write_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::string tmp;
  const int fd = create_temporary(path, &tmp);
  write_temporary(fd, tmp, bytes, path);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw FileError(path, 0, "", "cannot replace: " + errno_text(err));
  }
  sync_directory(directory_of(path), path);
}

}  // namespace

Map decode_map(const std::vector<std::uint8_t>& bytes, const std::string& name, MapInfo* info) {
  detail::map_format::MemorySource source(bytes);
  std::vector<MapFrame> frames;
  MapInfo header = detail::map_format::decode(source, name, &frames);
  return assemble(std::move(header), std::move(frames), info);
}

void write_map(const std::string& path, const Map& map) { write_atomically(path, encode_map(map)); }

Map read_map(const std::string& path, MapInfo* info) {
  FileSource source(path);
  std::vector<MapFrame> frames;
  MapInfo header = detail::map_format::decode(source, path, &frames);
  return assemble(std::move(header), std::move(frames), info);
}

MapInfo read_map_info(const std::string& path) {
  FileSource source(path);
  return detail::map_format::decode(source, path, nullptr);
}

}  // namespace umbra::io
