// Tests for decompress_lzf: literal runs, short and long back-references, overlapping copies,
// and malformed input (references before the start, overlong output, truncated input).
#include "read/decompress_lzf.hpp"

#include <gtest/gtest.h>

#include <string>

namespace geoskel::detail {
namespace {

std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out += static_cast<char>(v);
  return out;
}

bool decompress(const std::string& in, std::string& out) {
  return decompress_lzf(in, out.data(), out.size());
}

TEST(DecompressLzf, LiteralRun) {
  std::string out(3, '\0');
  ASSERT_TRUE(decompress(bytes({2, 'a', 'b', 'c'}), out));
  EXPECT_EQ(out, "abc");
}

TEST(DecompressLzf, ShortBackReference) {
  // "abc", then 6 bytes from 3 back: control (6 - 2) << 5, offset byte 3 - 1.
  std::string out(9, '\0');
  ASSERT_TRUE(decompress(bytes({2, 'a', 'b', 'c', 4 << 5, 2}), out));
  EXPECT_EQ(out, "abcabcabc");
}

TEST(DecompressLzf, LongBackReferenceOverlapping) {
  // "x", then 20 bytes from 1 back: length 20 - 2 = 18 = 7 + 11.
  std::string out(21, '\0');
  ASSERT_TRUE(decompress(bytes({0, 'x', 7 << 5, 11, 0}), out));
  EXPECT_EQ(out, std::string(21, 'x'));
}

TEST(DecompressLzf, FarBackReference) {
  // 300 literal bytes (ten runs of 30), then 3 bytes from 300 back: offset 299 = 1 * 256 + 43.
  std::string in, expected;
  for (int run = 0; run < 10; ++run) {
    in += static_cast<char>(29);
    for (int i = 0; i < 30; ++i) {
      const char c = static_cast<char>('A' + (run * 30 + i) % 26);
      in += c;
      expected += c;
    }
  }
  in += bytes({(1 << 5) | 1, 43});
  expected += expected.substr(0, 3);
  std::string out(expected.size(), '\0');
  ASSERT_TRUE(decompress(in, out));
  EXPECT_EQ(out, expected);
}

TEST(DecompressLzf, RefusesMalformedData) {
  std::string out(8, '\0');
  EXPECT_FALSE(decompress(bytes({4 << 5, 0}), out));               // reference before the start
  EXPECT_FALSE(decompress(bytes({2, 'a', 'b'}), out));             // literal run cut short
  EXPECT_FALSE(decompress(bytes({0, 'a', 7 << 5}), out));          // long length byte missing
  EXPECT_FALSE(decompress(bytes({0, 'a', 1 << 5}), out));          // offset byte missing
  EXPECT_FALSE(decompress(bytes({0, 'a', 7 << 5, 200, 0}), out));  // more than out holds
  EXPECT_FALSE(decompress(bytes({1, 'a', 'b'}), out));             // fewer bytes than expected
  std::string small(2, '\0');
  EXPECT_FALSE(decompress(bytes({2, 'a', 'b', 'c'}), small));  // literal longer than out
}

}  // namespace
}  // namespace geoskel::detail
