// The limits and safety of `geoskel extract`: --max-memory, --max-points and --voxel, no
// progress line off a terminal, no file left by an interrupted run, never the input
// overwritten by any output.

#include "cli/cli_test_fixture.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "support/synthetic_shapes.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace {

class ExtractLimits : public geoskel::test::CliTest {
 protected:
  /// A cylinder of `points` points as binary little-endian PLY (float32), at `name`.
  void write_cylinder_ply(const std::string& name, std::size_t points) const {
    geoskel::test::SampleOptions options;
    options.point_count = points;
    const geoskel::PointCloud cloud =
        geoskel::test::sample_tube_surface(geoskel::test::cylinder(20.0, 1.0), options);
    std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                        std::to_string(cloud.size()) +
                        "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const auto& p : cloud.points) {
      for (const double v : {p.x, p.y, p.z}) {
        const auto f = static_cast<float>(v);
        char raw[4];
        std::memcpy(raw, &f, 4);
        bytes.append(raw, 4);
      }
    }
    write(name, bytes);
  }

  /// Nothing but `keep` in the folder: no output and no temporary file.
  void expect_only(const std::vector<std::string>& keep) const {
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      bool kept = false;
      for (const std::string& k : keep) kept = kept || name == k;
      EXPECT_TRUE(kept) << "left behind: " << name;
    }
  }
};

TEST_F(ExtractLimits, MaxMemorySaysWhatItWouldNeed) {
  write_cylinder_ply("tube.ply", 20000);
  EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc") + " --max-memory 10M"), 1);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find("tube.ply: 20,000 points need about "), std::string::npos) << stderr_;
  EXPECT_NE(stderr_.find("over --max-memory 10 MB"), std::string::npos) << stderr_;
  EXPECT_NE(stderr_.find("--voxel"), std::string::npos) << stderr_;
  EXPECT_FALSE(fs::exists(path("out.swc")));
  EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc") + " --max-memory 1G -q"),
            0)
      << stderr_;
}

TEST_F(ExtractLimits, APlyHeaderIsCheckedBeforeTheBodyIsRead) {
  // 20,000 valid vertices, then a face element the file does not hold: the reader would fail
  // on it, so the limit's message shows the count was checked from the header first.
  write_cylinder_ply("tube.ply", 20000);
  std::string bytes = slurp(path("tube.ply"));
  bytes.insert(bytes.find("end_header"),
               "element face 1000\nproperty list uchar int vertex_indices\n");
  write("tube.ply", bytes);
  EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc") + " --max-points 5000"),
            1);
  EXPECT_NE(stderr_.find("20,000 points, over --max-points 5,000"), std::string::npos) << stderr_;
  EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc")), 1);
  EXPECT_EQ(stderr_.find("--max-points"), std::string::npos) << stderr_;
  // A header claiming far more vertices than the bytes hold is the reader's to report.
  write("liar.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float "
        "x\nproperty float y\nproperty float z\nend_header\n");
  EXPECT_EQ(run("extract " + path("liar.ply") + " -o " + path("out.swc") + " --max-points 5"), 1);
  EXPECT_EQ(stderr_.find("--max-points"), std::string::npos) << stderr_;
}

TEST_F(ExtractLimits, MaxPointsAndVoxel) {
  write_cylinder_ply("tube.ply", 20000);
  EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc") + " --max-points 5000"),
            1);
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find("20,000 points, over --max-points 5,000"), std::string::npos) << stderr_;
  EXPECT_FALSE(fs::exists(path("out.swc")));
  // Voxels of 0.25 on a tube of radius 1 and length 20 keep about 2,000 points; every input
  // point still has a label.
  EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc") +
                " --max-points 5000 --voxel 0.25 --labels " + path("labels.ply")),
            0)
      << stderr_;
  EXPECT_NE(stderr_.find("kept "), std::string::npos) << stderr_;
  EXPECT_NE(slurp(path("labels.ply")).find("element vertex 20000\n"), std::string::npos);
}

TEST_F(ExtractLimits, BadSizesAreUsageErrors) {
  write_cylinder_ply("tube.ply", 2000);
  for (const char* bad : {"--max-memory 12X", "--max-memory -3", "--max-memory G", "--voxel -1"}) {
    EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc") + " " + bad), 2) << bad;
    EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  }
}

TEST_F(ExtractLimits, NoProgressLineWhenStderrIsNotATerminal) {
  // Long enough (over a second) that a terminal would get the progress line.
  write_cylinder_ply("tube.ply", 150000);
  EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc")), 0) << stderr_;
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_EQ(stderr_.find('\r'), std::string::npos) << stderr_;
  EXPECT_EQ(stderr_.find("\033["), std::string::npos) << stderr_;
  EXPECT_EQ(stderr_.find("sections "), std::string::npos) << stderr_;
}

TEST_F(ExtractLimits, SigtermLeavesNoFileBehind) {
  // Large enough to be still running when killed after 0.7 s: 300k points came to finish
  // within that time in a Release build.
  write_cylinder_ply("big.ply", 1000000);
  const std::string cli = GEOSKEL_CLI_PATH;
  const std::string input = path("big.ply"), output = path("out.swc"), labels = path("l.ply");
  std::vector<std::string> args = {cli, "extract", input, "-o", output, "--labels", labels, "-q"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, cli.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const bool by_signal = WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM;
  const bool by_status = WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGTERM;
  EXPECT_TRUE(by_signal || by_status) << "status " << status;
  expect_only({"big.ply"});
}

TEST_F(ExtractLimits, NoOutputOverwritesTheInput) {
  write_cylinder_ply("tube.ply", 3000);
  const std::string original = slurp(path("tube.ply"));
  for (const std::string option : {"--tubes", "--branches", "--view", "--labels"}) {
    EXPECT_EQ(run("extract " + path("tube.ply") + " -o " + path("out.swc") + " " + option + " " +
                  path("tube.ply")),
              2)
        << option;
    EXPECT_NE(stderr_.find("refusing to overwrite the input"), std::string::npos) << stderr_;
    EXPECT_EQ(slurp(path("tube.ply")), original) << option;
    EXPECT_FALSE(fs::exists(path("out.swc"))) << option;
  }
  // A batch whose output folder is the input folder, in the input's format.
  EXPECT_EQ(
      run("extract " + path("tube.ply") + " --out-dir " + dir_.string() + " --format-out ply"), 1);
  EXPECT_NE(stdout_.find("refusing to overwrite an input file"), std::string::npos) << stdout_;
  EXPECT_EQ(slurp(path("tube.ply")), original);
}

}  // namespace
