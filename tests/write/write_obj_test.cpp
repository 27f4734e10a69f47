// Tests for the OBJ skeleton writer.
#include <gtest/gtest.h>

#include "geoskel/version.hpp"
#include "geoskel/write.hpp"
#include "write/write_test_util.hpp"

namespace geoskel {
namespace {

TEST(WriteObj, ExactTextOfAChain) {
  const test::TempDir dir;
  write_skeleton(test::chain_skeleton(), dir.file("s.obj"));
  EXPECT_EQ(test::read_bytes(dir.file("s.obj")),
            std::string("# geoskel ") + kVersion +
                " skeletal curves (Verroust & Lazarus 1999)\n"
                "v 0 0 0\nv 1 0.5 -2\nv 1.5 1e-07 3\nl 1 2\nl 2 3\n");
}

TEST(WriteObj, ParametersInAComment) {
  const test::TempDir dir;
  write_skeleton(test::sample_result(), dir.file("s.obj"));
  EXPECT_NE(test::read_bytes(dir.file("s.obj")).find("\n# params neighbor_count=8 "),
            std::string::npos);
}

}  // namespace
}  // namespace geoskel
