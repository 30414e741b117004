#include "render/subprocess.h"

#include <fcntl.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "model/util/error.h"

extern char** environ;

namespace hbal {
namespace {

constexpr int kChildSlots = 16;
constexpr long kPollNanoseconds = 10 * 1000 * 1000;

// a running child: its pid (0 when free) and the signal that stops it
struct ChildSlot {
  std::atomic<pid_t> pid{0};
  std::atomic<int> stop_signal{SIGTERM};
};
ChildSlot children[kChildSlots];
// set by StopChildren, for good: a child started after it is stopped at once (a study's worker
// thread may start one while the signal handler stops the others)
std::atomic<bool> stopping{false};

bool Register(pid_t pid, int stop_signal) {
  for (ChildSlot& slot : children) {
    pid_t expected = 0;
    if (!slot.pid.compare_exchange_strong(expected, pid)) continue;
    // read only by the signal handler, which cannot run now (signals blocked, main thread)
    slot.stop_signal.store(stop_signal);
    return true;
  }
  return false;
}

void Unregister(pid_t pid) {
  for (ChildSlot& slot : children) {
    pid_t expected = pid;
    if (slot.pid.compare_exchange_strong(expected, 0)) return;
  }
}

bool Registered(pid_t pid) {
  for (const ChildSlot& slot : children) {
    if (slot.pid.load() == pid) return true;
  }
  return false;
}

// async-signal-safe: true while pid has not exited (it stays a zombie, not reaped)
bool Running(pid_t pid) {
  siginfo_t info;
  info.si_pid = 0;
  while (waitid(P_PID, pid, &info, WEXITED | WNOHANG | WNOWAIT) != 0) {
    if (errno != EINTR) return false;  // ECHILD: already reaped
  }
  return info.si_pid == 0;
}

void Sleep(long nanoseconds) {
  timespec pause = {0, nanoseconds};
  nanosleep(&pause, nullptr);
}

// async-signal-safe: waits up to the grace period for pid to exit
void AwaitExit(pid_t pid) {
  const int polls = static_cast<int>(kStopGraceSeconds * 1e9 / kPollNanoseconds);
  for (int i = 0; i < polls && Running(pid); ++i) Sleep(kPollNanoseconds);
}

void CloseFd(int* fd) {
  if (*fd >= 0) close(*fd);
  *fd = -1;
}

int OpenAppend(const std::string& path, const std::string& program) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot open " + program + "'s output (" +
                          std::strerror(errno) + ")");
  return fd;
}

// the file descriptors the child gets as 0, 1 and 2, and the parent's ends of its pipes;
// closes whatever it still holds when destroyed
struct ChildFds {
  int in = -1, out = -1, err = -1;  // the child's ends (-1: inherit ours)
  int stdin_write = -1, stdout_read = -1;
  bool err_is_out = false;
  ~ChildFds() {
    for (int* fd : {&in, &out, &err, &stdin_write, &stdout_read}) CloseFd(fd);
  }
};

void MakePipe(int* read_end, int* write_end, const std::string& program) {
  int ends[2];
  if (pipe2(ends, O_CLOEXEC) != 0) {
    throw Error(program + ": cannot make a pipe (" + std::strerror(errno) + ")");
  }
  *read_end = ends[0];
  *write_end = ends[1];
}

void OpenChildFds(const SubprocessOptions& options, const std::string& program, ChildFds* fds) {
  if (options.stdin_pipe) {
    MakePipe(&fds->in, &fds->stdin_write, program);
  } else {
    fds->in = open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (fds->in < 0) throw Error("/dev/null: cannot open (" + std::string(std::strerror(errno)) + ")");
  }
  if (options.stdout_pipe) {
    MakePipe(&fds->stdout_read, &fds->out, program);
  } else if (!options.stdout_file.empty()) {
    fds->out = OpenAppend(options.stdout_file, program);
  }
  if (!options.stderr_file.empty()) {
    if (options.stderr_file == options.stdout_file) {
      fds->err_is_out = true;
    } else {
      fds->err = OpenAppend(options.stderr_file, program);
    }
  }
}

// posix_spawn's file actions and attributes, destroyed with it
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  SpawnSetup(const ChildFds& fds, const sigset_t& mask) {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
    posix_spawn_file_actions_adddup2(&actions, fds.in, 0);
    if (fds.out >= 0) posix_spawn_file_actions_adddup2(&actions, fds.out, 1);
    if (fds.err_is_out) posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (fds.err >= 0) posix_spawn_file_actions_adddup2(&actions, fds.err, 2);
    // the child starts with our mask from before the spawn and default handlers for the
    // signals we handle or block (SIGHUP as it was: handled, exec resets it; ignored under
    // nohup, it stays ignored)
    sigset_t defaults;
    sigemptyset(&defaults);
    for (int s : {SIGINT, SIGTERM, SIGPIPE}) sigaddset(&defaults, s);
    posix_spawnattr_setsigmask(&attributes, &mask);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
};

// SIGINT, SIGTERM and SIGHUP blocked while it lives: a child is registered before a handler
// can run
class StopSignalsBlocked {
 public:
  StopSignalsBlocked() {
    sigset_t block;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigaddset(&block, SIGHUP);
    pthread_sigmask(SIG_BLOCK, &block, &old_);
  }
  ~StopSignalsBlocked() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  const sigset_t& old() const { return old_; }

 private:
  sigset_t old_;
};

}  // namespace

std::string ExitStatus::Describe() const {
  return signaled ? "was killed by signal " + std::to_string(code)
                  : "exited with status " + std::to_string(code);
}

Subprocess::Subprocess(const std::vector<std::string>& argv, const SubprocessOptions& options)
    : program_(argv.empty() ? "" : argv[0]), stop_signal_(options.stop_signal) {
  if (argv.empty() || program_.empty()) throw Error("subprocess: no program given");
  ChildFds fds;
  OpenChildFds(options, program_, &fds);
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  {
    StopSignalsBlocked blocked;
    SpawnSetup setup(fds, blocked.old());
    const int error =
        posix_spawnp(&pid_, program_.c_str(), &setup.actions, &setup.attributes, args.data(),
                     environ);
    if (error != 0) {
      pid_ = -1;
      throw Error(program_ + ": cannot start (" + std::strerror(error) + ")");
    }
    if (!Register(pid_, stop_signal_)) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
      throw Error(program_ + ": more than " + std::to_string(kChildSlots) +
                  " programs running at once");
    }
    // registered before this check: a StopChildren that set the flag later sees the child
    if (stopping.load()) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      Unregister(pid_);
      pid_ = -1;
      throw Error(program_ + ": not started: stopping");
    }
  }
  stdin_fd_ = fds.stdin_write;
  fds.stdin_write = -1;
  stdout_fd_ = fds.stdout_read;
  fds.stdout_read = -1;
}

Subprocess::~Subprocess() {
  if (pid_ > 0 && !waited_) Stop();
  CloseFd(&stdin_fd_);
  CloseFd(&stdout_fd_);
}

bool Subprocess::Write(const void* data, std::size_t size) {
  if (stdin_fd_ < 0) return false;
  // SIGPIPE blocked for this thread, so a child that stopped reading gives EPIPE instead of
  // killing us; a SIGPIPE raised meanwhile is consumed before unblocking
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  const char* next = static_cast<const char*>(data);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = write(stdin_fd_, next, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    next += n;
    size -= static_cast<std::size_t>(n);
  }
  sigset_t pending;
  sigpending(&pending);
  if (sigismember(&pending, SIGPIPE) && !sigismember(&old_set, SIGPIPE)) {
    const timespec zero = {0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

void Subprocess::CloseStdin() { CloseFd(&stdin_fd_); }

std::string Subprocess::ReadStdout() {
  std::string out;
  char buffer[4096];
  while (stdout_fd_ >= 0) {
    const ssize_t n = read(stdout_fd_, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  CloseFd(&stdout_fd_);
  return out;
}

ExitStatus Subprocess::Wait() {
  if (waited_ || pid_ <= 0) return status_;
  CloseStdin();
  if (!Registered(pid_)) {
    // reaped by StopChildren: its status is gone, and the pid may be another process's now
    waited_ = true;
    status_ = {SIGKILL, true};
    return status_;
  }
  // waited for without reaping, so the pid stays ours while it is registered
  siginfo_t info;
  while (waitid(P_PID, pid_, &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
  }
  Unregister(pid_);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  waited_ = true;
  status_.signaled = WIFSIGNALED(status);
  status_.code = status_.signaled ? WTERMSIG(status) : WEXITSTATUS(status);
  return status_;
}

ExitStatus Subprocess::Stop() {
  if (waited_ || pid_ <= 0) return status_;
  CloseStdin();
  if (!Registered(pid_)) return Wait();
  kill(pid_, stop_signal_);
  if (stop_signal_ != SIGKILL) {
    AwaitExit(pid_);
    if (Running(pid_)) kill(pid_, SIGKILL);
  }
  return Wait();
}

void StopChildren() {
  stopping.store(true);
  for (ChildSlot& slot : children) {
    const pid_t pid = slot.pid.load();
    if (pid > 0) kill(pid, slot.stop_signal.load());
  }
  for (ChildSlot& slot : children) {
    const pid_t pid = slot.pid.load();
    if (pid <= 0) continue;
    AwaitExit(pid);
    if (Running(pid)) kill(pid, SIGKILL);
    while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
    slot.pid.store(0);
  }
}

std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

int RunningChildren() {
  int n = 0;
  for (const ChildSlot& slot : children) n += slot.pid.load() > 0;
  return n;
}

}  // namespace hbal
