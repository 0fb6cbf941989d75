// File helpers: atomic writes (temporary name, renamed when complete) and content hashes.
#pragma once
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace seaload {

// Writes `path` through `write`, into a temporary file beside it that is renamed over `path`
// only when `write` returns normally; on an exception nothing is left behind.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           bool binary = false);

// Reads a whole file; InputError naming the file when it cannot be read.
std::string read_file(const std::filesystem::path& path, bool binary = false);

// SHA-256 of a file's bytes, as 64 lower-case hex digits.
std::string sha256_of_file(const std::filesystem::path& path);
std::string sha256_of_bytes(const std::string& bytes);

// Lower-case extension without the dot ("gdf", "stl").
std::string lowercase_extension(const std::filesystem::path& path);

}  // namespace seaload
