// Appending numbers to text output with std::to_chars: the shortest text that reads back as the
// same double, independent of the locale, so written files round-trip exactly and their bytes
// depend only on the values.
#pragma once

#include <charconv>
#include <concepts>
#include <string>

#include "geoskel/vec3.hpp"

namespace geoskel::detail {

inline void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

template <std::integral Integer>
void append_number(std::string& out, Integer value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

/// "x y z" of a point, space-separated, as every text format here writes it.
inline void append_point(std::string& out, const Vec3& p) {
  append_number(out, p.x);
  out += ' ';
  append_number(out, p.y);
  out += ' ';
  append_number(out, p.z);
}

}  // namespace geoskel::detail
