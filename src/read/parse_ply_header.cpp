// Parses a PLY header: the "ply" magic, the format line, element and property declarations
// (scalar and list), comment and obj_info lines, up to "end_header".
#include <string>

#include "geoskel/error.hpp"
#include "read/ply_format.hpp"
#include "read/text_scan.hpp"

namespace geoskel::detail {
namespace {

struct TypeName {
  std::string_view name;
  PlyType type;
};

// Both spellings the PLY world uses: the original names and the sized ones of later writers.
constexpr TypeName kTypeNames[] = {
    {"char", PlyType::kInt8},       {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
    {"uint8", PlyType::kUint8},     {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
    {"ushort", PlyType::kUint16},   {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
    {"int32", PlyType::kInt32},     {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
    {"float", PlyType::kFloat32},   {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
    {"float64", PlyType::kFloat64},
};

class HeaderParser {
 public:
  HeaderParser(std::string_view data, const std::string& path) : data_(data), path_(path) {}

  PlyHeader parse() {
    std::string_view line;
    if (!next_line(line) || trim(line) != "ply")
      throw Error(ErrorKind::kFormat, "not a PLY file (no 'ply' magic)", path_, 1);
    bool has_format = false;
    while (next_line(line)) {
      std::string_view rest = line;
      const std::string_view keyword = next_word(rest);
      if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
      if (keyword == "end_header") {
        if (!has_format) fail("header has no 'format' line");
        header_.data_offset = pos_;
        header_.line_count = line_number_;
        return std::move(header_);
      }
      if (keyword == "format") {
        parse_format(rest);
        has_format = true;
      } else if (keyword == "element") {
        parse_element(rest);
      } else if (keyword == "property") {
        parse_property(rest);
      } else {
        fail("bad header line: '" + std::string(quote_excerpt(line)) + "'");
      }
    }
    throw Error(ErrorKind::kFormat, "header has no 'end_header' line", path_, line_number_);
  }

 private:
  // Header lines end in "\n" or "\r\n"; binary data starts right after the end_header line's
  // "\n", so the position is tracked by hand rather than with LineScanner.
  bool next_line(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    const std::size_t end = data_.find('\n', pos_);
    if (end == std::string_view::npos) {
      line = data_.substr(pos_);
      pos_ = data_.size();
    } else {
      line = data_.substr(pos_, end - pos_);
      pos_ = end + 1;
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++line_number_;
    return true;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw Error(ErrorKind::kFormat, message, path_, line_number_);
  }

  PlyType parse_type(std::string_view name) const {
    for (const TypeName& entry : kTypeNames)
      if (entry.name == name) return entry.type;
    fail("unknown PLY property type '" + std::string(quote_excerpt(name)) + "'");
  }

  void expect_end(std::string_view rest) const {
    if (!trim(rest).empty())
      fail("unexpected text at end of header line: '" + std::string(quote_excerpt(trim(rest))) +
           "'");
  }

  void parse_format(std::string_view rest) {
    const std::string_view format = next_word(rest);
    const std::string_view version = next_word(rest);
    if (format == "ascii") {
      header_.format = PlyFormat::kAscii;
    } else if (format == "binary_little_endian") {
      header_.format = PlyFormat::kBinaryLittleEndian;
    } else if (format == "binary_big_endian") {
      header_.format = PlyFormat::kBinaryBigEndian;
    } else {
      fail("unknown PLY format '" + std::string(quote_excerpt(format)) + "'");
    }
    if (version != "1.0" && version != "1")
      fail("unsupported PLY version '" + std::string(quote_excerpt(version)) + "'");
    expect_end(rest);
  }

  void parse_element(std::string_view rest) {
    PlyElement element;
    element.name = std::string(next_word(rest));
    const std::string_view count = next_word(rest);
    const char* end = count.data() + count.size();
    const auto [ptr, ec] = std::from_chars(count.data(), end, element.count);
    if (element.name.empty() || count.empty() || ec != std::errc() || ptr != end)
      fail("bad element line: expected 'element NAME COUNT'");
    expect_end(rest);
    element.header_line = line_number_;
    header_.elements.push_back(std::move(element));
  }

  void parse_property(std::string_view rest) {
    if (header_.elements.empty()) fail("property declared before any element");
    PlyProperty property;
    const std::string_view first = next_word(rest);
    if (first == "list") {
      property.is_list = true;
      property.count_type = parse_type(next_word(rest));
      if (property.count_type == PlyType::kFloat32 || property.count_type == PlyType::kFloat64)
        fail("a list's length type must be an integer type");
      property.type = parse_type(next_word(rest));
    } else {
      property.type = parse_type(first);
    }
    property.name = std::string(next_word(rest));
    if (property.name.empty()) fail("bad property line: no property name");
    expect_end(rest);
    header_.elements.back().properties.push_back(std::move(property));
  }

  std::string_view data_;
  const std::string& path_;
  std::size_t pos_ = 0;
  std::int64_t line_number_ = 0;
  PlyHeader header_;
};

}  // namespace

std::ptrdiff_t PlyElement::find(std::string_view property_name) const {
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == property_name) return static_cast<std::ptrdiff_t>(i);
  return -1;
}

std::ptrdiff_t PlyHeader::find(std::string_view element_name) const {
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (elements[i].name == element_name) return static_cast<std::ptrdiff_t>(i);
  return -1;
}

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

std::string describe_ply_count(std::uint64_t count, const std::string& element_name) {
  const std::string number = std::to_string(count);
  if (element_name == "vertex") return number + (count == 1 ? " vertex" : " vertices");
  if (element_name == "face" || element_name == "edge")
    return number + " " + element_name + (count == 1 ? "" : "s");
  return number + " '" + element_name + "' element" + (count == 1 ? "" : "s");
}

PlyHeader parse_ply_header(std::string_view data, const std::string& path) {
  return HeaderParser(data, path).parse();
}

}  // namespace geoskel::detail
