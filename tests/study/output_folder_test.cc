#include "study/output_folder.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "temp_dir.h"

namespace hbal {
namespace {

namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = folder_.path();
    run_ = dir_ + "/run";
  }
  void Touch(const std::string& path) {
    fs::create_directories(fs::path(path).parent_path());
    std::ofstream(path) << "x";
  }
  void WriteManifest(const std::string& files) {
    fs::create_directories(run_);
    std::ofstream(run_ + "/manifest.json") << "{\"files\": " << files << "}";
  }
  hbal::testing::ScopedTempDir folder_{"output_folder"};  // removed with the fixture
  std::string dir_, run_;
};

TEST_F(OutputFolderTest, ARunRemovesWhatTheLastListedAndNothingElse) {
  {
    OutputFolder folder(run_);
    EXPECT_TRUE(folder.created());
    folder.List({run_ + "/summary.json", run_ + "/snapshots/", run_ + "/snapshots/t_0.png"});
    Touch(run_ + "/summary.json");
    Touch(run_ + "/snapshots/t_0.png");
    folder.Finish();
  }
  Touch(run_ + "/notes.txt");  // the user's
  EXPECT_EQ(ReadManifest(run_),
            (std::vector<std::string>{"summary.json", "snapshots/", "snapshots/t_0.png"}));
  OutputFolder next(run_);
  EXPECT_FALSE(next.created());
  EXPECT_FALSE(fs::exists(run_ + "/summary.json"));
  EXPECT_FALSE(fs::exists(run_ + "/snapshots"));  // emptied, so removed
  EXPECT_TRUE(fs::exists(run_ + "/notes.txt"));
  EXPECT_TRUE(ReadManifest(run_).empty());  // this run has listed nothing yet
}

TEST_F(OutputFolderTest, FinishListsOnlyTheFilesThatExist) {
  OutputFolder folder(run_);
  folder.List({run_ + "/q.png", run_ + "/forces.png"});
  Touch(run_ + "/q.png");
  folder.Finish();
  EXPECT_EQ(ReadManifest(run_), std::vector<std::string>{"q.png"});
}

TEST_F(OutputFolderTest, AManifestCannotRemoveAnythingOutsideTheFolder) {
  Touch(dir_ + "/outside.txt");
  Touch(dir_ + "/elsewhere/victim.txt");
  fs::create_directories(run_);
  // a folder of the run replaced by a link to another folder: not followed
  fs::create_directory_symlink(dir_ + "/elsewhere", run_ + "/snapshots");
  WriteManifest("[\"../outside.txt\", \"" + dir_ + "/outside.txt\", \"./x/../../outside.txt\", "
                "\"snapshots/victim.txt\", \"\", 7, \"manifest.json\"]");
  EXPECT_TRUE(ReadManifest(run_) == std::vector<std::string>{"snapshots/victim.txt"});
  OutputFolder folder(run_);
  EXPECT_TRUE(fs::exists(dir_ + "/outside.txt"));
  EXPECT_TRUE(fs::exists(dir_ + "/elsewhere/victim.txt"));
  EXPECT_THROW(folder.List({dir_ + "/outside.txt"}), Error);
  EXPECT_THROW(folder.List({run_ + "/../outside.txt"}), Error);
}

TEST_F(OutputFolderTest, AManifestThatIsNotOneIsAnErrorNamingIt) {
  fs::create_directories(run_);
  std::ofstream(run_ + "/manifest.json") << "not json";
  try {
    OutputFolder folder(run_);
    FAIL() << "no error for a broken manifest";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(run_ + "/manifest.json: not a manifest of hbal", 0), 0u)
        << e.what();
  }
}

TEST_F(OutputFolderTest, ASecondHolderOfTheFolderIsRefusedWithOneLine) {
  OutputFolder first(run_ + "/");  // a trailing slash names the same folder
  EXPECT_EQ(first.path(), run_);
  // flock belongs to the open file: a second one, in this process or another, is refused
  try {
    OutputFolder second(run_);
    FAIL() << "two runs hold one folder";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), run_ + ": another run is using this folder");
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      OutputFolder other(run_);
    } catch (const Error&) {
      _exit(3);
    }
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_EQ(WEXITSTATUS(status), 3);
}

TEST_F(OutputFolderTest, TheLockEndsWithTheFolderObject) {
  { OutputFolder first(run_); }
  OutputFolder again(run_);  // no error
  EXPECT_EQ(again.path(), run_);
}

TEST_F(OutputFolderTest, TemporariesOfDeadProcessesAreRemovedLiveOnesStay) {
  // a pid that has exited: a child reaped
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  const std::string dead = std::to_string(child), live = std::to_string(getpid());
  Touch(run_ + "/.video.mp4.tmp." + dead + ".3");
  Touch(run_ + "/snapshots/.t_00.20.png.tmp." + dead + ".9");
  Touch(run_ + "/.q.png.tmp." + dead);  // the plot scripts' form
  Touch(run_ + "/.summary.json.tmp." + live + ".1");
  Touch(run_ + "/.my.tmp.notes");  // not a temporary's name
  OutputFolder folder(run_);
  EXPECT_FALSE(fs::exists(run_ + "/.video.mp4.tmp." + dead + ".3"));
  EXPECT_FALSE(fs::exists(run_ + "/snapshots/.t_00.20.png.tmp." + dead + ".9"));
  EXPECT_FALSE(fs::exists(run_ + "/.q.png.tmp." + dead));
  EXPECT_TRUE(fs::exists(run_ + "/.summary.json.tmp." + live + ".1"));
  EXPECT_TRUE(fs::exists(run_ + "/.my.tmp.notes"));
}

}  // namespace
}  // namespace hbal
