// The limits of a run, checked before the pipeline allocates anything.
#include "memory_limits.hpp"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

#include "geoskel/error.hpp"
#include "geoskel/estimate_memory.hpp"

namespace geoskel::cli {
namespace {

int binary_exponent(char unit) {
  switch (std::tolower(static_cast<unsigned char>(unit))) {
    case 'k':
      return 10;
    case 'm':
      return 20;
    case 'g':
      return 30;
    case 't':
      return 40;
    default:
      return -1;
  }
}

[[noreturn]] void bad_size(const std::string& text) {
  throw Error(ErrorKind::kBadParams, "--max-memory '" + text +
                                         "' is not a size (expected e.g. 500M, 4G or a number "
                                         "of bytes)");
}

/// "250,000,000": thousands separated, for counts in messages.
std::string with_thousands(std::uint64_t value) {
  const std::string digits = std::to_string(value);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

std::uint64_t parse_byte_size(const std::string& text) {
  std::size_t end = 0;
  while (end < text.size() &&
         (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.'))
    ++end;
  if (end == 0) bad_size(text);
  double value = 0.0;
  if (std::sscanf(text.substr(0, end).c_str(), "%lf", &value) != 1) bad_size(text);
  std::string unit = text.substr(end);
  int exponent = 0;
  if (!unit.empty() && binary_exponent(unit[0]) >= 0) {
    exponent = binary_exponent(unit[0]);
    unit.erase(0, 1);
    if (unit == "i" || unit == "iB" || unit == "ib") unit.clear();
  }
  if (!unit.empty() && unit != "B" && unit != "b") bad_size(text);
  const double bytes = std::ldexp(value, exponent);
  if (!(bytes >= 1.0) || bytes > 1.8e19) bad_size(text);
  return static_cast<std::uint64_t>(bytes);
}

std::string describe_bytes(std::uint64_t bytes) {
  static const char* const kUnits[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  double value = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (value >= 1024.0 && unit + 1 < std::size(kUnits)) {
    value /= 1024.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, value < 10.0 && unit > 0 ? "%.1f %s" : "%.0f %s", value,
                kUnits[unit]);
  return text;
}

std::uint64_t default_max_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::numeric_limits<std::uint64_t>::max();
  return static_cast<std::uint64_t>(pages) / 5 * 4 * static_cast<std::uint64_t>(page_size);
}

void check_limits(const std::string& path, std::size_t points, const Params& params,
                  std::uint64_t max_points, std::uint64_t max_memory) {
  if (max_points > 0 && points > max_points)
    throw Error(ErrorKind::kLimit,
                with_thousands(points) + " points, over --max-points " +
                    with_thousands(max_points) + " (use --voxel to downsample)",
                path);
  const std::uint64_t need = estimate_peak_bytes(points, params);
  if (need > max_memory)
    throw Error(ErrorKind::kLimit,
                with_thousands(points) + " points need about " + describe_bytes(need) +
                    ", over --max-memory " + describe_bytes(max_memory) +
                    " (use --voxel to downsample)",
                path);
}

}  // namespace geoskel::cli
