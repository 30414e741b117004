// files read as input: only a regular file, opened without waiting (a FIFO or a device given
// as a file never blocks a run), and one line naming the path and the reason when it cannot be.
#ifndef HBAL_MODEL_UTIL_INPUT_FILE_H_
#define HBAL_MODEL_UTIL_INPUT_FILE_H_

#include <string>

namespace hbal {

// throws Error when path is no regular file hbal can open: "PATH: cannot open file: REASON",
// "PATH: is a folder, not a file", "PATH: is a FIFO, not a regular file" (a device, a socket)
void CheckInputFile(const std::string& path);

// the whole text of the regular file at path: CheckInputFile's errors, and "PATH: cannot read
// file: REASON"
std::string ReadInputFile(const std::string& path);

// "a FIFO", "a folder", ... for an st_mode that is no regular file ("" for one)
std::string FileKind(unsigned mode);

}  // namespace hbal

#endif  // HBAL_MODEL_UTIL_INPUT_FILE_H_
