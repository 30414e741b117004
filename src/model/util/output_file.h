// files written whole or not at all, through unique temporaries beside them that a signal
// handler can remove.
#ifndef HBAL_MODEL_UTIL_OUTPUT_FILE_H_
#define HBAL_MODEL_UTIL_OUTPUT_FILE_H_

#include <cstdio>
#include <string>

namespace hbal {

// hbal's temporaries are ".hbal-tmp.<pid>.<n>.<name>" (kTemporaryPrefix, the writer's pid, a
// counter, the file's name), and only these: a next run removes those of dead processes
// (study/output_folder.h), and a user's file of another name is never taken for one
inline constexpr const char* kTemporaryPrefix = ".hbal-tmp.";

// a unique temporary beside `path` ("<dir>/.hbal-tmp.<pid>.<n>.<name>"), registered so that a
// signal handler can remove it; ReleaseTemporary forgets it once renamed or removed. throws
// Error naming path when it has no file name, is too long or too many are registered at once
std::string UniqueTemporaryPath(const std::string& path);
// the pid in a temporary's file name of that form, 0 for any other name
long TemporaryOwner(const std::string& name);

// throws Error naming path when it exists and is no regular file (a device, a FIFO, a symbolic
// link, a folder): a file written through a temporary replaces only a regular file, never a
// device node or a link with a file of its own
void CheckReplaceable(const std::string& path);
void ReleaseTemporary(const std::string& temporary);
// async-signal-safe: unlinks every registered temporary (fixed-size static table, no malloc)
void RemoveTemporaries();
// the number registered now (for tests)
int RegisteredTemporaries();

// a file written whole or not at all: streams into a unique temporary, Commit() flushes,
// closes and renames it to path; destroyed uncommitted it removes the temporary.
class AtomicFile {
 public:
  // throws Error naming path (CheckReplaceable, or the temporary cannot be made)
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // null once committed
  std::FILE* stream() { return stream_; }
  // throws Error naming path when a write failed or the rename fails; the temporary is gone
  // either way
  void Commit();
  const std::string& path() const { return path_; }
  const std::string& temporary() const { return temporary_; }

 private:
  // closes and removes the temporary
  void Discard();

  std::string path_;
  std::string temporary_;
  std::FILE* stream_ = nullptr;
};

// `text` to path through an AtomicFile; throws Error naming the path
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace hbal

#endif  // HBAL_MODEL_UTIL_OUTPUT_FILE_H_
