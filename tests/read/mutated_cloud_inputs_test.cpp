// Every reader added for PCD, LAS, OFF and STL on damaged input: each truncation and many random
// byte changes of a valid file either read or throw geoskel::Error, never crash (run under
// ASan/UBSan in CI) or throw anything else.
#include <gtest/gtest.h>

#include <random>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::append_binary;

std::string pcd_binary() {
  std::string out =
      "VERSION 0.7\nFIELDS x y z i\nSIZE 4 8 2 1\nTYPE F F I U\nCOUNT 1 1 1 2\nWIDTH 4\nHEIGHT 1\n"
      "POINTS 4\nDATA binary\n";
  for (int p = 0; p < 4; ++p) {
    append_binary<float>(out, 1.5f * static_cast<float>(p));
    append_binary<double>(out, -2.0 * p);
    append_binary<std::int16_t>(out, static_cast<std::int16_t>(p));
    append_binary<std::uint8_t>(out, 7);
    append_binary<std::uint8_t>(out, 8);
  }
  return out;
}

std::string pcd_compressed() {
  std::string raw;
  for (int axis = 0; axis < 3; ++axis)
    for (int p = 0; p < 4; ++p) append_binary<float>(raw, static_cast<float>(axis * 10 + p));
  std::string out =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 4\n"
      "DATA binary_compressed\n";
  append_binary<std::uint32_t>(out, static_cast<std::uint32_t>(raw.size() + 2));
  append_binary<std::uint32_t>(out, static_cast<std::uint32_t>(raw.size()));
  out += static_cast<char>(31);  // a literal run of 32 bytes, then one of 16
  out += raw.substr(0, 32);
  out += static_cast<char>(15);
  out += raw.substr(32);
  return out;
}

std::string las() {
  std::string out = "LASF";
  out.resize(24, '\0');
  out += static_cast<char>(1);
  out += static_cast<char>(4);
  out.resize(94, '\0');
  append_binary<std::uint16_t>(out, 375);
  append_binary<std::uint32_t>(out, 375);
  append_binary<std::uint32_t>(out, 0);
  out += static_cast<char>(6);
  append_binary<std::uint16_t>(out, 30);
  append_binary<std::uint32_t>(out, 0);
  out.resize(131, '\0');
  for (double s : {0.01, 0.01, 0.01, 0.0, 0.0, 0.0}) append_binary<double>(out, s);
  out.resize(247, '\0');
  append_binary<std::uint64_t>(out, 3);
  out.resize(375, '\0');
  for (int p = 0; p < 3; ++p) {
    std::string record;
    for (int axis = 0; axis < 3; ++axis) append_binary<std::int32_t>(record, p * 100 + axis);
    record.resize(30, '\0');
    out += record;
  }
  return out;
}

std::string stl_binary() {
  std::string out(80, ' ');
  append_binary<std::uint32_t>(out, 2);
  for (int t = 0; t < 2; ++t) {
    for (int v = 0; v < 12; ++v) append_binary<float>(out, static_cast<float>((t + v) % 5));
    append_binary<std::uint16_t>(out, 0);
  }
  return out;
}

void expect_only_errors(const std::string& valid, CloudFormat format) {
  ReadOptions options;
  options.format = format;
  const auto read = [&](const std::string& data) {
    try {
      parse_point_cloud(data, options, "mutated");
    } catch (const Error&) {
    }
  };
  ASSERT_NO_THROW(parse_point_cloud(valid, options, "valid"));
  for (std::size_t size = 0; size < valid.size(); ++size) read(valid.substr(0, size));
  std::mt19937 random(7);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string data = valid;
    const int changes = 1 + static_cast<int>(random() % 4);
    for (int c = 0; c < changes; ++c)
      data[random() % data.size()] = static_cast<char>(random() & 0xff);
    read(data);
  }
}

TEST(MutatedCloudInputs, PcdBinary) { expect_only_errors(pcd_binary(), CloudFormat::kPcd); }
TEST(MutatedCloudInputs, PcdCompressed) { expect_only_errors(pcd_compressed(), CloudFormat::kPcd); }
TEST(MutatedCloudInputs, Las) { expect_only_errors(las(), CloudFormat::kLas); }
TEST(MutatedCloudInputs, StlBinary) { expect_only_errors(stl_binary(), CloudFormat::kStl); }
TEST(MutatedCloudInputs, OffAndText) {
  expect_only_errors("COFF\n3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n",
                     CloudFormat::kOff);
  expect_only_errors("//X,Y,Z,I\n1,2,3,4\n5,6,7,8\n", CloudFormat::kText);
}

}  // namespace
}  // namespace geoskel
