#pragma once

// The bytes of each tube-mesh format, for write_tube_mesh.

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>

#include "geoskel/tubes.hpp"

namespace geoskel::detail {

std::string format_tube_mesh_obj(const TriangleMesh& mesh);
std::string format_tube_mesh_ply(const TriangleMesh& mesh);
std::string format_tube_mesh_stl(const TriangleMesh& mesh);

/// Appends a number's bytes in little-endian order, whatever the machine's.
template <class Number>
void append_little_endian(std::string& out, Number value) {
  unsigned char bytes[sizeof(Number)];
  std::memcpy(bytes, &value, sizeof(Number));
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i < sizeof(Number) / 2; ++i)
      std::swap(bytes[i], bytes[sizeof(Number) - 1 - i]);
  }
  out.append(reinterpret_cast<const char*>(bytes), sizeof(Number));
}

}  // namespace geoskel::detail
