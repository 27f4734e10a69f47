// `geoskel tubes`, `geoskel stats` and extract's --tubes and fit score, as a user runs them.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli/cli_test_fixture.hpp"
#include "support/synthetic_shapes.hpp"

namespace fs = std::filesystem;

namespace {

class MeasureCommands : public geoskel::test::CliTest {
 protected:
  /// A Y: a stem of length 2, two arms of two edges of length 5 at atan(3/4) from it.
  void write_y_swc() {
    write("y.swc",
          "1 0 0 0 0 0.5 -1\n2 0 0 0 1 0.5 1\n3 0 0 0 2 0.5 2\n"
          "4 0 0 3 6 0.4 3\n5 0 0 6 10 0.4 4\n6 0 0 -3 6 0.3 3\n7 0 0 -6 10 0.3 6\n");
  }
};

TEST_F(MeasureCommands, TubesWritesEachFormat) {
  write_y_swc();
  for (const std::string name : {"t.obj", "t.ply", "t.stl"}) {
    EXPECT_EQ(run("tubes " + path("y.swc") + " -o " + path(name) + " --sides 8"), 0) << stderr_;
    EXPECT_GT(fs::file_size(path(name)), 100u) << name;
    EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
    EXPECT_NE(stderr_.find("triangles"), std::string::npos) << stderr_;
  }
}

TEST_F(MeasureCommands, TubesRefusesBadArguments) {
  write_y_swc();
  EXPECT_EQ(run("tubes " + path("y.swc") + " -o " + path("t.vtk")), 2);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_EQ(run("tubes " + path("y.swc") + " -o " + path("t.obj") + " --sides 2"), 2);
  EXPECT_EQ(run("tubes " + path("missing.swc") + " -o " + path("t.obj")), 1);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_FALSE(fs::exists(path("t.obj")));
  EXPECT_FALSE(fs::exists(path("t.vtk")));
  EXPECT_EQ(run("tubes " + path("y.swc") + " -o " + path("t.obj") + " --sides 5000"), 2);
  // A skeleton may be .obj or .ply too: the mesh must not replace it.
  ASSERT_EQ(run("stats " + path("y.swc")), 0);
  std::filesystem::copy_file(path("y.swc"), path("y.obj"));
  EXPECT_EQ(run("tubes " + path("y.obj") + " -o " + path("y.obj")), 2);
  EXPECT_NE(stderr_.find("overwrite"), std::string::npos) << stderr_;
}

TEST_F(MeasureCommands, StatsPrintsTablesOrJson) {
  write_y_swc();
  EXPECT_EQ(run("stats " + path("y.swc")), 0) << stderr_;
  EXPECT_NE(stdout_.find("total length       22.0000"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("branches           3"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("tortuosity"), std::string::npos) << stdout_;
  EXPECT_NE(stdout_.find("murray"), std::string::npos) << stdout_;
  EXPECT_EQ(run("stats " + path("y.swc") + " --json"), 0) << stderr_;
  EXPECT_EQ(stdout_.rfind("{\"total_length\":22,\"branch_count\":3,\"branch_node_count\":1,", 0),
            0u)
      << stdout_;
  EXPECT_NE(stdout_.find("\"angle_to_parent\":36.869"), std::string::npos) << stdout_;
  EXPECT_EQ(run("stats " + path("missing.swc")), 1);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
}

TEST_F(MeasureCommands, ExtractWritesTubesAndReportsTheFit) {
  geoskel::test::SampleOptions options;
  options.point_count = 4000;
  const geoskel::PointCloud cloud =
      geoskel::test::sample_tube_surface(geoskel::test::cylinder(8.0, 1.0), options);
  std::ostringstream xyz;
  xyz.precision(17);
  for (const auto& p : cloud.points) xyz << p.x << " " << p.y << " " << p.z << "\n";
  write("tube.xyz", xyz.str());
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("s.json") + " --tubes " +
                path("t.stl") + " --labels " + path("l.ply")),
            0)
      << stderr_;
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find(", fit median 0.0"), std::string::npos) << stderr_;
  EXPECT_NE(stderr_.find("% beyond 0.5r"), std::string::npos) << stderr_;
  EXPECT_TRUE(fs::exists(path("t.stl")));
  const std::string json = slurp(path("s.json"));
  EXPECT_NE(json.find("\n\"fit\":{\"unit\":\"r\",\"median\":"), std::string::npos);
  EXPECT_NE(json.find("\n\"stats\":{\"total_length\":"), std::string::npos);
  EXPECT_NE(slurp(path("l.ply")).find("property float fit_distance\n"), std::string::npos);

  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("n.swc") + " --no-fit"), 0);
  EXPECT_EQ(stderr_.find("fit median"), std::string::npos) << stderr_;

  // A bad mesh path is a usage error, found before any work, and leaves nothing.
  EXPECT_EQ(
      run("extract " + path("tube.xyz") + " -o " + path("x.swc") + " --tubes " + path("t.vtk")), 2);
  EXPECT_FALSE(fs::exists(path("x.swc")));
  // An unwritable mesh path fails after the skeleton was written: both are gone.
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("y.swc") + " --tubes " +
                path("no/such/dir/t.obj")),
            1);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_FALSE(fs::exists(path("y.swc")));
}

}  // namespace
