#pragma once

// The point count a file's header declares, read from its first bytes only, so that a cloud
// too large for the limits (--max-points, --max-memory) is refused before it is read.

#include <cstdint>
#include <optional>
#include <string>

#include "geoskel/read.hpp"

namespace geoskel {

/// The vertex count of a PLY header or the point count of a LAS header (the format from
/// options.format or the extension), when the file's size can hold that many points; nullopt
/// for other formats, unreadable files, malformed headers and counts the bytes cannot hold
/// (read_point_cloud then reports the problem). A hint for limits, never for allocation.
/// Never throws.
std::optional<std::uint64_t> header_point_count(const std::string& path,
                                                const ReadOptions& options = {});

}  // namespace geoskel
