// Decodes the data section of a PLY file, element by element in file order: the requested
// scalar properties become doubles, everything else is walked over. Binary records are decoded
// from the in-memory buffer with memcpy and a byte swap where the file's byte order differs
// from the machine's; ascii records are one line each, parsed with from_chars.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include "geoskel/error.hpp"
#include "read/ply_format.hpp"
#include "read/text_scan.hpp"

namespace geoskel::detail {
namespace {

template <typename Bits>
Bits byte_swap(Bits bits) {
  // std::byteswap is C++23; this loop compiles to a single bswap instruction.
  Bits swapped = 0;
  for (std::size_t i = 0; i < sizeof(Bits); ++i) {
    swapped = static_cast<Bits>((swapped << 8) | (bits & 0xff));
    bits = static_cast<Bits>(bits >> 8);
  }
  return swapped;
}

template <typename T, typename Bits>
double load(const char* bytes, bool swap) {
  static_assert(sizeof(T) == sizeof(Bits));
  Bits bits;
  std::memcpy(&bits, bytes, sizeof bits);
  if (swap) bits = byte_swap(bits);
  T value;
  std::memcpy(&value, &bits, sizeof value);
  return static_cast<double>(value);
}

double load_value(PlyType type, const char* bytes, bool swap) {
  switch (type) {
    case PlyType::kInt8:
      return load<std::int8_t, std::uint8_t>(bytes, false);
    case PlyType::kUint8:
      return load<std::uint8_t, std::uint8_t>(bytes, false);
    case PlyType::kInt16:
      return load<std::int16_t, std::uint16_t>(bytes, swap);
    case PlyType::kUint16:
      return load<std::uint16_t, std::uint16_t>(bytes, swap);
    case PlyType::kInt32:
      return load<std::int32_t, std::uint32_t>(bytes, swap);
    case PlyType::kUint32:
      return load<std::uint32_t, std::uint32_t>(bytes, swap);
    case PlyType::kFloat32:
      return load<float, std::uint32_t>(bytes, swap);
    case PlyType::kFloat64:
      return load<double, std::uint64_t>(bytes, swap);
  }
  return 0.0;
}

// The sink for requests without their own: the values, row-major, in a vector.
class VectorSink : public PlyRowSink {
 public:
  VectorSink(std::vector<double>& values, std::size_t width) : values_(values), width_(width) {}
  void reserve(std::size_t rows) override { values_.reserve(rows * width_); }
  void add_row(const double* values) override {
    values_.insert(values_.end(), values, values + width_);
  }

 private:
  std::vector<double>& values_;
  std::size_t width_;
};

bool is_coordinate(const std::string& name) { return name == "x" || name == "y" || name == "z"; }

class BodyDecoder {
 public:
  BodyDecoder(std::string_view data, const PlyHeader& header,
              const std::vector<PlyRequest>& requests, const std::string& path)
      : data_(data),
        header_(header),
        requests_(requests),
        path_(path),
        swap_((header.format == PlyFormat::kBinaryLittleEndian) !=
              (std::endian::native == std::endian::little)),
        pos_(header.data_offset),
        lines_(data.substr(header.data_offset), header.line_count + 1) {}

  std::vector<std::vector<double>> decode() {
    std::vector<std::vector<double>> result(header_.elements.size());
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      static const PlyRequest kNothing;
      const PlyRequest& request = e < requests_.size() ? requests_[e] : kNothing;
      const PlyElement& element = header_.elements[e];
      for (std::size_t p : request.properties)
        if (p >= element.properties.size() || element.properties[p].is_list)
          throw Error(ErrorKind::kFormat, "internal: bad PLY property request", path_);
      if (request.properties.empty() && header_.format != PlyFormat::kAscii && !has_list(element)) {
        skip_binary_fixed(element);
        continue;
      }
      VectorSink vector_sink(result[e], request.properties.size());
      PlyRowSink& sink = request.sink != nullptr ? *request.sink : vector_sink;
      if (header_.format == PlyFormat::kAscii) {
        decode_ascii(element, request, sink);
      } else if (has_list(element)) {
        decode_binary_records(element, request, sink);
      } else {
        decode_binary_fixed(element, request, sink);
      }
    }
    check_nothing_after_the_elements();
    return result;
  }

 private:
  static bool has_list(const PlyElement& element) {
    for (const PlyProperty& p : element.properties)
      if (p.is_list) return true;
    return false;
  }

  // Fewest bytes one record can take: a list may be empty, but its length is always there. In
  // ascii each value takes at least one character and a separator.
  std::size_t min_record_size(const PlyElement& element) const {
    std::size_t size = 0;
    for (const PlyProperty& p : element.properties)
      size += header_.format == PlyFormat::kAscii ? 2
              : p.is_list                         ? ply_type_size(p.count_type)
                                                  : ply_type_size(p.type);
    return size;
  }

  // How many records of `element` to reserve room for: its count, but never more than the
  // whole data could hold at the smallest possible record size.
  std::size_t reserve_count(const PlyElement& element) const {
    const std::size_t record = std::max<std::size_t>(1, min_record_size(element));
    const std::uint64_t fit = (data_.size() - header_.data_offset) / record + 1;
    return static_cast<std::size_t>(std::min<std::uint64_t>(element.count, fit));
  }

  [[noreturn]] void fail_truncated(const PlyElement& element, std::uint64_t done) const {
    throw Error(ErrorKind::kFormat,
                "file ends after " + std::to_string(done) + " of " +
                    describe_ply_count(element.count, element.name),
                path_);
  }

  void check_finite(const PlyElement& element, const PlyRequest& request, const double* row,
                    std::uint64_t index, std::int64_t line) const {
    for (std::size_t j = 0; j < request.properties.size(); ++j) {
      if (std::isfinite(row[j])) continue;
      const std::string& name = element.properties[request.properties[j]].name;
      throw Error(ErrorKind::kBadGeometry,
                  element.name + " " + std::to_string(index) + " has a non-finite " +
                      (is_coordinate(name) ? std::string("coordinate") : "'" + name + "'"),
                  path_, line);
    }
  }

  // A body that holds more than the header declares. Readers differ here: rply (so Open3D) and
  // plyfile read the declared counts and ignore the rest; MeshLab has been seen to refuse a file
  // whose lines outnumber them (a trailing newline, even). It is refused here, ascii and binary
  // alike: data past the counts is nearly always points the header does not count (a count
  // written before the last rows were, two files run together), and leaving them out without a
  // word would give the skeleton of part of the object. Whitespace (a final newline, after
  // binary data too) is not data.
  void check_nothing_after_the_elements() {
    std::int64_t line = 0;
    std::size_t extra_bytes = 0;
    if (header_.format == PlyFormat::kAscii) {
      std::string_view text;
      while (line == 0 && lines_.next(text))
        if (!trim(text).empty()) line = lines_.line_number();
      if (line == 0) return;
    } else {
      const std::string_view rest = data_.substr(pos_);
      if (rest.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos) return;
      extra_bytes = rest.size();
    }
    const std::string what = line > 0 ? "data" : std::to_string(extra_bytes) + " bytes";
    const std::string after =
        header_.elements.empty()
            ? "the header, which declares no elements"
            : "the " +
                  describe_ply_count(header_.elements.back().count, header_.elements.back().name) +
                  " the header declares";
    throw Error(ErrorKind::kFormat,
                "more " + what + " after " + after + " (a count too small, or trailing data)",
                path_, line);
  }

  // Records without lists have one size: the whole block is bounds-checked once and decoded
  // at fixed offsets, the fast path for point clouds.
  static std::size_t record_size(const PlyElement& element) {
    std::size_t record = 0;
    for (const PlyProperty& p : element.properties) record += ply_type_size(p.type);
    return record;
  }

  // A fixed-size block is bounds-checked as a whole before anything is allocated or read, so a
  // corrupt or hostile count (10^12 vertices) fails at once with an exact message.
  std::size_t checked_count(const PlyElement& element, std::size_t record) const {
    if (record == 0) return static_cast<std::size_t>(element.count);  // nothing to read
    const std::uint64_t fit = (data_.size() - pos_) / record;
    if (element.count > fit) fail_truncated(element, fit);
    return static_cast<std::size_t>(element.count);
  }

  void skip_binary_fixed(const PlyElement& element) {
    const std::size_t record = record_size(element);
    pos_ += checked_count(element, record) * record;
  }

  void decode_binary_fixed(const PlyElement& element, const PlyRequest& request, PlyRowSink& sink) {
    const std::size_t record = record_size(element);
    const std::size_t count = checked_count(element, record);
    const char* block = data_.data() + pos_;
    pos_ += count * record;

    const std::size_t width = request.properties.size();
    std::vector<PlyType> types;
    std::vector<std::size_t> offsets;
    for (std::size_t p : request.properties) {
      std::size_t offset = 0;
      for (std::size_t q = 0; q < p; ++q) offset += ply_type_size(element.properties[q].type);
      types.push_back(element.properties[p].type);
      offsets.push_back(offset);
    }
    sink.reserve(count);
    std::vector<double> row(width);
    for (std::size_t i = 0; i < count; ++i, block += record) {
      for (std::size_t j = 0; j < width; ++j)
        row[j] = load_value(types[j], block + offsets[j], swap_);
      if (request.require_finite) check_finite(element, request, row.data(), i, 0);
      sink.add_row(row.data());
    }
  }

  // Records with lists: each record's size is known only once its list lengths are read.
  void decode_binary_records(const PlyElement& element, const PlyRequest& request,
                             PlyRowSink& sink) {
    const std::size_t width = request.properties.size();
    std::vector<std::ptrdiff_t> slot(element.properties.size(), -1);
    for (std::size_t j = 0; j < width; ++j)
      slot[request.properties[j]] = static_cast<std::ptrdiff_t>(j);
    sink.reserve(reserve_count(element));
    std::vector<double> row(width);
    for (std::uint64_t i = 0; i < element.count; ++i) {
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.is_list) {
          const std::size_t count_size = ply_type_size(property.count_type);
          if (data_.size() - pos_ < count_size) fail_truncated(element, i);
          const double length = load_value(property.count_type, data_.data() + pos_, swap_);
          pos_ += count_size;
          if (length < 0)
            throw Error(ErrorKind::kFormat,
                        element.name + " " + std::to_string(i) + " has a negative list length",
                        path_);
          const std::size_t items = static_cast<std::size_t>(length);
          const std::size_t item_size = ply_type_size(property.type);
          if ((data_.size() - pos_) / item_size < items) fail_truncated(element, i);
          pos_ += items * item_size;
        } else {
          const std::size_t size = ply_type_size(property.type);
          if (data_.size() - pos_ < size) fail_truncated(element, i);
          if (slot[p] >= 0)
            row[static_cast<std::size_t>(slot[p])] =
                load_value(property.type, data_.data() + pos_, swap_);
          pos_ += size;
        }
      }
      if (request.require_finite) check_finite(element, request, row.data(), i, 0);
      sink.add_row(row.data());
    }
  }

  // Ascii records are one line each; blank lines between them are tolerated.
  void decode_ascii(const PlyElement& element, const PlyRequest& request, PlyRowSink& sink) {
    const std::size_t width = request.properties.size();
    std::vector<std::ptrdiff_t> slot(element.properties.size(), -1);
    for (std::size_t j = 0; j < width; ++j)
      slot[request.properties[j]] = static_cast<std::ptrdiff_t>(j);
    sink.reserve(reserve_count(element));
    std::vector<double> row(width);
    std::string_view line;
    for (std::uint64_t i = 0; i < element.count; ++i) {
      do {
        if (!lines_.next(line)) fail_truncated(element, i);
      } while (trim(line).empty());
      const std::int64_t line_number = lines_.line_number();
      auto fail = [&](const std::string& message) -> void {
        throw Error(ErrorKind::kFormat, message, path_, line_number);
      };
      auto next_value = [&](double& value) {
        const std::string_view word = next_word(line);
        if (word.empty()) fail("too few values for " + element.name + " " + std::to_string(i));
        const NumberStatus status = parse_number(word, value);
        if (status == NumberStatus::kNotANumber)
          fail("not a number: '" + std::string(quote_excerpt(word)) + "'");
        if (status == NumberStatus::kOutOfRange)
          fail("number out of range: '" + std::string(quote_excerpt(word)) + "'");
      };
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        double value = 0.0;
        next_value(value);
        if (property.is_list) {
          if (!(value >= 0) || value != std::floor(value) || value > 1e9)
            fail("bad list length for " + element.name + " " + std::to_string(i));
          for (auto items = static_cast<std::size_t>(value); items > 0; --items) {
            double ignored = 0.0;
            next_value(ignored);
          }
        } else if (slot[p] >= 0) {
          row[static_cast<std::size_t>(slot[p])] = value;
        }
      }
      if (!next_word(line).empty())
        fail("too many values for " + element.name + " " + std::to_string(i));
      if (request.require_finite) check_finite(element, request, row.data(), i, line_number);
      sink.add_row(row.data());
    }
  }

  std::string_view data_;
  const PlyHeader& header_;
  const std::vector<PlyRequest>& requests_;
  const std::string& path_;
  bool swap_;
  std::size_t pos_;    // binary: next byte to decode
  LineScanner lines_;  // ascii: next line to decode
};

}  // namespace

std::vector<std::vector<double>> decode_ply_body(std::string_view data, const PlyHeader& header,
                                                 const std::vector<PlyRequest>& requests,
                                                 const std::string& path) {
  return BodyDecoder(data, header, requests, path).decode();
}

}  // namespace geoskel::detail
