// Recursive-descent JSON parser producing a JsonValue tree (see json_value.hpp for why it
// exists). Numbers are parsed with from_chars, so the result does not depend on the locale.
#include <charconv>
#include <cmath>

#include "geoskel/error.hpp"
#include "read/json_value.hpp"

namespace geoskel::detail {
namespace {

constexpr int kMaxDepth = 256;

class JsonParser {
 public:
  JsonParser(std::string_view text, const std::string& path) : text_(text), path_(path) {}

  JsonValue parse_document() {
    JsonValue value = parse_value(0);
    skip_space();
    if (pos_ != text_.size()) fail("unexpected text after the JSON value");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(ErrorKind::kFormat, "JSON: " + message, path_, line_);
  }

  void skip_space() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        return;
      }
      ++pos_;
    }
  }

  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }

  void expect(char c) {
    skip_space();
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++pos_;
  }

  bool consume_word(std::string_view word) {
    if (text_.substr(pos_, word.size()) != word) return false;
    pos_ += word.size();
    return true;
  }

  JsonValue parse_value(int depth) {
    if (depth > kMaxDepth) fail("nested too deeply");
    skip_space();
    JsonValue value;
    value.line = line_;
    const char c = peek();
    if (c == '{') {
      value.type = JsonValue::Type::kObject;
      parse_object(value, depth);
    } else if (c == '[') {
      value.type = JsonValue::Type::kArray;
      parse_array(value, depth);
    } else if (c == '"') {
      value.type = JsonValue::Type::kString;
      value.string = parse_string();
    } else if (consume_word("true")) {
      value.type = JsonValue::Type::kBool;
      value.boolean = true;
    } else if (consume_word("false")) {
      value.type = JsonValue::Type::kBool;
    } else if (consume_word("null")) {
      value.type = JsonValue::Type::kNull;
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      value.type = JsonValue::Type::kNumber;
      value.number = parse_number();
    } else if (pos_ >= text_.size()) {
      fail("unexpected end of file");
    } else {
      fail(std::string("unexpected character '") + c + "'");
    }
    return value;
  }

  void parse_object(JsonValue& value, int depth) {
    ++pos_;  // '{'
    skip_space();
    if (peek() == '}') {
      ++pos_;
      return;
    }
    for (;;) {
      skip_space();
      if (peek() != '"') fail("expected a member name in quotes");
      std::string key = parse_string();
      expect(':');
      value.members.emplace_back(std::move(key), parse_value(depth + 1));
      skip_space();
      if (peek() == ',') {
        ++pos_;
      } else if (peek() == '}') {
        ++pos_;
        return;
      } else {
        fail("expected ',' or '}'");
      }
    }
  }

  void parse_array(JsonValue& value, int depth) {
    ++pos_;  // '['
    skip_space();
    if (peek() == ']') {
      ++pos_;
      return;
    }
    for (;;) {
      value.items.push_back(parse_value(depth + 1));
      skip_space();
      if (peek() == ',') {
        ++pos_;
      } else if (peek() == ']') {
        ++pos_;
        return;
      } else {
        fail("expected ',' or ']'");
      }
    }
  }

  double parse_number() {
    // from_chars accepts every JSON number (and a little more, such as "-inf", which the
    // finiteness check rejects), without depending on the locale.
    double number = 0.0;
    const char* begin = text_.data() + pos_;
    const auto [ptr, ec] = std::from_chars(begin, text_.data() + text_.size(), number);
    if (ec != std::errc() || !std::isfinite(number)) fail("bad number");
    pos_ += static_cast<std::size_t>(ptr - begin);
    return number;
  }

  static void append_utf8(std::string& out, std::uint32_t code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::uint32_t parse_hex4() {
    std::uint32_t code = 0;
    const char* begin = text_.data() + pos_;
    if (text_.size() - pos_ < 4) fail("bad \\u escape");
    const auto [ptr, ec] = std::from_chars(begin, begin + 4, code, 16);
    if (ec != std::errc() || ptr != begin + 4) fail("bad \\u escape");
    pos_ += 4;
    return code;
  }

  std::string parse_string() {
    ++pos_;  // opening quote
    std::string out;
    for (;;) {
      if (pos_ >= text_.size()) fail("unterminated string");
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (c == '\n') fail("unterminated string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) fail("unterminated string");
      const char escape = text_[pos_++];
      switch (escape) {
        case '"':
        case '\\':
        case '/':
          out += escape;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          std::uint32_t code = parse_hex4();
          // A surrogate pair encodes one code point beyond the basic plane.
          if (code >= 0xD800 && code < 0xDC00 && consume_word("\\u")) {
            const std::uint32_t low = parse_hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("bad surrogate pair");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
          append_utf8(out, code);
          break;
        }
        default:
          fail("bad escape in string");
      }
    }
  }

  std::string_view text_;
  const std::string& path_;
  std::size_t pos_ = 0;
  std::int64_t line_ = 1;
};

}  // namespace

JsonValue parse_json(std::string_view text, const std::string& path) {
  return JsonParser(text, path).parse_document();
}

}  // namespace geoskel::detail
