#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "io/error.hpp"

namespace umbra::io {
namespace {

std::string errno_text(int err) { return std::strerror(err); }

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

}  // namespace

void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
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

}  // namespace umbra::io
