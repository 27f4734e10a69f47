// The declared point count from the first 64 KiB of a PLY or LAS file, checked against the
// file's size: the smallest record the header allows times the count must fit in it.
#include "geoskel/header_point_count.hpp"

#include <filesystem>
#include <fstream>

#include "read/binary_scalar.hpp"
#include "read/ply_format.hpp"

namespace geoskel {
namespace {

constexpr std::size_t kHeaderBytes = 64 * 1024;

std::string first_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(kHeaderBytes, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

std::optional<std::uint64_t> ply_count(const std::string& head, std::uint64_t file_size,
                                       const std::string& path) {
  const detail::PlyHeader header = detail::parse_ply_header(head, path);
  const std::ptrdiff_t vertex = header.find("vertex");
  if (vertex < 0) return std::nullopt;
  const detail::PlyElement& element = header.elements[static_cast<std::size_t>(vertex)];
  // An ascii value takes at least a digit and a separator; a binary row its scalars' sizes.
  std::uint64_t row_bytes = 0;
  for (const detail::PlyProperty& property : element.properties) {
    row_bytes +=
        header.format == detail::PlyFormat::kAscii
            ? 2
            : detail::ply_type_size(property.is_list ? property.count_type : property.type);
  }
  if (row_bytes == 0 || element.count > (file_size - header.data_offset) / row_bytes)
    return std::nullopt;
  return element.count;
}

std::optional<std::uint64_t> las_count(const std::string& head, std::uint64_t file_size) {
  // Offsets of the LAS 1.4 public header block (table 3), as in read_las.cpp.
  if (head.size() < 227 || head.compare(0, 4, "LASF") != 0) return std::nullopt;
  const std::uint64_t data_offset = detail::load_little_endian<std::uint32_t>(head.data() + 96);
  const std::uint64_t record = detail::load_little_endian<std::uint16_t>(head.data() + 105);
  std::uint64_t count = detail::load_little_endian<std::uint32_t>(head.data() + 107);
  if (static_cast<unsigned char>(head[25]) >= 4 && head.size() >= 255) {
    const std::uint64_t count64 = detail::load_little_endian<std::uint64_t>(head.data() + 247);
    if (count64 != 0) count = count64;
  }
  if (record == 0 || data_offset > file_size || count > (file_size - data_offset) / record)
    return std::nullopt;
  return count;
}

}  // namespace

std::optional<std::uint64_t> header_point_count(const std::string& path,
                                                const ReadOptions& options) {
  try {
    const CloudFormat format =
        options.format != CloudFormat::kAuto ? options.format : cloud_format_of_path(path);
    if (format != CloudFormat::kPly && format != CloudFormat::kLas) return std::nullopt;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    const std::uint64_t file_size = std::filesystem::file_size(path, ec);
    if (ec) return std::nullopt;
    const std::string head = first_bytes(path);
    return format == CloudFormat::kPly ? ply_count(head, file_size, path)
                                       : las_count(head, file_size);
  } catch (...) {  // a malformed header: the reader will say what is wrong
    return std::nullopt;
  }
}

}  // namespace geoskel
