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
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, signal);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // a closed terminal (SIGHUP) ends a run as ^C and kill do; under nohup (SIGHUP ignored) the
  // run goes on
  struct sigaction hangup = {};
  if (sigaction(SIGHUP, nullptr, &hangup) == 0 && hangup.sa_handler != SIG_IGN) {
    sigaction(SIGHUP, &action, nullptr);
  }
}

}  // namespace hbal
