#pragma once

// The exit statuses of the geoskel command, one meaning each.
namespace geoskel::cli {

enum ExitCode : int {
  kExitSuccess = 0,
  kExitFailure = 1,  ///< bad input, bad geometry, unwritable output: the message says which
  kExitUsage = 2,    ///< the command line itself is wrong
};

}  // namespace geoskel::cli
