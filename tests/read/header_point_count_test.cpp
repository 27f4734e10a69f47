// The declared point count of PLY and LAS headers, trusted only where the file can hold it.

#include "geoskel/header_point_count.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace geoskel {
namespace {

std::string temp_file(const std::string& name, const std::string& bytes) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("geoskel_count_" + std::to_string(::getpid()) + "_" + name))
                               .string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

template <class T>
void put(std::string& bytes, std::size_t at, T value) {
  std::memcpy(bytes.data() + at, &value, sizeof value);  // little-endian host, as CI
}

std::string las_file(std::uint32_t declared, std::size_t records) {
  std::string bytes(227 + 20 * records, '\0');
  std::memcpy(bytes.data(), "LASF", 4);
  bytes[24] = 1;
  bytes[25] = 2;
  put<std::uint16_t>(bytes, 94, 227);
  put<std::uint32_t>(bytes, 96, 227);
  put<std::uint16_t>(bytes, 105, 20);
  put<std::uint32_t>(bytes, 107, declared);
  return bytes;
}

TEST(HeaderPointCount, PlyCountWhereTheBytesHoldIt) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
      "float z\nend_header\n";
  const std::string good = temp_file("good.ply", header + "0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_EQ(header_point_count(good), std::optional<std::uint64_t>(3));
  const std::string liar =
      temp_file("liar.ply",
                "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty "
                "float x\nproperty float y\nproperty float z\nend_header\n");
  EXPECT_FALSE(header_point_count(liar));
  const std::string broken = temp_file("broken.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_FALSE(header_point_count(broken));
  for (const std::string& path : {good, liar, broken}) std::filesystem::remove(path);
}

TEST(HeaderPointCount, LasCountWhereTheBytesHoldIt) {
  const std::string good = temp_file("good.las", las_file(3, 3));
  EXPECT_EQ(header_point_count(good), std::optional<std::uint64_t>(3));
  const std::string liar = temp_file("liar.las", las_file(1000, 3));
  EXPECT_FALSE(header_point_count(liar));
  for (const std::string& path : {good, liar}) std::filesystem::remove(path);
}

TEST(HeaderPointCount, NothingForOtherFormatsOrMissingFiles) {
  const std::string text = temp_file("cloud.xyz", "0 0 0\n1 1 1\n");
  EXPECT_FALSE(header_point_count(text));
  EXPECT_FALSE(header_point_count("/nonexistent/cloud.ply"));
  std::filesystem::remove(text);
}

}  // namespace
}  // namespace geoskel
