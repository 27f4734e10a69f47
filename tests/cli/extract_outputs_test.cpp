// `geoskel extract` with several outputs is all or nothing: a run that fails at any output
// leaves every file of the same names as it was (and no new file, no temporary), and a run
// that succeeds replaces them all.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cli/cli_test_fixture.hpp"
#include "support/synthetic_shapes.hpp"

namespace fs = std::filesystem;

namespace {

class ExtractOutputs : public geoskel::test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    geoskel::test::SampleOptions options;
    options.point_count = 2000;
    const geoskel::PointCloud cloud =
        geoskel::test::sample_tube_surface(geoskel::test::cylinder(8.0, 1.0), options);
    std::ostringstream out;
    out.precision(17);
    for (const auto& p : cloud.points) out << p.x << " " << p.y << " " << p.z << "\n";
    write("tube.xyz", out.str());
  }

  const std::vector<std::string> kOutputs = {"out.swc", "labels.ply", "tubes.obj", "branches.json"};

  /// Every output named, and the stage pictures in `stages`.
  std::string all_outputs(const std::string& stages) const {
    return "extract " + path("tube.xyz") + " -q -o " + path("out.swc") + " --labels " +
           path("labels.ply") + " --tubes " + path("tubes.obj") + " --branches " +
           path("branches.json") + " --stages " + path(stages);
  }

  void write_old_outputs() const {
    for (const std::string& name : kOutputs) write(name, "old " + name);
  }

  void expect_no_temporary() const {
    for (const auto& entry : fs::recursive_directory_iterator(dir_))
      EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos)
          << "temporary file left: " << entry.path();
  }
};

TEST_F(ExtractOutputs, AFailureAtTheLastOutputLeavesTheEarlierFilesAsTheyWere) {
  write_old_outputs();
  write("blocked", "a file where the stage pictures' folder should go");
  EXPECT_EQ(run(all_outputs("blocked")), 1) << stderr_;
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find("blocked"), std::string::npos) << stderr_;
  for (const std::string& name : kOutputs) EXPECT_EQ(slurp(path(name)), "old " + name);
  expect_no_temporary();
}

TEST_F(ExtractOutputs, AFailureInTheMiddleWritesNoNewFile) {
  write("tubes.obj", "old tubes.obj");
  fs::create_directory(path("branches.json"));  // cannot be written
  EXPECT_EQ(run(all_outputs("stages")), 1) << stderr_;
  EXPECT_EQ(lines_of_stderr(), 1) << stderr_;
  EXPECT_NE(stderr_.find("branches.json"), std::string::npos) << stderr_;
  EXPECT_FALSE(fs::exists(path("out.swc")));
  EXPECT_FALSE(fs::exists(path("labels.ply")));
  EXPECT_EQ(slurp(path("tubes.obj")), "old tubes.obj");
  EXPECT_FALSE(fs::exists(path("stages")));
  expect_no_temporary();
}

TEST_F(ExtractOutputs, ASuccessfulRunReplacesEveryOutput) {
  write_old_outputs();
  EXPECT_EQ(run(all_outputs("stages")), 0) << stderr_;
  for (const std::string& name : kOutputs) {
    const std::string bytes = slurp(path(name));
    EXPECT_GT(bytes.size(), 100u) << name;
    EXPECT_EQ(bytes.find("old "), std::string::npos) << name;
  }
  EXPECT_TRUE(fs::exists(path("stages/4-linked-centroids.svg")));
  expect_no_temporary();
}

TEST_F(ExtractOutputs, AFailedSkeletonToStandardOutputPrintsNothing) {
  write("labels.ply", "old labels.ply");
  EXPECT_EQ(run("extract " + path("tube.xyz") + " -q -o - --format-out swc --labels " +
                path("labels.ply") + " --tubes " + path("missing_dir/tubes.obj")),
            1);
  EXPECT_TRUE(stdout_.empty()) << stdout_.substr(0, 200);
  EXPECT_EQ(slurp(path("labels.ply")), "old labels.ply");
  expect_no_temporary();
}

TEST_F(ExtractOutputs, AFailedRunKeepsAnEarlierViewerPage) {
  write("view.html", "old view.html");
  write("blocked", "a file where the stage pictures' folder should go");
  const int status = run("extract " + path("tube.xyz") + " -q -o " + path("out.swc") + " --view " +
                         path("view.html") + " --stages " + path("blocked"));
  if (stderr_.find("without three.js") != std::string::npos)
    GTEST_SKIP() << "this build has no viewer page";
  EXPECT_EQ(status, 1) << stderr_;
  EXPECT_EQ(slurp(path("view.html")), "old view.html");
  EXPECT_FALSE(fs::exists(path("out.swc")));
  expect_no_temporary();
}

/// Runs `args` (no shell), sends SIGTERM after `delay` seconds unless it has ended; returns the
/// wait status.
int run_and_terminate(const std::vector<std::string>& args, double delay) {
  std::vector<char*> argv;
  for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(delay);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ::kill(pid, SIGTERM);
  ::waitpid(pid, &status, 0);
  return status;
}

// SIGTERM at many moments of a run, the later ones among its writes: every time, the outputs
// are either all the old files or all new ones, and no temporary is left.
TEST_F(ExtractOutputs, ATerminatedRunLeavesAllOldOrAllNewOutputs) {
  std::vector<std::string> args = {
      GEOSKEL_CLI_PATH, "extract", path("tube.xyz"), "-q", "--threads", "1", "-o", path("out.swc")};
  for (const auto& [option, name] : {std::pair<std::string, std::string>{"--labels", "labels.ply"},
                                     {"--tubes", "tubes.obj"},
                                     {"--branches", "branches.json"}}) {
    args.push_back(option);
    args.push_back(path(name));
  }
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run_and_terminate(args, 30.0), 0);  // a whole run, to time it
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  constexpr int kTries = 40;
  for (int i = 0; i < kTries; ++i) {
    const double delay = seconds * (0.4 + 0.7 * i / kTries);
    SCOPED_TRACE("SIGTERM after " + std::to_string(delay) + " s");
    write_old_outputs();
    const int status = run_and_terminate(args, delay);
    EXPECT_TRUE(status == 0 || (WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM)) << status;
    std::size_t old_files = 0;
    for (const std::string& name : kOutputs) {
      ASSERT_TRUE(fs::exists(path(name))) << name;
      old_files += slurp(path(name)) == "old " + name ? 1 : 0;
    }
    EXPECT_TRUE(old_files == 0 || old_files == kOutputs.size()) << old_files << " old files";
    expect_no_temporary();
  }
}

}  // namespace

/// The fit_distance column of a labels PLY (records of 4 doubles, 3 int32, 1 float).
std::vector<float> fit_column(const std::string& ply) {
  const std::string end = "end_header\n";
  const std::size_t body = ply.find(end) + end.size();
  constexpr std::size_t kRecord = 4 * 8 + 3 * 4 + 4;
  std::vector<float> out((ply.size() - body) / kRecord);
  for (std::size_t i = 0; i < out.size(); ++i)
    std::memcpy(&out[i], ply.data() + body + i * kRecord + kRecord - 4, 4);
  return out;
}

std::size_t nan_count(const std::vector<float>& values) {
  return static_cast<std::size_t>(
      std::count_if(values.begin(), values.end(), [](float v) { return std::isnan(v); }));
}

TEST_F(ExtractOutputs, LabelsCarryTheFitOfEveryPointUnlessFitPointsSaysOtherwise) {
  const std::string extract = "extract " + path("tube.xyz") + " -q -o " + path("out.swc") +
                              " --labels " + path("labels.ply");
  ASSERT_EQ(run(extract), 0) << stderr_;
  const std::vector<float> all = fit_column(slurp(path("labels.ply")));
  ASSERT_EQ(all.size(), 2000u);
  EXPECT_EQ(nan_count(all), 0u);
  ASSERT_EQ(run(extract + " --fit-points 500"), 0) << stderr_;
  const std::vector<float> sampled = fit_column(slurp(path("labels.ply")));
  ASSERT_EQ(sampled.size(), 2000u);
  EXPECT_NEAR(static_cast<double>(nan_count(sampled)), 1500.0, 100.0);  // one in four scored
  for (std::size_t i = 0; i < sampled.size(); ++i) {
    if (!std::isnan(sampled[i])) {
      EXPECT_EQ(sampled[i], all[i]) << i;
    }
  }
  EXPECT_EQ(run(extract + " --fit-points -3"), 2) << stderr_;
  EXPECT_NE(stderr_.find("--fit-points"), std::string::npos) << stderr_;
}
