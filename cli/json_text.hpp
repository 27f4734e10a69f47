#pragma once

// A JSON string literal for the commands' one-line JSON reports (batch lines, eval --json).

#include <cstdio>
#include <string>

namespace geoskel::cli {

/// `text` quoted, with quotes, backslashes and control characters escaped.
inline std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace geoskel::cli
