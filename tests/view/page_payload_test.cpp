#include "view/page_payload.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <string>

namespace geoskel::detail {
namespace {

std::string inflate(const std::string& compressed, std::size_t size) {
  std::string out(size, '\0');
  uLongf length = static_cast<uLongf>(size);
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &length,
                       reinterpret_cast<const Bytef*>(compressed.data()),
                       static_cast<uLong>(compressed.size())),
            Z_OK);
  out.resize(length);
  return out;
}

TEST(PagePayload, Base64MatchesTheRfcVectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\xff\x00\xfe", 3)), "/wD+");
}

TEST(PagePayload, ZlibRoundTripsAndIsAZlibStream) {
  std::string bytes;
  for (int i = 0; i < 10000; ++i) append_float32(bytes, static_cast<float>(i) * 0.25f);
  const std::string compressed = zlib_compress(bytes, 1);
  ASSERT_GE(compressed.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(compressed[0]) & 0x0f, 8);  // deflate, as the browser wants
  EXPECT_EQ(inflate(compressed, bytes.size()), bytes);
}

TEST(PagePayload, NumbersAreLittleEndian) {
  std::string bytes;
  append_int32(bytes, -2);
  append_float32(bytes, 1.0f);
  EXPECT_EQ(bytes, std::string("\xfe\xff\xff\xff\x00\x00\x80\x3f", 8));
}

TEST(PagePayload, JsonStringsCannotCloseTheScriptElement) {
  const std::string text = json_string("a\"b\\c</script><!--&\n");
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_EQ(text.find('>'), std::string::npos);
  EXPECT_EQ(text, "\"a\\\"b\\\\c\\u003c/script\\u003e\\u003c!--\\u0026\\u000a\"");
  EXPECT_EQ(json_number(0.1), "0.1");
  EXPECT_EQ(json_number(1.0 / 0.0), "null");
  EXPECT_EQ(html_escape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
}

}  // namespace
}  // namespace geoskel::detail
