// Fuzz target: the LAS reader, from bytes in memory through the public parse_point_cloud.
#include "fuzz_target.hpp"
#include "geoskel/error.hpp"
#include "geoskel/read.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  geoskel::ReadOptions options;
  options.format = geoskel::CloudFormat::kLas;
  try {
    geoskel::fuzz::check_cloud(
        geoskel::parse_point_cloud(geoskel::fuzz::as_bytes(data, size), options, "fuzz.las"));
  } catch (const geoskel::Error&) {
    // Refusing bad input is the expected outcome.
  }
  return 0;
}
