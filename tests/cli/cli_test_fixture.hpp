#pragma once

// A fixture that runs the geoskel command in a fresh temporary folder and keeps what it printed.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace geoskel::test {

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("geoskel_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  void write(const std::string& name, const std::string& bytes) const {
    std::ofstream out(path(name), std::ios::binary);
    out << bytes;
  }

  static std::string slurp(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  /// Runs geoskel with `args`; returns the exit status and fills stdout_ and stderr_.
  int run(const std::string& args) {
    const std::string command = std::string(GEOSKEL_CLI_PATH) + " " + args + " >" +
                                path("stdout.txt") + " 2>" + path("stderr.txt");
    const int status = std::system(command.c_str());
    stdout_ = slurp(path("stdout.txt"));
    stderr_ = slurp(path("stderr.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  int lines_of_stderr() const {
    int lines = 0;
    for (const char c : stderr_) lines += c == '\n' ? 1 : 0;
    return lines;
  }

  std::filesystem::path dir_;
  std::string stdout_;
  std::string stderr_;
};

}  // namespace geoskel::test
