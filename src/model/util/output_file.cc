#include "model/util/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "model/util/error.h"
#include "model/util/input_file.h"

namespace hbal {
namespace {

constexpr int kSlots = 64;           // temporaries open at once: a run has a handful
constexpr int kPathBytes = 4096;     // PATH_MAX on linux, with its terminating zero

// a slot is free, being filled or changed by the program, or holds a temporary the signal
// handler may unlink; the handler reads only kRegistered slots
enum SlotState : int { kFree = 0, kBusy = 1, kRegistered = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathBytes];
};

Slot slots[kSlots];
std::atomic<unsigned long> counter{0};

}  // namespace

std::string UniqueTemporaryPath(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.empty() || name == "." || name == "..") throw Error(path + ": not a file name");
  const std::string temporary = dir + kTemporaryPrefix + std::to_string(getpid()) + "." +
                                std::to_string(counter.fetch_add(1)) + "." + name;
  if (temporary.size() >= kPathBytes) throw Error(path + ": path too long");
  for (Slot& slot : slots) {
    int expected = kFree;
    if (!slot.state.compare_exchange_strong(expected, kBusy)) continue;
    std::memcpy(slot.path, temporary.c_str(), temporary.size() + 1);
    slot.state.store(kRegistered);
    return temporary;
  }
  throw Error(path + ": more than " + std::to_string(kSlots) + " temporary files at once");
}

long TemporaryOwner(const std::string& name) {
  const std::string prefix = kTemporaryPrefix;
  if (name.compare(0, prefix.size(), prefix) != 0) return 0;
  // <pid>.<n>.<name>: digits (no sign, at most 9), a dot, digits, a dot, a name
  size_t at = prefix.size();
  auto digits = [&name, &at]() {
    const size_t start = at;
    while (at < name.size() && name[at] >= '0' && name[at] <= '9') ++at;
    const size_t n = at - start;
    return n > 0 && n <= 9 && at < name.size() && name[at++] == '.';
  };
  const size_t pid_start = at;
  if (!digits()) return 0;
  const long pid = std::stol(name.substr(pid_start, at - 1 - pid_start));
  if (!digits() || at >= name.size()) return 0;
  return pid;
}

void CheckReplaceable(const std::string& path) {
  struct stat info;
  if (lstat(path.c_str(), &info) != 0 || S_ISREG(info.st_mode)) return;
  throw Error(path + ": is " + FileKind(info.st_mode) +
              ": hbal replaces only a regular file (name a new file)");
}

void ReleaseTemporary(const std::string& temporary) {
  for (Slot& slot : slots) {
    if (slot.state.load() != kRegistered || temporary != slot.path) continue;
    slot.state.store(kBusy);
    slot.path[0] = '\0';
    slot.state.store(kFree);
    return;
  }
}

void RemoveTemporaries() {
  for (Slot& slot : slots) {
    if (slot.state.load() == kRegistered) unlink(slot.path);
  }
}

int RegisteredTemporaries() {
  int n = 0;
  for (const Slot& slot : slots) n += slot.state.load() == kRegistered;
  return n;
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  CheckReplaceable(path_);
  temporary_ = UniqueTemporaryPath(path_);
  // "e": close-on-exec, so a child started meanwhile does not hold the file open
  stream_ = std::fopen(temporary_.c_str(), "wbe");
  if (!stream_) {
    const std::string reason = std::strerror(errno);
    ReleaseTemporary(temporary_);
    throw Error(path_ + ": cannot write file (" + reason + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (stream_) Discard();
}

void AtomicFile::Discard() {
  std::fclose(stream_);
  stream_ = nullptr;
  std::remove(temporary_.c_str());
  ReleaseTemporary(temporary_);
}

void AtomicFile::Commit() {
  if (!stream_) throw Error(path_ + ": file already committed");
  std::string reason;
  if (std::fflush(stream_) != 0 || std::ferror(stream_)) {
    reason = std::strerror(errno ? errno : EIO);
  }
  const int closed = std::fclose(stream_);
  stream_ = nullptr;
  if (closed != 0 && reason.empty()) reason = std::strerror(errno);
  if (reason.empty()) {
    // the target may have become a device or a link meanwhile
    try {
      CheckReplaceable(path_);
    } catch (const Error&) {
      std::remove(temporary_.c_str());
      ReleaseTemporary(temporary_);
      throw;
    }
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0) reason = std::strerror(errno);
  }
  if (!reason.empty()) std::remove(temporary_.c_str());
  ReleaseTemporary(temporary_);
  if (!reason.empty()) throw Error(path_ + ": cannot write file (" + reason + ")");
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), file.stream()) != text.size()) {
    throw Error(path + ": cannot write file (" + std::strerror(errno) + ")");
  }
  file.Commit();
}

}  // namespace hbal
