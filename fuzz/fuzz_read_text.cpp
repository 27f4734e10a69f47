// Fuzz target: the XYZ/CSV text reader, from bytes in memory through parse_point_cloud. The
// first byte picks the column option (none, header names, indices) so that both paths of the
// column lookup are reached; the rest is the file.
#include "fuzz_target.hpp"
#include "geoskel/error.hpp"
#include "geoskel/read.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kColumns[] = {"", "x,y,z", "2,1,0", "X,Y,Z", "0,1,7"};
  geoskel::ReadOptions options;
  options.format = geoskel::CloudFormat::kText;
  options.columns = kColumns[data[0] % 5];
  try {
    geoskel::fuzz::check_cloud(geoskel::parse_point_cloud(
        geoskel::fuzz::as_bytes(data + 1, size - 1), options, "fuzz.xyz"));
  } catch (const geoskel::Error&) {
    // Refusing bad input is the expected outcome.
  }
  return 0;
}
