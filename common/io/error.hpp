#pragma once
// Typed exceptions thrown at the I/O boundary. Each names the file, the line (0 when
// not meaningful) and, where there is one, the field or key that was wrong. Programs
// catch them in app::run_main and exit 2 with the one-line message.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace umbra {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::uint64_t line, std::string field, const std::string& reason);
  const std::string& file() const { return file_; }
  std::uint64_t line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::uint64_t line_;
  std::string field_;
  std::string reason_;
};

/// A log, pose file or other text input that does not parse.
class ParseError : public InputError {
 public:
  using InputError::InputError;
};

/// A configuration key that is unknown, malformed or out of range.
class ConfigError : public InputError {
 public:
  using InputError::InputError;
};

/// A map file that is missing, truncated, corrupted or of another version.
class MapFormatError : public InputError {
 public:
  using InputError::InputError;
};

/// A file that cannot be opened, read or written.
class FileError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace umbra
