// The PLY header as data, and the two steps that read a PLY file: parse the header, then decode
// the requested properties of every element in file order (other elements must still be walked
// through, since binary list properties make their size known only record by record). Shared by
// the point-cloud reader and the skeleton reader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace geoskel::detail {

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

/// The eight PLY scalar types; both the classic names (uchar, float) and the sized ones (uint8,
/// float32) map here.
enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  ///< the value type (the item type of a list)
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;  ///< a list's length type; an integer type
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::int64_t header_line = 0;  ///< where the element is declared, for error messages

  /// Index of the property called `name`, or -1.
  std::ptrdiff_t find(std::string_view property_name) const;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;  ///< first byte after the "end_header" line
  std::int64_t line_count = 0;  ///< lines in the header, "ply" to "end_header"

  /// Index of the element called `name`, or -1.
  std::ptrdiff_t find(std::string_view element_name) const;
};

/// Size in bytes of one value of `type` in the binary formats.
std::size_t ply_type_size(PlyType type);

/// Parses the header at the start of `data`. Throws Error(kFormat) with the line number on a
/// missing "ply" magic, an unknown format, a malformed line or a missing "end_header".
PlyHeader parse_ply_header(std::string_view data, const std::string& path);

/// Receives the decoded rows of one element, so that a reader can build its own type (a point
/// cloud) without an intermediate copy of every value.
class PlyRowSink {
 public:
  virtual ~PlyRowSink() = default;
  /// Called once before the rows, with an upper bound of their number that never exceeds what
  /// the data can hold (a header's count is not trusted for allocation).
  virtual void reserve(std::size_t rows) = 0;
  /// One row: the requested properties' values, in request order.
  virtual void add_row(const double* values) = 0;
};

/// What to decode from one element: scalar properties, by index, in the order wanted.
struct PlyRequest {
  std::vector<std::size_t> properties;
  /// Reject NaN and infinite values in these properties (Error kBadGeometry).
  bool require_finite = false;
  /// Where the rows go; null collects them into decode_ply_body's result.
  PlyRowSink* sink = nullptr;
};

/// Decodes, for every element of `header` (in file order), the properties `requests[e]` asks
/// for, as doubles. Rows go to the request's sink, or, without one, into the result, row-major:
/// result[e][i * requests[e].properties.size() + j]. Elements with an empty request are
/// skipped. Fixed-size binary element counts are checked against the bytes present before
/// anything is allocated, so a header claiming 10^12 vertices fails at once. Throws
/// Error(kFormat) on truncated data or a malformed ascii record (with its line number), and on
/// data after the last element (a header count too small); trailing whitespace is accepted.
std::vector<std::vector<double>> decode_ply_body(std::string_view data, const PlyHeader& header,
                                                 const std::vector<PlyRequest>& requests,
                                                 const std::string& path);

/// "5000 vertices", "3 faces", "7 edges", "2 'camera' elements": for counts in messages.
std::string describe_ply_count(std::uint64_t count, const std::string& element_name);

}  // namespace geoskel::detail
