// Tests for read_xyz: separators, extra columns, comments, header lines, line endings, and the
// errors with their line numbers.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::catch_error;

PointCloud parse(const std::string& text) {
  std::istringstream in(text);
  return read_xyz(in, "mem.xyz");
}

std::optional<Error> parse_error(const std::string& text) {
  return catch_error([&] { parse(text); });
}

const std::vector<Vec3> kTwo = {{1, 2, 3}, {-4.5, 5e-3, 6e10}};

void expect_points(const PointCloud& cloud, const std::vector<Vec3>& expected = kTwo) {
  ASSERT_EQ(cloud.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(cloud.points[i], expected[i]) << i;
}

TEST(ReadXyz, Spaces) { expect_points(parse("1 2 3\n-4.5 5e-3 6e10\n")); }

TEST(ReadXyz, TabsCommasSemicolonsAndRuns) {
  expect_points(parse("1\t2\t3\n-4.5,5e-3,6e10\n"));
  expect_points(parse("1;2;3\n  -4.5 ,\t 5e-3 ;  +6e10  \n"));
}

TEST(ReadXyz, ExtraColumnsIgnored) {
  expect_points(parse("1 2 3 255 0 0\n-4.5 5e-3 6e10 label text\n"));
}

TEST(ReadXyz, CommentsAndBlankLines) {
  expect_points(
      parse("# a comment\n\n   \n// another\n1 2 3\n  # indented comment\n\n"
            "-4.5 5e-3 6e10"));
}

TEST(ReadXyz, HeaderLineSkipped) {
  expect_points(parse("x,y,z\n1,2,3\n-4.5,5e-3,6e10\n"));
  expect_points(parse("# exported\nX Y Z intensity\n1 2 3 9\n-4.5 5e-3 6e10 9\n"));
}

TEST(ReadXyz, OnlyTheFirstLineMayBeAHeader) {
  const auto error = parse_error("x y z\n1 2 3\nx y z\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->line(), 3);
  EXPECT_EQ(error->message(), "not a number: 'x'");
}

TEST(ReadXyz, CrLf) { expect_points(parse("x y z\r\n1 2 3\r\n\r\n-4.5 5e-3 6e10\r\n")); }

TEST(ReadXyz, EmptyInputGivesEmptyCloud) {
  EXPECT_TRUE(parse("").empty());
  EXPECT_TRUE(parse("# nothing\n\n").empty());
}

TEST(ReadXyz, TooFewNumbers) {
  const auto error = parse_error("1 2 3\n\n4 5\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->line(), 3);
  EXPECT_EQ(error->message(), "expected at least 3 numbers (x y z)");
  EXPECT_EQ(std::string(error->what()), "mem.xyz: line 3: expected at least 3 numbers (x y z)");
}

TEST(ReadXyz, NotANumber) {
  const auto error = parse_error("1 2 3\n4 abc 6\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->line(), 2);
  EXPECT_EQ(error->message(), "not a number: 'abc'");
  EXPECT_TRUE(parse_error("1 2 3\n4 5 6x\n"));
  EXPECT_TRUE(parse_error("1 2 3\n4 0x5 6\n"));
}

TEST(ReadXyz, NonFinite) {
  for (const std::string bad : {"nan", "inf", "-inf", "NaN", "infinity"}) {
    const auto error = parse_error("1 2 3\n4 " + bad + " 6\n");
    ASSERT_TRUE(error) << bad;
    EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry) << bad;
    EXPECT_EQ(error->line(), 2);
    EXPECT_EQ(error->message(), "non-finite coordinate");
  }
  // A NaN on the first line is a number, not a header.
  const auto error = parse_error("nan 2 3\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
}

TEST(ReadXyz, OutOfRange) {
  const auto error = parse_error("1 2 1e999\n");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadGeometry);
  EXPECT_EQ(error->line(), 1);
}

TEST(ReadXyz, ReadsRealTreeFiles) {
  const std::vector<std::pair<std::string, std::size_t>> counts = {
      {"trees/tree1.xyz", 11855},
      {"trees/tree7.xyz", 15130},
      {"trees/Tree_1_point_cloud.xyz", 20198}};
  bool any = false;
  for (const auto& [name, count] : counts) {
    const std::string path = test::shared_data(name);
    if (path.empty()) continue;
    any = true;
    std::ifstream in(path, std::ios::binary);
    EXPECT_EQ(read_xyz(in, path).size(), count) << name;
  }
  if (!any) GTEST_SKIP() << "shared data not found (GEOSKEL_SHARED_DATA_DIR)";
}

}  // namespace
}  // namespace geoskel
