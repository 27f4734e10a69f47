// Fuzz target: the geoskel JSON skeleton reader on bytes in memory (the function read_skeleton
// calls after reading the file).
#include "fuzz_target.hpp"
#include "geoskel/error.hpp"
#include "read/skeleton_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;  // read_skeleton refuses an empty file before parsing
  try {
    geoskel::fuzz::check_skeleton(
        geoskel::detail::parse_json_skeleton(geoskel::fuzz::as_bytes(data, size), "fuzz.json"));
  } catch (const geoskel::Error&) {
    // Refusing bad input is the expected outcome.
  }
  return 0;
}
