#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace geoskel {

/// What went wrong, so that a caller can react without parsing the message.
enum class ErrorKind {
  kIo,           ///< the file could not be opened, read or written
  kFormat,       ///< the file's contents do not follow its format
  kBadGeometry,  ///< the points cannot be skeletonized (too few, non-finite, all identical)
  kBadParams,    ///< a parameter is out of its valid range
  kLimit,        ///< the input exceeds a configured limit (points, memory)
};

/// The one error type of the library. Thrown only at the edges: readers, writers, parameter
/// checks and the entry point. what() reads "PATH:LINE: MESSAGE", with PATH and LINE omitted
/// where unknown, so that a command-line tool can print it as its one line on stderr.
class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string message, std::string path = {}, std::int64_t line = 0)
      : std::runtime_error(compose(path, line, message)),
        kind_(kind),
        path_(std::move(path)),
        line_(line),
        message_(std::move(message)) {}

  ErrorKind kind() const { return kind_; }
  const std::string& path() const { return path_; }
  /// 1-based line number in a text file; 0 where it does not apply.
  std::int64_t line() const { return line_; }
  /// The message without path and line.
  const std::string& message() const { return message_; }

 private:
  static std::string compose(const std::string& path, std::int64_t line, const std::string& msg) {
    std::string out;
    if (!path.empty()) out += path + ": ";
    if (line > 0) out += "line " + std::to_string(line) + ": ";
    return out + msg;
  }

  ErrorKind kind_;
  std::string path_;
  std::int64_t line_;
  std::string message_;
};

}  // namespace geoskel
