#pragma once
// printf-style formatting into a std::string, for the programs' summaries.
#include <cstdint>
#include <string>

namespace umbra::app {

/// Formats like printf; output longer than 1023 characters is cut there.
std::string format(const char* format, ...) __attribute__((format(printf, 1, 2)));

/// For %llu with the fixed-width counters.
inline unsigned long long ull(std::uint64_t v) { return static_cast<unsigned long long>(v); }

}  // namespace umbra::app
