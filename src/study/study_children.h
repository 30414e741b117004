// a local study's points, each in a child process `hbal study FILE --points k:k+1`, as many at
// once as asked; the folder's lock and the progress line.
#ifndef HBAL_STUDY_STUDY_CHILDREN_H_
#define HBAL_STUDY_STUDY_CHILDREN_H_

#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "study/study_file.h"
#include "study/study_request.h"

namespace hbal {

// one study at a time in a folder: a second local run is refused, not interleaved
class StudyLock {
 public:
  explicit StudyLock(const std::string& out);
  ~StudyLock();
  StudyLock(const StudyLock&) = delete;
  StudyLock& operator=(const StudyLock&) = delete;

 private:
  int fd_ = -1;
};

// points done, failed and the time left, on one line (a terminal) or every tenth (a log)
class StudyProgress {
 public:
  StudyProgress(std::string name, int total, bool quiet);
  void Point(bool failed);

 private:
  std::mutex mutex_;
  std::string name_;
  int total_, done_ = 0, failed_ = 0;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_;
};

// each pending point in a child process of the program at `self`, jobs at a time; a child that
// ends without a record leaves one with its error (a child stopped by a signal leaves none)
void RunInChildren(const StudyRequest& request, const std::vector<StudyPoint>& pending,
                   const std::string& out, const std::string& self, int jobs,
                   StudyProgress* progress);

}  // namespace hbal

#endif  // HBAL_STUDY_STUDY_CHILDREN_H_
