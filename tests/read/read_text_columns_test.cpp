// Tests for the text reader's column choice: --columns by name or index, names taken from the
// header row (any case, CloudCompare's "//X"), and the errors for columns that are not there.
#include <gtest/gtest.h>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::catch_error;

PointCloud parse(const std::string& text, const std::string& columns = {}) {
  ReadOptions options;
  options.format = CloudFormat::kText;
  options.columns = columns;
  return parse_point_cloud(text, options, "mem.csv");
}

std::optional<Error> parse_error(const std::string& text, const std::string& columns = {}) {
  return catch_error([&] { parse(text, columns); });
}

const std::vector<Vec3> kTwo = {{1, 2, 3}, {4, 5, 6}};

void expect_points(const PointCloud& cloud, const std::vector<Vec3>& expected = kTwo) {
  ASSERT_EQ(cloud.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(cloud.points[i], expected[i]) << i;
}

TEST(ReadTextColumns, HeaderNamesChooseTheColumns) {
  expect_points(parse("id,intensity,x,y,z\n7,9,1,2,3\n8,9,4,5,6\n"));
  expect_points(parse("Z Y X\n3 2 1\n6 5 4\n"));
  expect_points(parse("//X,Y,Z,R,G,B\n1,2,3,255,0,0\n4,5,6,0,255,0\n"));
  expect_points(parse("# exported\n//intensity,X,Y,Z\n0,1,2,3\n0,4,5,6\n"));
}

TEST(ReadTextColumns, HeaderWithoutXyzNamesTakesTheFirstThree) {
  expect_points(parse("a,b,c,d\n1,2,3,0\n4,5,6,0\n"));
  // A comment that is not a header row changes nothing.
  expect_points(parse("// written by a scanner\n1 2 3 9\n4 5 6 9\n"));
}

TEST(ReadTextColumns, ByName) {
  expect_points(parse("px,py,pz,x\n1,2,3,99\n4,5,6,99\n", "px,py,pz"));
  expect_points(parse("PX PY PZ\n1 2 3\n4 5 6\n", "px, py, pz"));
}

TEST(ReadTextColumns, ByIndex) {
  expect_points(parse("9 3 1 2\n9 6 4 5\n", "2,3,1"));
  expect_points(parse("x,y,z,a,b,c\n0,0,0,1,2,3\n0,0,0,4,5,6\n", "3,4,5"));
}

void expect_error(const std::string& text, const std::string& columns, ErrorKind kind,
                  const std::string& message, std::int64_t line = 0) {
  const auto error = parse_error(text, columns);
  ASSERT_TRUE(error) << message;
  EXPECT_EQ(error->kind(), kind);
  EXPECT_EQ(error->message(), message);
  EXPECT_EQ(error->line(), line);
}

TEST(ReadTextColumns, Errors) {
  expect_error("a,b,c\n1,2,3\n", "x,y,z", ErrorKind::kFormat, "no column 'x' in the header row");
  expect_error("1,2,3\n", "x,y,z", ErrorKind::kFormat,
               "columns are given by name but the file has no header row");
  expect_error("1 2 3\n4 5\n", "0,1,2", ErrorKind::kFormat, "expected at least 3 numbers (x y z)",
               2);
  expect_error("1 2 3\n", "0,1,5", ErrorKind::kFormat, "expected at least 6 columns", 1);
  expect_error("1 2 3\n", "0,1", ErrorKind::kBadParams,
               "columns must be three names or indices (x,y,z or 0,1,2), got '0,1'");
  expect_error("1 2 3\n", "0,y,2", ErrorKind::kBadParams,
               "columns must be all names or all 0-based indices, got '0,y,2'");
}

TEST(ReadTextColumns, ColumnsAreForTextOnly) {
  ReadOptions options;
  options.format = CloudFormat::kPly;
  options.columns = "0,1,2";
  const auto error = catch_error([&] { parse_point_cloud("ply\n", options, "mem.ply"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kBadParams);
}

}  // namespace
}  // namespace geoskel
