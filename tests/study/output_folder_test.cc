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
  // a manifest as hbal writes it, with `files`
  void WriteManifest(const std::string& files) {
    fs::create_directories(run_);
    std::ofstream(run_ + "/manifest.json")
        << "{\"written_by\": \"hbal\", \"format\": 1, \"files\": " << files << "}";
  }
  hbal::testing::ScopedTempDir folder_{"output_folder"};  // removed with the fixture
  std::string dir_, run_;
};

TEST_F(OutputFolderTest, ARunRemovesWhatTheLastListedAndNothingElse) {
  {
    OutputFolder folder(run_);
    EXPECT_TRUE(folder.created());
    folder.List({run_ + "/summary.json", run_ + "/snapshots/", run_ + "/snapshots/t_00.00.png"});
    Touch(run_ + "/summary.json");
    Touch(run_ + "/snapshots/t_00.00.png");
    folder.Finish();
  }
  Touch(run_ + "/notes.txt");  // the user's
  EXPECT_EQ(ReadManifest(run_),
            (std::vector<std::string>{"summary.json", "snapshots/", "snapshots/t_00.00.png"}));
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
                "\"snapshots/t_00.00.png\", \"\", 7, \"manifest.json\"]");
  Touch(dir_ + "/elsewhere/t_00.00.png");
  EXPECT_TRUE(ReadManifest(run_) == std::vector<std::string>{"snapshots/t_00.00.png"});
  OutputFolder folder(run_);
  EXPECT_TRUE(fs::exists(dir_ + "/outside.txt"));
  EXPECT_TRUE(fs::exists(dir_ + "/elsewhere/victim.txt"));
  EXPECT_TRUE(fs::exists(dir_ + "/elsewhere/t_00.00.png"));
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

// issue 34, item 5: {"name": "my webapp", "files": ["precious.txt", "index.html"]} was obeyed
TEST_F(OutputFolderTest, AManifestHbalDidNotWriteIsRefusedAndNothingRemoved) {
  fs::create_directories(run_);
  Touch(run_ + "/precious.txt");
  Touch(run_ + "/summary.json");
  const std::string foreign =
      "{\"name\": \"my webapp\", \"files\": [\"precious.txt\", \"summary.json\"]}";
  std::ofstream(run_ + "/manifest.json") << foreign;
  try {
    OutputFolder folder(run_);
    FAIL() << "obeyed a manifest hbal did not write";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              run_ + "/manifest.json: not a manifest of hbal (no \"written_by\": \"hbal\"); give "
                     "another output folder, or remove it to reuse this one");
  }
  EXPECT_TRUE(fs::exists(run_ + "/precious.txt"));
  EXPECT_TRUE(fs::exists(run_ + "/summary.json"));
  std::ifstream in(run_ + "/manifest.json");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), foreign);  // untouched
  // a format of another version is refused too
  std::ofstream(run_ + "/manifest.json")
      << "{\"written_by\": \"hbal\", \"format\": 2, \"files\": []}";
  EXPECT_THROW(OutputFolder folder(run_), Error);
}

TEST_F(OutputFolderTest, AManifestListsOnlyTheNamesARunWrites) {
  // hbal's mark, but names hbal never writes: those stay
  WriteManifest("[\"precious.txt\", \"index.html\", \"snapshots/mine.png\", \"summary.json\"]");
  for (const char* name : {"precious.txt", "index.html", "snapshots/mine.png", "summary.json"}) {
    Touch(run_ + "/" + name);
  }
  { OutputFolder folder(run_); }
  EXPECT_TRUE(fs::exists(run_ + "/precious.txt"));
  EXPECT_TRUE(fs::exists(run_ + "/index.html"));
  EXPECT_TRUE(fs::exists(run_ + "/snapshots/mine.png"));
  EXPECT_FALSE(fs::exists(run_ + "/summary.json"));
  for (const char* name : {"summary.json", "trajectory.csv", "video.mp4", "snapshots/",
                           "snapshots/t_00.20.png", "snapshots/t_123.40.png", "plot.log"}) {
    EXPECT_TRUE(IsRunFile(name)) << name;
  }
  for (const char* name : {"precious.txt", "snapshots/t_0.png", "snapshots/t_.20.png",
                           "snapshots/t_00.2x.png", "snapshots/t_00.20.png/", "q.png/", "x/"}) {
    EXPECT_FALSE(IsRunFile(name)) << name;
  }
  // and a run lists no other name
  OutputFolder folder(run_);
  EXPECT_THROW(folder.List({run_ + "/precious.txt"}), Error);
}

// issue 34, item 7: a folder there was an internal error
TEST_F(OutputFolderTest, AManifestThatIsAFolderOrALinkIsAnErrorNamingIt) {
  fs::create_directories(run_ + "/manifest.json");
  try {
    OutputFolder folder(run_);
    FAIL() << "no error for a folder as the manifest";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(run_ + "/manifest.json: is a folder, not a file", 0),
              0u) << e.what();
  }
  fs::remove(run_ + "/manifest.json");
  Touch(dir_ + "/other.json");
  fs::create_symlink(dir_ + "/other.json", run_ + "/manifest.json");
  EXPECT_THROW(OutputFolder folder(run_), Error);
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
  Touch(run_ + "/.hbal-tmp." + dead + ".3.video.mp4");
  Touch(run_ + "/snapshots/.hbal-tmp." + dead + ".9.t_00.20.png");
  Touch(run_ + "/.hbal-tmp." + dead + ".0.q.png");  // the plot scripts'
  Touch(run_ + "/.hbal-tmp." + live + ".1.summary.json");
  // names a user may have, with that dead pid (issue 34, item 6: these were removed)
  const std::vector<std::string> users = {
      "/.my.tmp.notes", "/.backup.tmp." + dead, "/.vimrc.tmp." + dead + ".1",
      "/snapshots/.holiday.tmp." + dead, "/.video.mp4.tmp." + dead + ".3"};
  for (const std::string& name : users) Touch(run_ + name);
  // hbal's form, but a folder or a link: not a temporary hbal made
  fs::create_directories(run_ + "/.hbal-tmp." + dead + ".4.folder");
  fs::create_symlink(run_ + "/.my.tmp.notes", run_ + "/.hbal-tmp." + dead + ".5.link");
  OutputFolder folder(run_);
  EXPECT_FALSE(fs::exists(run_ + "/.hbal-tmp." + dead + ".3.video.mp4"));
  EXPECT_FALSE(fs::exists(run_ + "/snapshots/.hbal-tmp." + dead + ".9.t_00.20.png"));
  EXPECT_FALSE(fs::exists(run_ + "/.hbal-tmp." + dead + ".0.q.png"));
  EXPECT_TRUE(fs::exists(run_ + "/.hbal-tmp." + live + ".1.summary.json"));
  for (const std::string& name : users) EXPECT_TRUE(fs::exists(run_ + name)) << name;
  EXPECT_TRUE(fs::exists(run_ + "/.hbal-tmp." + dead + ".4.folder"));
  EXPECT_TRUE(fs::is_symlink(run_ + "/.hbal-tmp." + dead + ".5.link"));
}

}  // namespace
}  // namespace hbal
