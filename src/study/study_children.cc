#include "study/study_children.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "model/util/output_file.h"
#include "render/subprocess.h"
#include "study/study_points.h"

namespace hbal {

StudyLock::StudyLock(const std::string& out) {
  const std::string path = out + "/.study.lock";
  fd_ = open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path + ": cannot open the study's lock file");
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    close(fd_);
    throw Error(out + ": another hbal study is writing this folder");
  }
}

StudyLock::~StudyLock() { close(fd_); }

StudyProgress::StudyProgress(std::string name, int total, bool quiet)
    : name_(std::move(name)), total_(total), quiet_(quiet), terminal_(isatty(2)),
      start_(std::chrono::steady_clock::now()) {}

void StudyProgress::Point(bool failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  failed_ += failed;
  if (quiet_ || total_ == 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double left = elapsed / done_ * (total_ - done_);
  if (terminal_) {
    std::fprintf(stderr, "\rstudy %s: %d/%d points, %d failed, %.0f s left   ", name_.c_str(),
                 done_, total_, failed_, left);
    if (done_ == total_) std::fprintf(stderr, "\n");
  } else if (done_ * 10 / total_ != (done_ - 1) * 10 / total_) {
    std::fprintf(stderr, "study %s: %d/%d points, %d failed, %.0f s left\n", name_.c_str(),
                 done_, total_, failed_, left);
  }
  std::fflush(stderr);
}

void RunInChildren(const StudyRequest& request, const std::vector<StudyPoint>& pending,
                   const std::string& out, const std::string& self, int jobs,
                   StudyProgress* progress) {
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < pending.size(); i = next++) {
      const StudyPoint& point = pending[i];
      const std::string log = out + "/" + PointFolder(point.index) + ".log";
      std::vector<std::string> argv = {self, "study", request.file, "--out", out, "--points",
                                       std::to_string(point.index) + ":" +
                                           std::to_string(point.index + 1),
                                       "--quiet", "--parent", std::to_string(getpid())};
      if (request.force) argv.push_back("--force");
      SubprocessOptions options;
      options.stdout_file = log;
      options.stderr_file = log;  // its warnings and a last error line, for the record
      std::error_code error;
      std::filesystem::remove(log, error);
      ExitStatus status;
      std::string failure;
      try {
        status = Subprocess(argv, options).Wait();
      } catch (const Error& e) {
        failure = e.what();
      }
      // a child stopped by our signal handler (or by its own) leaves the point to a rerun
      const bool stopped = status.signaled
                               ? status.code == SIGTERM || status.code == SIGINT ||
                                     status.code == SIGKILL
                               : status.code == 128 + SIGINT || status.code == 128 + SIGTERM;
      if (stopped || failure.find("stopping") != std::string::npos) continue;
      nlohmann::json record = ReadPointRecord(point, out);
      if (record.is_null() || (!status.ok() && failure.empty())) {
        if (failure.empty()) failure = "the point's process " + status.Describe();
        const std::string last = LastLine(log);
        WritePointError(point, out, failure + (last.empty() ? "" : ": " + last));
        record = ReadPointRecord(point, out);
      }
      progress->Point(!record["error"].is_null());
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
}

}  // namespace hbal
