#pragma once
// Replacing a file so that no reader ever sees half of it and a crash or kill mid-write
// never damages the file that was there: write a new file beside it, fsync, rename over
// the target, fsync the directory. Used for maps and pictures.
#include <cstdint>
#include <string>
#include <vector>

namespace umbra::io {

/// Throws FileError naming `path`; on failure the temporary file is removed and a
/// previous file at `path` is left as it was.
void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace umbra::io
