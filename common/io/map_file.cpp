// Map files on disk: atomic writing and validated reading (maps/README.md).
#include "io/map_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/atomic_file.hpp"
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
  map.self_check = info.self_check;
  map.drives = info.drive_labels;
  map.fixes = info.fixes;
  map.visitors = info.visitors;
  map.links = info.links;
  map.fix_nodes = info.fix_nodes;
  if (info_out) *info_out = std::move(info);
  return map;
}

}  // namespace

Map decode_map(const std::vector<std::uint8_t>& bytes, const std::string& name, MapInfo* info) {
  detail::map_format::MemorySource source(bytes);
  std::vector<MapFrame> frames;
  MapInfo header = detail::map_format::decode(source, name, &frames);
  return assemble(std::move(header), std::move(frames), info);
}

void write_map(const std::string& path, const Map& map) { write_file_atomically(path, encode_map(map)); }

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
