// PNG encoding with zlib: the signature, IHDR, one IDAT of the zlib-compressed scanlines (filter
// type 0 on every row) and IEND, each chunk with its CRC-32 (zlib's crc32). The format is
// simple; deflate is zlib's. Not libpng: its write path wants a FILE* or setjmp-based error
// callbacks, while the picture must go through write_file_atomically as one buffer, and the
// four chunks of an 8-bit RGB image are a few lines on top of zlib, which the viewer page links
// anyway.
#include <cstdint>
#include <string>
#include <string_view>

#include <zlib.h>

#include "geoskel/error.hpp"
#include "geoskel/render.hpp"
#include "view/page_payload.hpp"

namespace geoskel {
namespace {

void append_big_endian(std::string& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((value >> shift) & 0xffu);
}

void append_chunk(std::string& out, std::string_view type, std::string_view data) {
  append_big_endian(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type);
  out.append(data);
  const auto* bytes = reinterpret_cast<const Bytef*>(out.data() + start);
  append_big_endian(
      out, static_cast<std::uint32_t>(crc32(0L, bytes, static_cast<uInt>(out.size() - start))));
}

}  // namespace

std::string encode_png(const RgbImage& image) {
  const std::size_t row = 3 * static_cast<std::size_t>(image.width);
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != row * static_cast<std::size_t>(image.height))
    throw Error(ErrorKind::kBadParams, "the image's pixel buffer does not match its size");
  std::string scanlines;
  scanlines.reserve((row + 1) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    scanlines += '\0';  // filter type: none
    scanlines.append(reinterpret_cast<const char*>(image.rgb.data()) + y * row, row);
  }
  std::string header;
  append_big_endian(header, static_cast<std::uint32_t>(image.width));
  append_big_endian(header, static_cast<std::uint32_t>(image.height));
  header +=
      std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, no filter, no interlace
  std::string out = "\x89PNG\r\n\x1a\n";
  append_chunk(out, "IHDR", header);
  append_chunk(out, "IDAT", detail::zlib_compress(scanlines, 9));
  append_chunk(out, "IEND", {});
  return out;
}

}  // namespace geoskel
