// The command line as a user runs it: exit status, the one line on stderr, and no output file
// left behind on failure.

#include "cli/cli_test_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "support/synthetic_shapes.hpp"

namespace fs = std::filesystem;

namespace {

class ExtractCommand : public geoskel::test::CliTest {
 protected:
  /// A failing run: status 1 (or `expected`), one stderr line naming `named`, no output.
  void expect_clean_failure(const std::string& args, const std::string& named, int expected = 1) {
    const int status = run("extract " + args);
    EXPECT_EQ(status, expected) << stderr_;
    EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
    EXPECT_NE(stderr_.find(named), std::string::npos) << stderr_;
    EXPECT_FALSE(fs::exists(path("out.swc"))) << args;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
          << "temporary file left: " << entry.path();
    }
  }

  std::string cylinder_xyz(std::size_t points, bool planar = false) const {
    geoskel::test::SampleOptions options;
    options.point_count = points;
    if (planar) {
      options.slice_spacing =
          geoskel::test::planar_scan_spacing(geoskel::test::cylinder(8.0, 1.0), options, 10.0);
    }
    const geoskel::PointCloud cloud =
        geoskel::test::sample_tube_surface(geoskel::test::cylinder(8.0, 1.0), options);
    std::ostringstream out;
    out.precision(17);
    for (const auto& p : cloud.points) out << p.x << " " << p.y << " " << p.z << "\n";
    return out.str();
  }
};

TEST_F(ExtractCommand, WritesTheSkeletonAndASummaryLine) {
  write("tube.xyz", cylinder_xyz(4000));
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("out.swc") + " --labels " +
                path("labels.ply")),
            0)
      << stderr_;
  EXPECT_TRUE(fs::exists(path("out.swc")));
  EXPECT_TRUE(fs::exists(path("labels.ply")));
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find("4000 points"), std::string::npos) << stderr_;
  EXPECT_NE(stderr_.find("n="), std::string::npos) << stderr_;
  EXPECT_NE(stderr_.find("branch nodes"), std::string::npos) << stderr_;
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("quiet.json") + " --quiet"), 0);
  EXPECT_TRUE(stderr_.empty()) << stderr_;
}

TEST_F(ExtractCommand, EveryOutputFormatAndOptionRuns) {
  write("tube.xyz", cylinder_xyz(3000));
  for (const char* ext : {".swc", ".json", ".ply", ".obj"}) {
    EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path(std::string("out") + ext) + " -q"),
              0)
        << ext << stderr_;
  }
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("a.swc") +
                " -q --neighbors 8 --levels 40 --alpha 0.05 --beta 0.9 --source lowest-z "
                "--sections radius --cut-factor 2.5 --threads 1"),
            0)
      << stderr_;
  EXPECT_EQ(
      run("extract " + path("tube.xyz") + " -o " + path("b.swc") + " -q --source 0,0,-1 --paper"),
      0)
      << stderr_;
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("c.swc") + " -q --source 17"), 0)
      << stderr_;
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("d.json") + " -q --smooth 0.5"), 0)
      << stderr_;
  EXPECT_NE(slurp(path("d.json")).find("\"smooth_spacing\""), std::string::npos);
}

TEST_F(ExtractCommand, OutputBytesDoNotDependOnThreads) {
  write("tube.xyz", cylinder_xyz(6000));
  ASSERT_EQ(run("extract " + path("tube.xyz") + " -o " + path("one.json") + " -q --threads 1"), 0);
  ASSERT_EQ(run("extract " + path("tube.xyz") + " -o " + path("two.json") + " -q --threads 2"), 0);
  ASSERT_EQ(run("extract " + path("tube.xyz") + " -o " + path("again.json") + " -q --threads 2"),
            0);
  EXPECT_EQ(slurp(path("one.json")), slurp(path("two.json")));
  EXPECT_EQ(slurp(path("two.json")), slurp(path("again.json")));
}

TEST_F(ExtractCommand, HelpAndVersion) {
  EXPECT_EQ(run("--help"), 0);
  EXPECT_EQ(run("--version"), 0);
  EXPECT_EQ(run("extract --help"), 0);
  EXPECT_EQ(run(""), 2);
  EXPECT_EQ(run("extract"), 2);
  EXPECT_EQ(run("frobnicate"), 2);
}

TEST_F(ExtractCommand, UsageErrorsExitWithTwo) {
  write("tube.xyz", cylinder_xyz(500));
  expect_clean_failure(path("tube.xyz") + " -o " + path("out.swc") + " --alpha 2", "alpha", 2);
  expect_clean_failure(path("tube.xyz") + " -o " + path("out.swc") + " --source nowhere", "nowhere",
                       2);
  expect_clean_failure(path("tube.xyz") + " -o " + path("out.swc") + " --sections magic", "magic",
                       2);
  expect_clean_failure(path("tube.xyz") + " -o " + path("out.swc") + " --levels x", "levels", 2);
  expect_clean_failure(path("tube.xyz") + " -o " + path("out.swc") + " --smooth -1", "smooth", 2);
  expect_clean_failure(
      path("tube.xyz") + " -o " + path("out.swc") + " --branches " + path("out.swc"), "two outputs",
      2);
  expect_clean_failure(path("tube.xyz") + " -o " + path("out.vrml"), "out.vrml", 2);
  expect_clean_failure(path("tube.xyz") + " -o " + path("tube.xyz"), "tube.xyz", 2);
}

TEST_F(ExtractCommand, MissingFileAndDirectory) {
  expect_clean_failure(path("absent.xyz") + " -o " + path("out.swc"), "absent.xyz");
  fs::create_directories(path("folder.xyz"));
  expect_clean_failure(path("folder.xyz") + " -o " + path("out.swc"), "folder.xyz");
}

TEST_F(ExtractCommand, BadFilesFailCleanly) {
  write("empty.xyz", "");
  expect_clean_failure(path("empty.xyz") + " -o " + path("out.swc"), "empty.xyz");
  write("cloud.vrml", "1 2 3\n");
  expect_clean_failure(path("cloud.vrml") + " -o " + path("out.swc"), "cloud.vrml");
  write("nan.xyz", "0 0 0\n1 0 0\nnan 1 0\n0 0 1\n");
  expect_clean_failure(path("nan.xyz") + " -o " + path("out.swc"), "nan.xyz");
  write("inf.xyz", "0 0 0\n1 0 0\n0 inf 0\n0 0 1\n");
  expect_clean_failure(path("inf.xyz") + " -o " + path("out.swc"), "inf.xyz");
  write("text.xyz", "0 0 0\n1 zero 0\n");
  expect_clean_failure(path("text.xyz") + " -o " + path("out.swc"), "text.xyz");
  write("same.xyz", "1 1 1\n1 1 1\n1 1 1\n1 1 1\n");
  expect_clean_failure(path("same.xyz") + " -o " + path("out.swc"), "same.xyz");
  write("few.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  expect_clean_failure(path("few.xyz") + " -o " + path("out.swc") + " --neighbors 5", "few.xyz");
}

TEST_F(ExtractCommand, BrokenPlyFilesFailCleanly) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  write("truncated.ply", header + std::string(12 * 40, '\0'));
  expect_clean_failure(path("truncated.ply") + " -o " + path("out.swc"), "truncated.ply");
  const std::string lying =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  write("lying.ply", lying + std::string(12 * 10, '\0'));
  expect_clean_failure(path("lying.ply") + " -o " + path("out.swc"), "lying.ply");
  write("notply.ply", "this is not a ply file\n");
  expect_clean_failure(path("notply.ply") + " -o " + path("out.swc"), "notply.ply");
}

TEST_F(ExtractCommand, UnwritableOutputLeavesNothing) {
  write("tube.xyz", cylinder_xyz(2000));
  const int status = run("extract " + path("tube.xyz") + " -o " + path("missing_dir/out.swc"));
  EXPECT_EQ(status, 1) << stderr_;
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find("out.swc"), std::string::npos) << stderr_;
  // A labels file that cannot be written takes the skeleton down with it.
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("out.swc") + " --labels " +
                path("missing_dir/labels.ply")),
            1);
  EXPECT_FALSE(fs::exists(path("out.swc")));
}

TEST_F(ExtractCommand, SeparateCloudsAreReported) {
  std::string both = cylinder_xyz(3000);
  std::istringstream in(cylinder_xyz(3000));
  std::ostringstream shifted;
  shifted.precision(17);
  double x = 0, y = 0, z = 0;
  while (in >> x >> y >> z) shifted << x + 100.0 << " " << y << " " << z << "\n";
  write("two.xyz", both + shifted.str());
  EXPECT_EQ(run("extract " + path("two.xyz") + " -o " + path("out.swc")), 0) << stderr_;
  EXPECT_NE(stderr_.find("2 connected components"), std::string::npos) << stderr_;
  std::ifstream swc(path("out.swc"));
  std::string line;
  int roots = 0;
  while (std::getline(swc, line)) {
    if (!line.empty() && line[0] != '#' && line.size() > 3 &&
        line.substr(line.size() - 3) == " -1") {
      ++roots;
    }
  }
  EXPECT_EQ(roots, 2);
}

TEST_F(ExtractCommand, APlanarScanIsReportedWithItsPlanes) {
  write("slices.xyz", cylinder_xyz(6000, true));
  EXPECT_EQ(run("extract " + path("slices.xyz") + " -o " + path("out.json")), 0) << stderr_;
  EXPECT_NE(stderr_.find("a planar scan of "), std::string::npos) << stderr_;
  std::ifstream json(path("out.json"));
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"planes\":"), std::string::npos);
  write("tube.xyz", cylinder_xyz(6000));
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -o " + path("even.json")), 0) << stderr_;
  EXPECT_EQ(stderr_.find("planar scan"), std::string::npos) << stderr_;
}

}  // namespace
