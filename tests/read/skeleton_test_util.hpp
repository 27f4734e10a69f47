// Checks shared by the skeleton reader and writer tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "geoskel/read.hpp"
#include "read/io_test_util.hpp"

namespace geoskel::test {

/// The Skeleton invariant: every parent is -1 or an earlier node.
inline void expect_parents_first(const Skeleton& skeleton) {
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    EXPECT_TRUE(parent == -1 || (parent >= 0 && static_cast<std::size_t>(parent) < i))
        << "node " << i << " has parent " << parent;
  }
}

inline std::size_t root_count(const Skeleton& skeleton) {
  std::size_t roots = 0;
  for (const SkeletonNode& node : skeleton.nodes)
    if (node.parent < 0) ++roots;
  return roots;
}

/// Writes `text` to `name` in `dir` and reads it back as a skeleton.
inline Skeleton read_skeleton_text(const TempDir& dir, const std::string& name,
                                   const std::string& text) {
  write_bytes(dir.file(name), text);
  return read_skeleton(dir.file(name));
}

/// The Error read_skeleton throws for `text` saved as `name`.
inline std::optional<Error> read_skeleton_error(const TempDir& dir, const std::string& name,
                                                const std::string& text) {
  write_bytes(dir.file(name), text);
  return catch_error([&] { read_skeleton(dir.file(name)); });
}

}  // namespace geoskel::test
