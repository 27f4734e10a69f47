// Reading a whole file or stream into memory, so that every reader parses one contiguous buffer
// (fast, and lets the PLY reader check a header's element counts against the bytes present).
#pragma once

#include <istream>
#include <string>

namespace geoskel::detail {

/// The bytes of the file at `path`. Throws Error(kIo) when it cannot be opened or read, and
/// Error(kIo, "is a directory") for a directory.
std::string read_file_contents(const std::string& path);

/// The remaining bytes of `in`; `path` only names the source in errors. Throws Error(kIo).
std::string read_stream_contents(std::istream& in, const std::string& path);

}  // namespace geoskel::detail
