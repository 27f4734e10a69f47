#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace geoskel::test {

/// Random numbers that are the same bit for bit on every standard library.
///
/// std::mt19937_64's output sequence is fixed by the standard, but the distributions
/// (std::uniform_real_distribution, std::normal_distribution) are not, so the transforms are
/// written out here: 53-bit uniforms and Box-Muller normals. Not thread-safe: one per thread.
class DeterministicRandom {
 public:
  explicit DeterministicRandom(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), with 53 random bits (every double in the range is a multiple of 2^-53).
  double uniform() {
    constexpr double two_to_minus_53 = 1.0 / 9007199254740992.0;
    return static_cast<double>(engine_() >> 11) * two_to_minus_53;
  }

  /// Uniform in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }

  /// Uniform integer in [0, count); count must be positive. Uses the top bits via a 53-bit
  /// uniform, which is unbiased enough for the small counts that tests draw.
  std::uint64_t index(std::uint64_t count) {
    const auto drawn = static_cast<std::uint64_t>(uniform() * static_cast<double>(count));
    return drawn < count ? drawn : count - 1;
  }

  /// Standard normal (mean 0, sigma 1), Box-Muller. Each call consumes two uniforms and
  /// returns one value, so the stream position never depends on a cached spare.
  double normal() {
    const double u1 = 1.0 - uniform();  // in (0, 1], so the log is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace geoskel::test
