// `geoskel extract A B ... --out-dir DIR` and `geoskel extract FOLDER --out-dir DIR`: one
// skeleton per file with the bytes of a single run, one JSON line per file in input order,
// and a bad file that fails alone.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_fixture.hpp"
#include "support/synthetic_shapes.hpp"

namespace fs = std::filesystem;

namespace {

class BatchExtract : public geoskel::test::CliTest {
 protected:
  /// A capped cylinder of radius 1 and length `length`, as x y z text.
  static std::string cylinder_xyz(std::size_t points, double length) {
    geoskel::test::SampleOptions options;
    options.point_count = points;
    const geoskel::PointCloud cloud =
        geoskel::test::sample_tube_surface(geoskel::test::cylinder(length, 1.0), options);
    std::ostringstream out;
    out.precision(17);
    for (const auto& p : cloud.points) out << p.x << " " << p.y << " " << p.z << "\n";
    return out.str();
  }

  std::vector<std::string> stdout_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(stdout_);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  /// The value of a number field of one JSON line, -1 when absent.
  static long number_field(const std::string& line, const std::string& name) {
    const std::size_t at = line.find("\"" + name + "\":");
    if (at == std::string::npos) return -1;
    return std::stol(line.substr(at + name.size() + 3));
  }

  void write_clouds() {
    write("a.xyz", cylinder_xyz(2000, 6.0));
    write("b.xyz", cylinder_xyz(2500, 8.0));
    write("c.xyz", cylinder_xyz(3000, 10.0));
    write("broken.xyz", "0 0 0\n1 zero 0\n");
  }
};

TEST_F(BatchExtract, OneBadFileAmongGoodOnesFailsAlone) {
  write_clouds();
  const int status =
      run("extract " + path("a.xyz") + " " + path("broken.xyz") + " " + path("b.xyz") + " " +
          path("c.xyz") + " --out-dir " + path("out/sub") + " --threads 2");
  EXPECT_EQ(status, 1) << stderr_;
  const std::vector<std::string> lines = stdout_lines();
  ASSERT_EQ(lines.size(), 4u) << stdout_;
  const char* names[] = {"a", "broken", "b", "c"};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NE(lines[i].find("\"input\":\"" + path(std::string(names[i]) + ".xyz") + "\""),
              std::string::npos)
        << "line " << i << " out of input order: " << lines[i];
    EXPECT_NE(lines[i].find("\"output\":\"" + path("out/sub/" + std::string(names[i]) + ".swc")),
              std::string::npos)
        << lines[i];
  }
  EXPECT_NE(lines[1].find("\"error\":\""), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("broken.xyz: line 2"), std::string::npos) << lines[1];
  EXPECT_FALSE(fs::exists(path("out/sub/broken.swc")));
  const long points[] = {2000, -1, 2500, 3000};
  for (const std::size_t i : {0u, 2u, 3u}) {
    EXPECT_EQ(lines[i].find("error"), std::string::npos) << lines[i];
    EXPECT_EQ(number_field(lines[i], "points"), points[i]) << lines[i];
    EXPECT_GT(number_field(lines[i], "nodes"), 10) << lines[i];
    EXPECT_EQ(number_field(lines[i], "branch_nodes"), 0) << lines[i];
    EXPECT_NE(lines[i].find("\"seconds\":"), std::string::npos) << lines[i];
  }
  for (const auto& entry : fs::directory_iterator(path("out/sub"))) {
    EXPECT_EQ(entry.path().extension(), ".swc") << "left behind: " << entry.path();
  }
}

TEST_F(BatchExtract, OutputsAreByteIdenticalToSingleRuns) {
  write_clouds();
  ASSERT_EQ(run("extract " + path("a.xyz") + " " + path("b.xyz") + " " + path("c.xyz") +
                " --out-dir " + path("batch") + " --format-out json --threads 2 --jobs 2 -q"),
            0)
      << stderr_;
  EXPECT_TRUE(stderr_.empty()) << stderr_;
  for (const std::string name : {"a", "b", "c"}) {
    ASSERT_EQ(
        run("extract " + path(name + ".xyz") + " -o " + path(name + ".json") + " -q --threads 1"),
        0)
        << stderr_;
    const std::string single = slurp(path(name + ".json"));
    ASSERT_FALSE(single.empty());
    EXPECT_EQ(slurp(path("batch/" + name + ".json")), single) << name;
  }
}

TEST_F(BatchExtract, AFolderIsItsCloudFilesSorted) {
  fs::create_directories(path("clouds"));
  write("clouds/b.xyz", cylinder_xyz(2000, 6.0));
  write("clouds/a.xyz", cylinder_xyz(2000, 8.0));
  write("clouds/notes.md", "not a cloud\n");
  EXPECT_EQ(run("extract " + path("clouds") + " --out-dir " + path("out") + " --format-out ply"), 0)
      << stderr_;
  const std::vector<std::string> lines = stdout_lines();
  ASSERT_EQ(lines.size(), 2u) << stdout_;
  EXPECT_NE(lines[0].find("a.xyz"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("b.xyz"), std::string::npos) << lines[1];
  EXPECT_TRUE(fs::exists(path("out/a.ply")));
  EXPECT_TRUE(fs::exists(path("out/b.ply")));
  EXPECT_NE(stderr_.find("2 files, 2 ok, 0 failed"), std::string::npos) << stderr_;
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
}

TEST_F(BatchExtract, TwoInputsWithOneOutputNameDoNotOverwriteEachOther) {
  fs::create_directories(path("x"));
  write("a.xyz", cylinder_xyz(2000, 6.0));
  write("x/a.xyz", cylinder_xyz(2000, 8.0));
  EXPECT_EQ(run("extract " + path("a.xyz") + " " + path("x/a.xyz") + " --out-dir " + path("out")),
            1);
  const std::vector<std::string> lines = stdout_lines();
  ASSERT_EQ(lines.size(), 2u) << stdout_;
  EXPECT_EQ(lines[0].find("error"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("\"error\":"), std::string::npos) << lines[1];
  ASSERT_EQ(run("extract " + path("a.xyz") + " -o " + path("single.swc") + " -q"), 0);
  EXPECT_EQ(slurp(path("out/a.swc")), slurp(path("single.swc")));
}

TEST_F(BatchExtract, UsageErrorsExitWithTwo) {
  write_clouds();
  const std::string two = path("a.xyz") + " " + path("b.xyz");
  EXPECT_EQ(run("extract " + two), 2);
  EXPECT_NE(stderr_.find("--out-dir"), std::string::npos) << stderr_;
  EXPECT_EQ(run("extract " + two + " -o " + path("x.swc")), 2);
  EXPECT_EQ(run("extract " + two + " --out-dir " + path("o") + " -o " + path("x.swc")), 2);
  EXPECT_EQ(run("extract " + two + " --out-dir " + path("o") + " --labels " + path("l.ply")), 2);
  EXPECT_EQ(run("extract " + two + " --out-dir " + path("o") + " --format-out vrml"), 2);
  EXPECT_EQ(run("extract " + path("a.xyz") + " -o " + path("x.swc") + " --format-out json"), 2);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_FALSE(fs::exists(path("o")));
  EXPECT_EQ(run("extract " + path("a.xyz")), 2);
  EXPECT_NE(stderr_.find("--output is required"), std::string::npos) << stderr_;
}

TEST_F(BatchExtract, AllGoodExitsZeroAndAnEmptyFolderFails) {
  write("a.xyz", cylinder_xyz(2000, 6.0));
  EXPECT_EQ(run("extract " + path("a.xyz") + " --out-dir " + path("out") + " -q"), 0) << stderr_;
  EXPECT_EQ(stdout_lines().size(), 1u);
  EXPECT_TRUE(fs::exists(path("out/a.swc")));
  fs::create_directories(path("empty"));
  EXPECT_EQ(run("extract " + path("empty") + " --out-dir " + path("out2")), 1);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find("no point-cloud files"), std::string::npos) << stderr_;
}

}  // namespace
