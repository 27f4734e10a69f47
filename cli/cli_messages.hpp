#pragma once

// What every subcommand says the same way: the one error line, and the check that an output
// does not name one of the command's own inputs.

#include <filesystem>
#include <string>
#include <system_error>

#include "geoskel/error.hpp"

namespace geoskel::cli {

/// The library's message with `path` in front when the error does not name a file itself.
inline std::string describe(const Error& error, const std::string& path) {
  return error.path().empty() ? path + ": " + error.what() : std::string(error.what());
}

/// Whether two paths name the same existing file (false when either does not exist).
inline bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec) && !ec;
}

}  // namespace geoskel::cli
