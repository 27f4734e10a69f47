#include <gtest/gtest.h>
#include <zlib.h>

#include <string>

#include "geoskel/error.hpp"
#include "geoskel/render.hpp"

namespace geoskel {
namespace {

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

TEST(EncodePng, WritesValidChunksAndThePixels) {
  RgbImage image;
  image.width = 3;
  image.height = 2;
  image.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 40, 50, 60, 70, 80, 90};
  const std::string png = encode_png(image);
  ASSERT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  std::size_t at = 8;
  std::string idat;
  std::vector<std::string> types;
  while (at < png.size()) {
    const std::uint32_t length = big_endian(png, at);
    const std::string type = png.substr(at + 4, 4);
    const std::string data = png.substr(at + 8, length);
    const auto crc = crc32(crc32(0L, reinterpret_cast<const Bytef*>(type.data()), 4),
                           reinterpret_cast<const Bytef*>(data.data()), length);
    EXPECT_EQ(big_endian(png, at + 8 + length), crc) << type;
    if (type == "IHDR") {
      EXPECT_EQ(big_endian(data, 0), 3u);
      EXPECT_EQ(big_endian(data, 4), 2u);
      EXPECT_EQ(data.substr(8), std::string("\x08\x02\x00\x00\x00", 5));
    }
    if (type == "IDAT") idat += data;
    types.push_back(type);
    at += 12 + length;
  }
  EXPECT_EQ(types, (std::vector<std::string>{"IHDR", "IDAT", "IEND"}));
  std::string raw(2 * 10, '\0');
  uLongf size = static_cast<uLongf>(raw.size());
  ASSERT_EQ(
      uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                 reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())),
      Z_OK);
  ASSERT_EQ(size, 20u);
  EXPECT_EQ(raw[0], '\0');
  EXPECT_EQ(static_cast<unsigned char>(raw[1]), 255);
  EXPECT_EQ(static_cast<unsigned char>(raw[11 + 8]), 90);
}

TEST(EncodePng, RejectsABufferOfTheWrongSize) {
  RgbImage image;
  image.width = 2;
  image.height = 2;
  image.rgb.assign(11, 0);
  EXPECT_THROW(encode_png(image), Error);
}

}  // namespace
}  // namespace geoskel
