// The command line's formats: standard input and output ("-" with --format / --format-out),
// --columns, --branches, the .vtk/.vtp/.csv outputs, and the note on PCD points left out.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli/cli_test_fixture.hpp"
#include "support/synthetic_shapes.hpp"

namespace fs = std::filesystem;

namespace {

class ExtractFormats : public geoskel::test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();  // the temporary folder
    geoskel::test::SampleOptions options;
    options.point_count = 3000;
    cloud_ = geoskel::test::sample_tube_surface(geoskel::test::cylinder(8.0, 1.0), options);
    std::ostringstream csv;
    csv.precision(17);
    csv << "id,X,Y,Z\n";
    for (std::size_t i = 0; i < cloud_.size(); ++i)
      csv << i << "," << cloud_.points[i].x << "," << cloud_.points[i].y << ","
          << cloud_.points[i].z << "\n";
    write("tube.csv", csv.str());
  }

  geoskel::PointCloud cloud_;
};

TEST_F(ExtractFormats, StandardInputToStandardOutputMatchesTheFiles) {
  ASSERT_EQ(run("extract " + path("tube.csv") + " -o " + path("file.swc") + " -q"), 0) << stderr_;
  ASSERT_EQ(run("extract - --format csv -o - --format-out swc -q < " + path("tube.csv")), 0)
      << stderr_;
  EXPECT_EQ(stdout_, slurp(path("file.swc")));
  EXPECT_TRUE(stderr_.empty()) << stderr_;
  EXPECT_FALSE(fs::exists(path("-")));
}

TEST_F(ExtractFormats, StreamOptionsAreChecked) {
  EXPECT_EQ(run("extract - -o " + path("out.swc") + " < " + path("tube.csv")), 2);
  EXPECT_NE(stderr_.find("needs --format"), std::string::npos) << stderr_;
  EXPECT_EQ(run("extract " + path("tube.csv") + " -o -"), 2);
  EXPECT_NE(stderr_.find("needs --format-out"), std::string::npos) << stderr_;
  EXPECT_EQ(run("extract " + path("tube.csv") + " -o " + path("out.swc") + " --format-out vtk"), 2);
  EXPECT_EQ(run("extract " + path("tube.csv") + " -o - --format-out dxf"), 2);
  EXPECT_EQ(run("extract - --format e57 -o - --format-out swc < " + path("tube.csv")), 2);
  EXPECT_NE(stderr_.find("unknown point cloud format 'e57'"), std::string::npos) << stderr_;
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_FALSE(fs::exists(path("out.swc")));
}

TEST_F(ExtractFormats, ColumnsBranchesAndTheNewWriters) {
  for (const char* ext : {".vtk", ".vtp", ".csv"}) {
    EXPECT_EQ(run("extract " + path("tube.csv") + " -o " + path(std::string("out") + ext) +
                  " -q --columns 1,2,3"),
              0)
        << ext << stderr_;
    EXPECT_TRUE(fs::exists(path(std::string("out") + ext))) << ext;
  }
  EXPECT_EQ(run("extract " + path("tube.csv") + " -o " + path("a.swc") + " -q --columns x,y,z " +
                "--branches " + path("b.json")),
            0)
      << stderr_;
  const std::string branches = slurp(path("b.json"));
  EXPECT_NE(branches.find("\"branches\":["), std::string::npos);
  EXPECT_NE(branches.find("\"mean_radius\":"), std::string::npos);
  // Columns that are not there: one line naming the file, no output.
  EXPECT_EQ(run("extract " + path("tube.csv") + " -o " + path("c.swc") + " --columns u,v,w"), 1);
  EXPECT_NE(stderr_.find("tube.csv: no column 'u' in the header row"), std::string::npos)
      << stderr_;
  EXPECT_FALSE(fs::exists(path("c.swc")));
}

TEST_F(ExtractFormats, PcdNaNPointsAreNoted) {
  std::ostringstream pcd;
  pcd.precision(17);
  pcd << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH " << cloud_.size() + 2
      << "\nHEIGHT 1\nPOINTS " << cloud_.size() + 2 << "\nDATA ascii\nnan nan nan\n";
  for (const auto& p : cloud_.points) pcd << p.x << " " << p.y << " " << p.z << "\n";
  pcd << "nan nan nan\n";
  write("tube.pcd", pcd.str());
  ASSERT_EQ(run("extract " + path("tube.pcd") + " -o " + path("out.swc")), 0) << stderr_;
  EXPECT_NE(stderr_.find("tube.pcd: 2 points with NaN coordinates (no return) left out"),
            std::string::npos)
      << stderr_;
}

}  // namespace
