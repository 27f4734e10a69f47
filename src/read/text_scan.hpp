// Small text-scanning helpers shared by the text readers (XYZ, ascii PLY, SWC, OBJ): walking a
// whole-file buffer line by line and parsing numbers with std::from_chars, which ignores the
// locale and does not allocate, so the readers give the same result everywhere and stay fast.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace geoskel::detail {

/// Walks a buffer line by line. Accepts "\n" and "\r\n" endings, and a last line without one.
class LineScanner {
 public:
  explicit LineScanner(std::string_view text, std::int64_t first_line = 1)
      : text_(text), next_line_number_(first_line) {}

  /// Sets `line` to the next line without its ending; false at the end of the buffer.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    line_number_ = next_line_number_++;
    return true;
  }

  /// 1-based number of the line last returned by next().
  std::int64_t line_number() const { return line_number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::int64_t next_line_number_;
  std::int64_t line_number_ = 0;
};

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

/// Splits off the next field of `rest`, fields being separated by runs of characters for which
/// `is_separator` holds. Returns an empty view when no field is left.
template <typename IsSeparator>
std::string_view next_field(std::string_view& rest, IsSeparator is_separator) {
  std::size_t begin = 0;
  while (begin < rest.size() && is_separator(rest[begin])) ++begin;
  std::size_t end = begin;
  while (end < rest.size() && !is_separator(rest[end])) ++end;
  const std::string_view field = rest.substr(begin, end - begin);
  rest.remove_prefix(end);
  return field;
}

/// Whitespace-separated fields (PLY, SWC, OBJ).
inline std::string_view next_word(std::string_view& rest) { return next_field(rest, is_blank); }

/// Outcome of parsing one field as a number.
enum class NumberStatus { kOk, kNotANumber, kOutOfRange };

/// Parses the whole of `field` as a decimal floating-point number. A leading '+' is accepted
/// (from_chars rejects it). "nan" and "inf" parse as such; callers decide whether they are
/// allowed. Overflow and underflow are reported as kOutOfRange rather than silently clamped.
inline NumberStatus parse_number(std::string_view field, double& value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return NumberStatus::kNotANumber;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ptr != end) return NumberStatus::kNotANumber;
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  return ec == std::errc() ? NumberStatus::kOk : NumberStatus::kNotANumber;
}

/// Parses the whole of `field` as an integer; a value written like "3.0" is accepted too, since
/// some tools print integral columns as floating point.
inline bool parse_integer(std::string_view field, std::int64_t& value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec == std::errc() && ptr == end && !field.empty()) return true;
  double real = 0.0;
  if (parse_number(field, real) != NumberStatus::kOk) return false;
  if (!(real >= -9.0e18 && real <= 9.0e18) ||
      real != static_cast<double>(static_cast<std::int64_t>(real)))
    return false;
  value = static_cast<std::int64_t>(real);
  return true;
}

/// The first characters of `field`, for quoting in an error message without flooding it.
inline std::string_view quote_excerpt(std::string_view field) { return field.substr(0, 40); }

}  // namespace geoskel::detail
