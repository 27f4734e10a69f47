// Batch mode is quiet, so a run's notes (a scan's NaN points left out) go into its JSON line;
// and an input folder with an entry that cannot be read (a dangling link) still runs its other
// files, that entry failing alone.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_fixture.hpp"
#include "support/synthetic_shapes.hpp"

namespace fs = std::filesystem;

namespace {

class BatchNotes : public geoskel::test::CliTest {
 protected:
  static std::vector<std::string> cylinder_rows(std::size_t points) {
    geoskel::test::SampleOptions options;
    options.point_count = points;
    const geoskel::PointCloud cloud =
        geoskel::test::sample_tube_surface(geoskel::test::cylinder(6.0, 1.0), options);
    std::vector<std::string> rows;
    for (const auto& p : cloud.points) {
      std::ostringstream row;
      row.precision(17);
      row << p.x << " " << p.y << " " << p.z;
      rows.push_back(row.str());
    }
    return rows;
  }

  static std::string xyz(const std::vector<std::string>& rows) {
    std::string out;
    for (const std::string& row : rows) out += row + "\n";
    return out;
  }

  /// An ascii PCD of the rows and `nan_rows` points with no return (NaN coordinates).
  static std::string pcd_with_nans(const std::vector<std::string>& rows, std::size_t nan_rows) {
    const std::string count = std::to_string(rows.size() + nan_rows);
    std::string out =
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
        "COUNT 1 1 1\nWIDTH " +
        count + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + count + "\nDATA ascii\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      out += rows[i] + "\n";
      if (i < nan_rows) out += "nan nan nan\n";
    }
    return out;
  }

  std::vector<std::string> stdout_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(stdout_);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

TEST_F(BatchNotes, ARunsNotesGoIntoItsJsonLine) {
  const std::vector<std::string> rows = cylinder_rows(2000);
  write("clean.xyz", xyz(rows));
  write("scan.pcd", pcd_with_nans(rows, 3));
  EXPECT_EQ(run("extract " + path("clean.xyz") + " " + path("scan.pcd") + " --out-dir " +
                path("out") + " --threads 2"),
            0)
      << stderr_;
  const std::vector<std::string> lines = stdout_lines();
  ASSERT_EQ(lines.size(), 2u) << stdout_;
  EXPECT_EQ(lines[0].find("\"notes\""), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("\"notes\":[\"3 points with NaN coordinates (no return) left out\"]"),
            std::string::npos)
      << lines[1];
  EXPECT_NE(lines[1].find("\"points\":2000"), std::string::npos) << lines[1];
  // The batch's own summary line is all of stderr: the notes are not printed there.
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
}

TEST_F(BatchNotes, ADanglingLinkInAFolderFailsAloneAndTheOthersRun) {
  const std::vector<std::string> rows = cylinder_rows(2000);
  fs::create_directory(path("scans"));
  write("scans/a.xyz", xyz(rows));
  write("scans/c.xyz", xyz(rows));
  // Sorted last and first among the entries, whatever the file system's order.
  fs::create_symlink(path("gone/b.xyz"), path("scans/b.xyz"));
  fs::create_symlink(path("gone/z.xyz"), path("scans/z.xyz"));
  fs::create_symlink(path("gone/notes.txt.bak"), path("scans/notes.bak"));  // not a cloud
  EXPECT_EQ(run("extract " + path("scans") + " --out-dir " + path("out") + " --threads 2"), 1)
      << stderr_;
  const std::vector<std::string> lines = stdout_lines();
  ASSERT_EQ(lines.size(), 4u) << stdout_ << stderr_;
  const char* names[] = {"a", "b", "c", "z"};
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string input = path("scans/" + std::string(names[i]) + ".xyz");
    EXPECT_NE(lines[i].find("\"input\":\"" + input + "\""), std::string::npos) << lines[i];
    const bool dangling = i == 1 || i == 3;
    EXPECT_EQ(lines[i].find("\"error\":\"") != std::string::npos, dangling) << lines[i];
    if (dangling) {
      EXPECT_NE(lines[i].find(input), lines[i].rfind(input)) << lines[i];  // in the message too
    }
  }
  EXPECT_TRUE(fs::exists(path("out/a.swc")));
  EXPECT_TRUE(fs::exists(path("out/c.swc")));
  EXPECT_FALSE(fs::exists(path("out/b.swc")));
}

}  // namespace
