// LZF decompression through liblzf, whose decoder checks every read and write against the
// buffers' lengths (it returns 0 on malformed data or a full output buffer).
#include "read/decompress_lzf.hpp"

#include <liblzf/lzf.h>

#include <limits>

namespace geoskel::detail {

bool decompress_lzf(std::string_view in, char* out, std::size_t out_size) {
  constexpr std::size_t kMaxLength = std::numeric_limits<unsigned int>::max();
  if (in.size() > kMaxLength || out_size > kMaxLength) return false;  // liblzf's lengths
  if (out_size == 0) return in.empty();
  const unsigned int written = lzf_decompress(in.data(), static_cast<unsigned int>(in.size()), out,
                                              static_cast<unsigned int>(out_size));
  return written == out_size;
}

}  // namespace geoskel::detail
