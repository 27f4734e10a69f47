// How the viewer page carries data: little-endian binary arrays, zlib-compressed (the browser's
// DecompressionStream("deflate") inflates them) and base64-encoded, so that a million points
// cost about 16 MB of text instead of the 40 MB or more of JSON numbers.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace geoskel::detail {

/// Appends the four little-endian bytes of `value`.
void append_float32(std::string& bytes, float value);
void append_int32(std::string& bytes, std::int32_t value);

/// zlib stream (RFC 1950) of `bytes` at `level` (1 fastest .. 9 smallest).
std::string zlib_compress(std::string_view bytes, int level);

/// Standard base64 with padding.
std::string base64_encode(std::string_view bytes);

/// A JSON string literal that is also safe inside an HTML <script> element ('<', '>' and '&'
/// are escaped, so "</script>" in a file name cannot end it).
std::string json_string(std::string_view text);

/// The shortest text that reads back as `value`; JSON has no NaN or infinity: null.
std::string json_number(double value);

/// Text for HTML element content: '&', '<', '>' and '"' escaped.
std::string html_escape(std::string_view text);

}  // namespace geoskel::detail
