// Loading one little-endian binary scalar of a type known only at run time (PCD fields, LAS
// header values) as a double, from a buffer that may be unaligned.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace geoskel::detail {

/// The scalar types of binary point formats: a kind and a size of 1, 2, 4 or 8 bytes
/// (floats: 4 or 8).
enum class ScalarKind { kSigned, kUnsigned, kFloat };

template <typename T>
T load_little_endian(const char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof value);
  if constexpr (std::endian::native == std::endian::big && sizeof(T) > 1) {
    char swapped[sizeof(T)];
    for (std::size_t i = 0; i < sizeof(T); ++i) swapped[i] = bytes[sizeof(T) - 1 - i];
    std::memcpy(&value, swapped, sizeof value);
  }
  return value;
}

/// The value at `bytes`; the caller has checked that kind and size form a valid type.
inline double load_scalar(ScalarKind kind, std::size_t size, const char* bytes) {
  switch (kind) {
    case ScalarKind::kFloat:
      return size == 4 ? static_cast<double>(load_little_endian<float>(bytes))
                       : load_little_endian<double>(bytes);
    case ScalarKind::kSigned:
      switch (size) {
        case 1:
          return load_little_endian<std::int8_t>(bytes);
        case 2:
          return load_little_endian<std::int16_t>(bytes);
        case 4:
          return load_little_endian<std::int32_t>(bytes);
        default:
          return static_cast<double>(load_little_endian<std::int64_t>(bytes));
      }
    case ScalarKind::kUnsigned:
      switch (size) {
        case 1:
          return load_little_endian<std::uint8_t>(bytes);
        case 2:
          return load_little_endian<std::uint16_t>(bytes);
        case 4:
          return load_little_endian<std::uint32_t>(bytes);
        default:
          return static_cast<double>(load_little_endian<std::uint64_t>(bytes));
      }
  }
  return 0.0;
}

}  // namespace geoskel::detail
