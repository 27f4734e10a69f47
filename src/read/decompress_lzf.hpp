// LZF decompression, for PCD's binary_compressed data.
//
// Written here rather than linked: Debian's liblzf-dev would add a link dependency that every
// consumer of the installed static library then has to find, for a decoder of some thirty
// lines. The format (Marc Lehmann's liblzf, as PCL uses it) is: a control byte c; c < 32 starts
// a literal run of c + 1 bytes; otherwise length = c >> 5 (7 meaning "7 plus the next byte"),
// and a back-reference to ((c & 31) << 8) + next byte + 1 bytes before the output position,
// copying length + 2 bytes (overlapping copies repeat).
#pragma once

#include <cstddef>
#include <string_view>

namespace geoskel::detail {

/// Decompresses `in` into exactly `out_size` bytes at `out`. Returns false (never reads or
/// writes out of bounds) when the data is malformed or does not decompress to exactly
/// `out_size` bytes.
bool decompress_lzf(std::string_view in, char* out, std::size_t out_size);

}  // namespace geoskel::detail
