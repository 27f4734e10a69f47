// Tests for read_skeleton: the choice of reader by extension, file-level errors, and the
// reference skeletons of the shared data set.
#include <gtest/gtest.h>

#include <random>

#include "geoskel/read.hpp"
#include "read/skeleton_test_util.hpp"

namespace geoskel {
namespace {

using test::catch_error;

TEST(ReadSkeleton, DispatchesByExtension) {
  const test::TempDir dir;
  EXPECT_EQ(test::read_skeleton_text(dir, "a.SWC", "1 0 0 0 0 1 -1\n").size(), 1u);
  EXPECT_EQ(test::read_skeleton_text(dir, "a.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n").size(), 2u);
  EXPECT_EQ(
      test::read_skeleton_text(dir, "a.Json", R"({"nodes":[{"id":1,"x":0,"y":0,"z":0}]})").size(),
      1u);
  EXPECT_EQ(test::read_skeleton_text(dir, "a.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n0 0 0\n")
                .size(),
            1u);
}

TEST(ReadSkeleton, UnknownExtension) {
  const auto error = catch_error([] { read_skeleton("tree.vtk"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kFormat);
  EXPECT_EQ(error->message(),
            "unknown skeleton extension '.vtk' (expected .swc, .json, .obj, .ply)");
}

TEST(ReadSkeleton, MissingEmptyAndDirectory) {
  const test::TempDir dir;
  auto error = catch_error([&] { read_skeleton(dir.file("absent.swc")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kIo);
  error = test::read_skeleton_error(dir, "empty.swc", "");
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(), "empty file");
  std::filesystem::create_directory(dir.path() / "d.obj");
  error = catch_error([&] { read_skeleton(dir.file("d.obj")); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->message(), "is a directory");
}

// Corrupted skeleton files must give an Error, never a crash or a hang.
TEST(ReadSkeleton, MutatedInputsOnlyThrowError) {
  const test::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> seeds = {
      {"m.swc", "# c\n1 0 0 0 0 1 -1\n2 0 1 0 0 1 1\n3 0 2 0 0 1 2\n4 0 2 1 0 1 2\n"},
      {"m.json",
       R"({"nodes":[{"id":1,"x":0,"y":0,"z":0,"radius":1,"level":0},)"
       R"({"id":2,"x":1,"y":0,"z":0,"radius":1,"level":1}],"edges":[[1,2]],"params":{"a":"b"}})"},
      {"m.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3\nl 4 5\nl -1 -2\n"},
      {"m.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
       "property double z\nproperty double radius\nelement edge 2\nproperty int vertex1\n"
       "property int vertex2\nend_header\n0 0 0 1\n1 0 0 1\n2 0 0 1\n0 1\n1 2\n"},
  };
  std::mt19937 random(777);
  const std::string alphabet = "0123456789-+.e ,[]{}:\"\n#vlx/";
  for (const auto& [name, seed] : seeds) {
    for (int trial = 0; trial < 150; ++trial) {
      std::string text = seed;
      const int edits = 1 + static_cast<int>(random() % 3);
      for (int k = 0; k < edits; ++k)
        text[random() % text.size()] = alphabet[random() % alphabet.size()];
      if (trial % 10 == 0) text.resize(random() % text.size() + 1);
      test::write_bytes(dir.file(name), text);
      try {
        const Skeleton skeleton = read_skeleton(dir.file(name));
        test::expect_parents_first(skeleton);
      } catch (const Error&) {
      }
    }
  }
}

// TreePointCloud ground truth: one polyline per branch, whose first vertex repeats a vertex of
// its parent branch. Merged, they make one tree.
TEST(ReadSkeleton, TreePointCloudGroundTruthIsOneTree) {
  bool any = false;
  for (const std::string name : {"tree_small_0", "tree_medium_0", "tree_large_0"}) {
    const std::string path = test::shared_data("trees/" + name + ".skel.obj");
    if (path.empty()) continue;
    any = true;
    const Skeleton skeleton = read_skeleton(path);
    EXPECT_EQ(test::root_count(skeleton), 1u) << name;
    test::expect_parents_first(skeleton);
    if (name == "tree_small_0") {
      EXPECT_EQ(skeleton.size(), 276u);  // 318 v lines, 42 repeats
    }
  }
  if (!any) GTEST_SKIP() << "shared data not found (GEOSKEL_SHARED_DATA_DIR)";
}

TEST(ReadSkeleton, ReferenceCenterlines) {
  const std::string aorta = test::shared_data("vessels/aorta-centerline.obj");
  if (aorta.empty()) GTEST_SKIP() << "shared data not found (GEOSKEL_SHARED_DATA_DIR)";
  // Two vmtk polylines, inlet to each iliac outlet, sharing the trunk: merged, one tree.
  const Skeleton skeleton = read_skeleton(aorta);
  EXPECT_EQ(skeleton.size(), 346u);  // 409 v lines, 63 exact repeats
  EXPECT_EQ(test::root_count(skeleton), 1u);
  test::expect_parents_first(skeleton);

  const std::string tree = test::shared_data("trees/Tree_1.skel.obj");
  if (tree.empty()) return;
  const Skeleton qsm = read_skeleton(tree);
  EXPECT_EQ(qsm.size(), 2272u);
  EXPECT_EQ(test::root_count(qsm), 1u);
}

}  // namespace
}  // namespace geoskel
