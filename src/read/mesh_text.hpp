// Parsing the three coordinates at the start of a mesh vertex line (OBJ "v", OFF), shared by
// the mesh readers so that both report bad numbers the same way.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "geoskel/error.hpp"
#include "geoskel/vec3.hpp"
#include "read/text_scan.hpp"

namespace geoskel::detail {

/// Splits the next `count` (3 or 4) numbers off `rest`; throws Error(kFormat) for a missing or
/// malformed number, Error(kBadGeometry) for NaN, infinity or overflow.
inline void parse_vertex_numbers(std::string_view& rest, double* values, std::size_t count,
                                 const std::string& path, std::int64_t line) {
  for (std::size_t i = 0; i < count; ++i) {
    const std::string_view field = next_word(rest);
    if (field.empty())
      throw Error(ErrorKind::kFormat, "expected " + std::to_string(count) + " vertex coordinates",
                  path, line);
    const NumberStatus status = parse_number(field, values[i]);
    if (status == NumberStatus::kNotANumber)
      throw Error(ErrorKind::kFormat, "not a number: '" + std::string(quote_excerpt(field)) + "'",
                  path, line);
    if (status == NumberStatus::kOutOfRange || !std::isfinite(values[i]))
      throw Error(ErrorKind::kBadGeometry, "non-finite coordinate", path, line);
  }
}

}  // namespace geoskel::detail
