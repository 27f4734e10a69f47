// LZF decompression, for PCD's binary_compressed data (PCL compresses with Marc Lehmann's
// liblzf; Debian's liblzf-dev decodes it).
#pragma once

#include <cstddef>
#include <string_view>

namespace geoskel::detail {

/// Decompresses `in` into exactly `out_size` bytes at `out`. Returns false (never reads or
/// writes out of bounds) when the data is malformed or does not decompress to exactly
/// `out_size` bytes.
bool decompress_lzf(std::string_view in, char* out, std::size_t out_size);

}  // namespace geoskel::detail
