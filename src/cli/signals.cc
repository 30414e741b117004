#include "cli/signals.h"

#include <sys/syscall.h>
#include <unistd.h>

#include <csignal>

#include "model/util/output_file.h"
#include "render/subprocess.h"

namespace hbal {
namespace {

// async-signal-safe only. a signal that lands on another thread (the renderer's) is sent on to
// the main thread, so the program is stopped where it is while the handler cleans up
void OnStopSignal(int signal) {
  const pid_t pid = getpid();
  if (syscall(SYS_gettid) != pid) {
    syscall(SYS_tgkill, pid, pid, signal);
    return;
  }
  StopChildren();
  RemoveTemporaries();
  _exit(128 + signal);
}

}  // namespace

void InstallSignalHandlers() {
  struct sigaction action = {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace hbal
