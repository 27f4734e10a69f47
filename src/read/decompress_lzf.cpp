// LZF decompression with every read and write bounds-checked (see decompress_lzf.hpp for why
// it is written here and for the format).
#include "read/decompress_lzf.hpp"

#include <cstring>

namespace geoskel::detail {

bool decompress_lzf(std::string_view in, char* out, std::size_t out_size) {
  const auto* input = reinterpret_cast<const unsigned char*>(in.data());
  std::size_t ip = 0;
  std::size_t op = 0;
  while (ip < in.size()) {
    const unsigned control = input[ip++];
    if (control < 32) {
      const std::size_t run = control + 1;
      if (run > in.size() - ip || run > out_size - op) return false;
      std::memcpy(out + op, input + ip, run);
      ip += run;
      op += run;
      continue;
    }
    std::size_t length = control >> 5;
    if (length == 7) {
      if (ip >= in.size()) return false;
      length += input[ip++];
    }
    if (ip >= in.size()) return false;
    const std::size_t back = ((std::size_t{control} & 31) << 8) + input[ip++] + 1;
    length += 2;
    if (back > op || length > out_size - op) return false;
    // Byte by byte: the source may overlap what is being written (a run of one repeated byte).
    for (std::size_t i = 0; i < length; ++i, ++op) out[op] = out[op - back];
  }
  return op == out_size;
}

}  // namespace geoskel::detail
