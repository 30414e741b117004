#include "model/util/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "model/util/error.h"

namespace hbal {
namespace {

// the open descriptor of a regular file; throws otherwise. O_NONBLOCK: a FIFO opens at once
// instead of waiting for a writer, and is then refused
int OpenRegular(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw Error(path + ": cannot open file: " + std::strerror(errno));
  struct stat info;
  if (fstat(fd, &info) != 0) {
    const int reason = errno;
    close(fd);
    throw Error(path + ": cannot open file: " + std::strerror(reason));
  }
  if (S_ISDIR(info.st_mode)) {
    close(fd);
    throw Error(path + ": is a folder, not a file");
  }
  if (!S_ISREG(info.st_mode)) {
    close(fd);
    throw Error(path + ": is " + FileKind(info.st_mode) + ", not a regular file");
  }
  return fd;
}

}  // namespace

std::string FileKind(unsigned mode) {
  if (S_ISREG(mode)) return "";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "an unknown kind of file";
}

void CheckInputFile(const std::string& path) { close(OpenRegular(path)); }

std::string ReadInputFile(const std::string& path) {
  const int fd = OpenRegular(path);
  std::string text;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = read(fd, buffer, sizeof(buffer));
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int reason = errno;
      close(fd);
      throw Error(path + ": cannot read file: " + std::strerror(reason));
    }
    text.append(buffer, static_cast<size_t>(n));
  }
  close(fd);
  return text;
}

}  // namespace hbal
