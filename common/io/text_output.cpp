#include "io/text_output.hpp"

#include <cerrno>
#include <cstring>

#include "io/error.hpp"

namespace umbra::io {

TextOutput::TextOutput(const std::string& path, bool line_buffered)
    : path_(path == "-" ? "<stdout>" : path), line_buffered_(line_buffered) {
  if (path == "-") {
    file_ = stdout;
    return;
  }
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw FileError(path, 0, "", std::string("cannot open for writing: ") + std::strerror(errno));
  owns_ = true;
}

TextOutput::~TextOutput() {
  try {
    close();
  } catch (const FileError&) {  // destructors must not throw; close() reports
  }
}

void TextOutput::write(const std::string& text) {
  if (!file_) throw FileError(path_, 0, "", "write after close");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || (line_buffered_ && std::fflush(file_) != 0))
    throw FileError(path_, 0, "", std::string("write failed: ") + std::strerror(errno));
}

void TextOutput::close() {
  if (!file_) return;
  std::FILE* f = file_;
  file_ = nullptr;
  if ((owns_ ? std::fclose(f) : std::fflush(f)) != 0)
    throw FileError(path_, 0, "", std::string("write failed on close: ") + std::strerror(errno));
}

}  // namespace umbra::io
