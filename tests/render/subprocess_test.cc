#include "render/subprocess.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "temp_dir.h"

namespace hbal {
namespace {

namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool Alive(pid_t pid) { return kill(pid, 0) == 0 || errno != ESRCH; }

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class SubprocessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = folder_.path();
  }
  void TearDown() override {
    EXPECT_EQ(RunningChildren(), 0);  // every child reaped and forgotten
  }
  hbal::testing::ScopedTempDir folder_{"subprocess"};  // removed with the fixture
  std::string dir_;
};

TEST_F(SubprocessTest, ArgumentsReachTheProgramVerbatimWithoutAShell) {
  // what a shell would expand or split: quote, space, $(...), ;, a non-ascii letter
  const std::string hostile = dir_ + "/Bob's runs; $(touch " + dir_ + "/PWNED) é";
  SubprocessOptions options;
  options.stdout_pipe = true;
  Subprocess printf({"printf", "[%s]\\n", hostile, "two words"}, options);
  EXPECT_EQ(printf.ReadStdout(), "[" + hostile + "]\n[two words]\n");
  EXPECT_TRUE(printf.Wait().ok());
  EXPECT_FALSE(fs::exists(dir_ + "/PWNED"));
}

TEST_F(SubprocessTest, ExitStatusAndSignalAreReported) {
  const ExitStatus failed = Subprocess({"sh", "-c", "exit 3"}).Wait();
  EXPECT_FALSE(failed.ok());
  EXPECT_FALSE(failed.signaled);
  EXPECT_EQ(failed.code, 3);
  EXPECT_EQ(failed.Describe(), "exited with status 3");
  const ExitStatus killed = Subprocess({"sh", "-c", "kill -9 $$"}).Wait();
  EXPECT_TRUE(killed.signaled);
  EXPECT_EQ(killed.code, SIGKILL);
  EXPECT_EQ(killed.Describe(), "was killed by signal 9");
}

TEST_F(SubprocessTest, StdoutAndStderrAreAppendedToOneFile) {
  const std::string log = dir_ + "/plot.log";
  SubprocessOptions options;
  options.stdout_file = log;
  options.stderr_file = log;
  for (const char* word : {"first", "second"}) {
    EXPECT_TRUE(Subprocess({"sh", "-c", "echo out-$0; echo err-$0 >&2", word}, options).Wait().ok());
  }
  EXPECT_EQ(Read(log), "out-first\nerr-first\nout-second\nerr-second\n");
}

TEST_F(SubprocessTest, StdinPipeCarriesEveryByte) {
  const std::string out = dir_ + "/copy";
  SubprocessOptions options;
  options.stdin_pipe = true;
  options.stdout_file = out;
  Subprocess cat({"cat"}, options);
  const std::string data(1 << 20, 'x');  // more than a pipe holds: writes block and resume
  EXPECT_TRUE(cat.Write(data.data(), data.size()));
  EXPECT_TRUE(cat.Wait().ok());  // Wait closes stdin: cat sees the end
  EXPECT_EQ(fs::file_size(out), data.size());
}

TEST_F(SubprocessTest, WritingToAChildThatStoppedReadingFailsWithoutSigpipe) {
  SubprocessOptions options;
  options.stdin_pipe = true;
  options.stdout_file = "/dev/null";
  Subprocess head({"head", "-c", "1"}, options);
  const std::string data(1 << 20, 'x');
  // head exits after one byte; the rest gives EPIPE, not a SIGPIPE that kills this test
  EXPECT_FALSE(head.Write(data.data(), data.size()));
  EXPECT_TRUE(head.Wait().ok());
}

TEST_F(SubprocessTest, MissingProgramThrowsNamingIt) {
  try {
    Subprocess({"hbal-no-such-program"});
    FAIL() << "no error for a missing program";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("hbal-no-such-program: cannot start", 0), 0u)
        << e.what();
  }
  SubprocessOptions missing_log;
  missing_log.stdout_file = dir_ + "/missing/log";
  EXPECT_THROW(Subprocess({"true"}, missing_log), Error);
}

TEST_F(SubprocessTest, DestructorStopsAndReapsARunningChild) {
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  {
    Subprocess sleeper({"sleep", "30"});
    pid = sleeper.pid();
    EXPECT_EQ(RunningChildren(), 1);
  }
  // SIGTERM ends sleep at once: well inside the 2 s grace (a loaded machine: 1 s of slack)
  EXPECT_LT(SecondsSince(start), 1.0);
  EXPECT_FALSE(Alive(pid));  // reaped, not a zombie
}

TEST_F(SubprocessTest, AChildIgnoringTheStopSignalIsKilledAfterTheGracePeriod) {
  Subprocess ignores_term({"sh", "-c", "trap '' TERM; while :; do sleep 0.05; done"});
  usleep(200 * 1000);  // the trap set
  const auto start = std::chrono::steady_clock::now();
  const ExitStatus status = ignores_term.Stop();
  const double seconds = SecondsSince(start);
  EXPECT_TRUE(status.signaled);
  EXPECT_EQ(status.code, SIGKILL);
  EXPECT_GE(seconds, kStopGraceSeconds - 0.05);  // polled every 10 ms
  EXPECT_LT(seconds, kStopGraceSeconds + 1.0);
}

TEST_F(SubprocessTest, StopChildrenEndsEveryRegisteredChild) {
  SubprocessOptions kill_at_once;
  kill_at_once.stop_signal = SIGKILL;
  Subprocess a({"sleep", "30"});
  Subprocess b({"sleep", "30"}, kill_at_once);
  EXPECT_EQ(RunningChildren(), 2);
  StopChildren();  // what the signal handler calls
  EXPECT_EQ(RunningChildren(), 0);
  EXPECT_FALSE(Alive(a.pid()));
  EXPECT_FALSE(Alive(b.pid()));
  // from then on (the process is exiting) a child another thread starts is stopped at once:
  // a study's worker cannot leave an orphan running after its parent
  EXPECT_THROW(Subprocess({"sleep", "30"}), Error);
  EXPECT_EQ(RunningChildren(), 0);
}

}  // namespace
}  // namespace hbal
