#pragma once

// --max-memory and --max-points of `geoskel extract`: sizes as a user writes them, the default
// share of the machine's memory, and the check made once the point count is known.

#include <cstddef>
#include <cstdint>
#include <string>

#include "geoskel/params.hpp"

namespace geoskel::cli {

/// "500M", "4G", "1.5T", "12345" (bytes), "64k": K, M, G, T are powers of 1024, any case, an
/// optional trailing "B" or "iB". Throws Error(kBadParams) otherwise, or for 0.
std::uint64_t parse_byte_size(const std::string& text);

/// "19 GB", "512 MB", "80 kB": 2 significant digits, powers of 1024, for messages.
std::string describe_bytes(std::uint64_t bytes);

/// 80 % of the physical memory (sysconf), or no limit where it cannot be read.
std::uint64_t default_max_memory();

/// Throws Error(kLimit, naming `path`) when `points` exceeds `max_points` (0: no limit) or the
/// estimated peak memory (estimate_memory.hpp) exceeds `max_memory`.
void check_limits(const std::string& path, std::size_t points, const Params& params,
                  std::uint64_t max_points, std::uint64_t max_memory);

}  // namespace geoskel::cli
