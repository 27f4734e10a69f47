// Reads a whole file (POSIX open/fstat/read, for a reliable errno and directory check) or a
// whole stream into a string.
#include "read/read_file_contents.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "geoskel/error.hpp"

namespace geoskel::detail {
namespace {

std::string errno_text() { return std::strerror(errno); }

// Closes the descriptor on every path out of read_file_contents.
struct FileDescriptor {
  int fd = -1;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_file_contents(const std::string& path) {
  FileDescriptor file;
  file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (file.fd < 0) throw Error(ErrorKind::kIo, "cannot open: " + errno_text(), path);
  struct stat info {};
  if (::fstat(file.fd, &info) != 0)
    throw Error(ErrorKind::kIo, "cannot read: " + errno_text(), path);
  if (S_ISDIR(info.st_mode)) throw Error(ErrorKind::kIo, "is a directory", path);

  // The size is only a hint (pipes report 0, files may grow): read until end of file. One byte
  // more than the size lets the first read-ahead see end of file without growing the buffer.
  std::string contents;
  contents.resize(S_ISREG(info.st_mode) && info.st_size > 0
                      ? static_cast<std::size_t>(info.st_size) + 1
                      : std::size_t{1} << 16);
  std::size_t size = 0;
  for (;;) {
    if (size == contents.size()) contents.resize(2 * contents.size());
    const ssize_t got = ::read(file.fd, contents.data() + size, contents.size() - size);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw Error(ErrorKind::kIo, "cannot read: " + errno_text(), path);
    }
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
  }
  contents.resize(size);
  return contents;
}

std::string read_stream_contents(std::istream& in, const std::string& path) {
  std::string contents;
  // A seekable stream (a file) tells its size, so the bulk is read in one call without
  // regrowing; whatever follows (or a pipe's whole contents) is read in chunks.
  const std::istream::pos_type start = in.tellg();
  if (start != std::istream::pos_type(-1) && in.seekg(0, std::ios::end)) {
    const std::istream::pos_type end = in.tellg();
    in.seekg(start);
    if (end != std::istream::pos_type(-1) && end > start) {
      contents.resize(static_cast<std::size_t>(end - start));
      in.read(contents.data(), static_cast<std::streamsize>(contents.size()));
      contents.resize(static_cast<std::size_t>(in.gcount()));
    }
  }
  in.clear(in.rdstate() & ~std::ios::failbit);
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    contents.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw Error(ErrorKind::kIo, "cannot read stream", path);
  return contents;
}

}  // namespace geoskel::detail
