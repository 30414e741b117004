#include "model/util/output_file.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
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

// the names in a folder, sorted
std::vector<std::string> Names(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// a fresh folder under the build's test_tmp (or $TMPDIR), removed with its files
class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = folder_.path();
    registered_ = RegisteredTemporaries();
  }
  void TearDown() override {
    // every test gives back what it registered
    EXPECT_EQ(RegisteredTemporaries(), registered_);
  }
  hbal::testing::ScopedTempDir folder_{"output_file"};  // removed with the fixture
  std::string dir_;
  int registered_ = 0;
};

TEST_F(OutputFileTest, TemporaryIsHiddenBesideThePathNamedByPidAndUnique) {
  const std::string path = dir_ + "/video.mp4";
  const std::string a = UniqueTemporaryPath(path);
  const std::string b = UniqueTemporaryPath(path);
  EXPECT_EQ(RegisteredTemporaries(), registered_ + 2);
  const std::string prefix = dir_ + "/.hbal-tmp." + std::to_string(getpid()) + ".";
  EXPECT_EQ(a.rfind(prefix, 0), 0u) << a;
  EXPECT_EQ(b.rfind(prefix, 0), 0u) << b;
  EXPECT_EQ(a.substr(a.size() - 10), ".video.mp4") << a;
  EXPECT_NE(a, b);
  // its own name gives the pid back
  EXPECT_EQ(TemporaryOwner(a.substr(dir_.size() + 1)), getpid());
  ReleaseTemporary(a);
  ReleaseTemporary(b);
  // a bare name stays in the working directory
  const std::string bare = UniqueTemporaryPath("x.png");
  EXPECT_EQ(bare.rfind(".hbal-tmp.", 0), 0u) << bare;
  ReleaseTemporary(bare);
  EXPECT_THROW(UniqueTemporaryPath(dir_ + "/"), Error);
}

TEST_F(OutputFileTest, CommitRenamesAndLeavesOnlyTheFile) {
  const std::string path = dir_ + "/a.csv";
  {
    AtomicFile file(path);
    std::fputs("t,x\n0,1\n", file.stream());
    EXPECT_FALSE(fs::exists(path));  // nothing under the name until committed
    EXPECT_TRUE(fs::exists(file.temporary()));
    file.Commit();
  }
  EXPECT_EQ(Read(path), "t,x\n0,1\n");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"a.csv"});
}

TEST_F(OutputFileTest, UncommittedKeepsTheOldFileAndRemovesTheTemporary) {
  const std::string path = dir_ + "/summary.json";
  WriteFileAtomically(path, "old\n");
  {
    AtomicFile file(path);
    std::fputs("half a new file", file.stream());
  }  // destroyed without Commit, as when an exception unwinds
  EXPECT_EQ(Read(path), "old\n");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"summary.json"});
}

TEST_F(OutputFileTest, MissingFolderThrowsNamingThePathAndRegistersNothing) {
  const std::string path = dir_ + "/missing/a.png";
  try {
    AtomicFile file(path);
    FAIL() << "no error for a missing folder";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write file", 0), 0u) << e.what();
  }
  EXPECT_THROW(WriteFileAtomically(path, "x"), Error);
}

TEST_F(OutputFileTest, RenameOntoAFolderThrowsAndRemovesTheTemporary) {
  // a non-empty folder at the path: the temporary is written, the rename fails
  fs::create_directories(dir_ + "/sub/inner");
  EXPECT_THROW(WriteFileAtomically(dir_ + "/sub", "x"), Error);
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"sub"});
}

TEST_F(OutputFileTest, TemporaryOwnerReadsOnlyHbalsOwnForm) {
  EXPECT_EQ(TemporaryOwner(".hbal-tmp.123.4.video.mp4"), 123);
  EXPECT_EQ(TemporaryOwner(".hbal-tmp.123.0.q.png"), 123);  // the plot scripts'
  // lookalikes of a user's (issue 34, item 6), the old form, a pid without a name after it
  for (const char* name : {".backup.tmp.999999", ".vimrc.tmp.4000000.1", ".holiday.tmp.123456",
                           ".video.mp4.tmp.123.4", ".hbal-tmp.123.4", ".hbal-tmp.123.4.",
                           ".hbal-tmp.-1.4.x", ".hbal-tmp.1234567890.4.x", "hbal-tmp.1.2.x",
                           ".hbal-tmp.12a.4.x", ".hbal-tmp..4.x"}) {
    EXPECT_EQ(TemporaryOwner(name), 0) << name;
  }
}

// issue 34, item 3: `-o /dev/full`, a FIFO or a link as the output was replaced by a file
TEST_F(OutputFileTest, ADeviceAFifoOrALinkIsNeverReplaced) {
  const std::string fifo = dir_ + "/fifo", link = dir_ + "/link", target = dir_ + "/target";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink(target, link);
  std::vector<std::string> paths = {fifo, link};
  // a character device of its own (/dev/full's numbers), where this process may make one
  const std::string device = dir_ + "/full";
  if (mknod(device.c_str(), S_IFCHR | 0600, makedev(1, 7)) == 0) paths.push_back(device);
  for (const std::string& path : paths) {
    try {
      WriteFileAtomically(path, "x");
      FAIL() << "replaced " << path;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": is a ", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("hbal replaces only a regular file"),
                std::string::npos) << e.what();
    }
  }
  struct stat info;
  ASSERT_EQ(lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  ASSERT_EQ(lstat(link.c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode));
  EXPECT_FALSE(fs::exists(target));
  if (paths.size() == 3) {
    ASSERT_EQ(lstat(device.c_str(), &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode));
  }
  // and one that becomes a FIFO while the file is written: the commit refuses it
  const std::string late = dir_ + "/late";
  AtomicFile file(late);
  std::fputs("x", file.stream());
  ASSERT_EQ(mkfifo(late.c_str(), 0600), 0);
  EXPECT_THROW(file.Commit(), Error);
  ASSERT_EQ(lstat(late.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  EXPECT_EQ(Names(dir_).size(), paths.size() + 1);  // no temporary left
}

TEST_F(OutputFileTest, RemoveTemporariesUnlinksEveryRegisteredOne) {
  AtomicFile a(dir_ + "/a.png");
  AtomicFile b(dir_ + "/b.png");
  std::fputs("x", a.stream());
  EXPECT_EQ(Names(dir_).size(), 2u);
  RemoveTemporaries();
  EXPECT_TRUE(Names(dir_).empty());
  // the file it streamed into is gone: committing it fails, naming the path
  try {
    a.Commit();
    FAIL() << "committed a removed temporary";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(dir_ + "/a.png: ", 0), 0u) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ + "/a.png"));
}

// the handler of a signal, as hbal's: the temporaries removed, then _exit
void RemoveAndExit(int) {
  RemoveTemporaries();
  _exit(7);
}

TEST_F(OutputFileTest, ASignalHandlerRemovesTheTemporariesOfAProcess) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGUSR1, RemoveAndExit);
    AtomicFile file(dir_ + "/trajectory.csv");
    std::fputs("time\n", file.stream());
    std::fflush(file.stream());
    raise(SIGUSR1);
    _exit(1);  // not reached: the handler exits 7
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 7);
  EXPECT_TRUE(Names(dir_).empty());
}

}  // namespace
}  // namespace hbal
