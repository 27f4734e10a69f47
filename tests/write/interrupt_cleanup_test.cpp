// The table of files an interrupting signal removes.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "geoskel/interrupt_cleanup.hpp"

namespace geoskel {
namespace {

std::string temp_file(const std::string& name) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("geoskel_cleanup_" + std::to_string(::getpid()) + "_" + name))
                               .string();
  std::ofstream(path) << "x";
  return path;
}

TEST(InterruptCleanup, RemovesRegisteredFilesOnly) {
  const std::string registered = temp_file("registered");
  const std::string forgotten = temp_file("forgotten");
  const int slot = register_cleanup_file(registered);
  const int other = register_cleanup_file(forgotten);
  ASSERT_GE(slot, 0);
  ASSERT_GE(other, 0);
  unregister_cleanup_file(other);
  remove_registered_files();
  EXPECT_FALSE(std::filesystem::exists(registered));
  EXPECT_TRUE(std::filesystem::exists(forgotten));
  unregister_cleanup_file(slot);
  std::filesystem::remove(forgotten);
}

TEST(InterruptCleanup, RefusesWhatDoesNotFit) {
  EXPECT_EQ(register_cleanup_file(""), -1);
  EXPECT_EQ(register_cleanup_file(std::string(5000, 'a')), -1);
  unregister_cleanup_file(-1);  // harmless
}

}  // namespace
}  // namespace geoskel
