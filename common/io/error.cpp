#include "io/error.hpp"

namespace umbra {
namespace {
std::string compose(const std::string& file, std::uint64_t line, const std::string& field,
                    const std::string& reason) {
  std::string m = file.empty() ? std::string("<input>") : file;
  if (line > 0) m += ":" + std::to_string(line);
  m += ": ";
  if (!field.empty()) m += field + ": ";
  return m + reason;
}
}  // namespace

InputError::InputError(std::string file, std::uint64_t line, std::string field, const std::string& reason)
    : std::runtime_error(compose(file, line, field, reason)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      reason_(reason) {}

}  // namespace umbra
