#include "study/output_folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
#include "model/util/input_file.h"
#include "model/util/output_file.h"

namespace hbal {
namespace {

std::vector<std::string> Components(const std::string& relative) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t slash = relative.find('/', start);
    parts.push_back(relative.substr(start, slash - start));
    if (slash == std::string::npos) return parts;
    start = slash + 1;
  }
}

bool IsFolder(const std::string& relative) { return !relative.empty() && relative.back() == '/'; }

// the manifest's marks: hbal's own, and the form of its "files"
constexpr const char* kWrittenBy = "hbal";
constexpr int kManifestFormat = 1;

// snapshots/t_SS.SS.png, as render/scenario_recorder.cc names a snapshot
bool IsSnapshot(const std::string& relative) {
  const std::string prefix = "snapshots/t_", suffix = ".png";
  if (relative.size() <= prefix.size() + suffix.size() || relative.rfind(prefix, 0) != 0 ||
      relative.compare(relative.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return false;
  }
  const std::string time =
      relative.substr(prefix.size(), relative.size() - prefix.size() - suffix.size());
  const size_t dot = time.find('.');
  auto digit_or_dot = [](unsigned char c) { return c == '.' || std::isdigit(c); };
  return dot != std::string::npos && dot > 0 && time.size() - dot == 3 &&
         std::all_of(time.begin(), time.end(), digit_or_dot) &&
         std::count(time.begin(), time.end(), '.') == 1;
}

// a name inside the folder: relative, no empty, "." or ".." component, not the manifest; a
// folder's ends with '/'
bool Inside(std::string relative) {
  if (IsFolder(relative)) relative.pop_back();
  if (relative.empty() || relative[0] == '/' || relative == kManifestName) return false;
  for (const std::string& part : Components(relative)) {
    if (part.empty() || part == "." || part == "..") return false;
  }
  return true;
}

// unlinks FOLDER/relative (a folder's, "NAME/", only when empty) without following a symbolic
// link on the way, then removes the folders on the way that are left empty; a name that is
// missing, a folder listed as a file or anything but a regular file (a FIFO, a link) stays
void RemoveListed(int folder, std::string relative) {
  const bool is_folder = IsFolder(relative);
  if (is_folder) relative.pop_back();
  const std::vector<std::string> parts = Components(relative);
  std::vector<int> dirs = {folder};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    const int dir =
        openat(dirs.back(), parts[i].c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (dir < 0) break;
    dirs.push_back(dir);
  }
  struct stat info;
  if (dirs.size() == parts.size() &&
      fstatat(dirs.back(), parts.back().c_str(), &info, AT_SYMLINK_NOFOLLOW) == 0 &&
      (is_folder ? S_ISDIR(info.st_mode) : S_ISREG(info.st_mode))) {
    unlinkat(dirs.back(), parts.back().c_str(), is_folder ? AT_REMOVEDIR : 0);
  }
  for (size_t i = dirs.size() - 1; i > 0; --i) {
    close(dirs[i]);
    unlinkat(dirs[i - 1], parts[i - 1].c_str(), AT_REMOVEDIR);  // fails unless empty
  }
}

// the temporaries in FOLDER/sub of processes that no longer exist: a run killed outright
// (SIGKILL, no handler) left them; with the lock held no live run of ours writes here. only
// hbal's own form of name (".hbal-tmp.PID.N.NAME", model/util/output_file.h), and regular
// files: a user's ".notes.tmp.999999" stays
void RemoveDeadTemporaries(int folder, const char* sub) {
  const int dir = openat(folder, sub, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (dir < 0) return;
  DIR* stream = fdopendir(dir);
  if (stream == nullptr) {
    close(dir);
    return;
  }
  std::vector<std::string> dead;
  while (const dirent* entry = readdir(stream)) {
    const long owner = TemporaryOwner(entry->d_name);
    if (owner <= 0 || owner > std::numeric_limits<pid_t>::max()) continue;
    struct stat info;
    if (fstatat(dirfd(stream), entry->d_name, &info, AT_SYMLINK_NOFOLLOW) != 0 ||
        !S_ISREG(info.st_mode)) {
      continue;
    }
    if (kill(static_cast<pid_t>(owner), 0) != 0 && errno == ESRCH) dead.push_back(entry->d_name);
  }
  for (const std::string& name : dead) unlinkat(dirfd(stream), name.c_str(), 0);
  closedir(stream);
}

std::string Trimmed(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

}  // namespace

bool IsRunFile(const std::string& relative) {
  static const char* const kNames[] = {
      "summary.json", "trajectory.csv", "q.png",     "q_fidelity.png", "forces.png",
      "com.png",      "joints.png",     "models.png", "plot.log",      "robot.xml",
      "filmstrip.png", "video.mp4",     "snapshots/",     "report.html"};
  for (const char* name : kNames) {
    if (relative == name) return true;
  }
  return IsSnapshot(relative);
}

std::vector<std::string> ReadManifest(const std::string& folder) {
  const std::string path = folder + "/" + kManifestName;
  struct stat info;
  if (lstat(path.c_str(), &info) != 0 && errno == ENOENT) return {};
  const std::string refuse = "; give another output folder, or remove it to reuse this one";
  if (S_ISLNK(info.st_mode)) {
    throw Error(path + ": is a symbolic link, not hbal's manifest" + refuse);
  }
  std::string text;
  try {
    text = ReadInputFile(path);
  } catch (const Error& e) {
    throw Error(e.what() + refuse);
  }
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not a manifest of hbal (" + e.what() + ")" + refuse);
  }
  // another program's manifest.json is never obeyed: hbal's says so, and lists only the
  // names a run writes
  if (!json.is_object() || json.value("written_by", nlohmann::json()) != kWrittenBy) {
    throw Error(path + ": not a manifest of hbal (no \"written_by\": \"hbal\")" + refuse);
  }
  // format 1 and the manifests before it had (no "format"): the same "files"
  const nlohmann::json format = json.value("format", nlohmann::json(kManifestFormat));
  if (format != kManifestFormat) {
    throw Error(path + ": a manifest of format " + format.dump() + ", not " +
                std::to_string(kManifestFormat) + " (another version of hbal)" + refuse);
  }
  if (!json.contains("files") || !json["files"].is_array()) {
    throw Error(path + ": not a manifest of hbal (no \"files\" list)" + refuse);
  }
  std::vector<std::string> names;
  for (const nlohmann::json& name : json["files"]) {
    if (name.is_string() && Inside(name.get<std::string>()) && IsRunFile(name)) {
      names.push_back(name);
    }
  }
  return names;
}

OutputFolder::OutputFolder(std::string path) : path_(Trimmed(std::move(path))) {
  if (path_.empty()) throw Error("the output folder is an empty path");
  std::error_code error;
  created_ = !std::filesystem::exists(path_, error);
  std::filesystem::create_directories(path_, error);
  if (error) throw Error(path_ + ": cannot create folder: " + error.message());
  fd_ = open(path_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw Error(path_ + ": cannot open folder (" + std::strerror(errno) + ")");
  // the lock goes with the descriptor: when this run ends, however it ends
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int reason = errno;
    close(fd_);
    fd_ = -1;
    if (reason == EWOULDBLOCK) throw Error(path_ + ": another run is using this folder");
    throw Error(path_ + ": cannot lock folder (" + std::strerror(reason) + ")");
  }
  try {
    // the files first, then the folders they leave empty
    std::vector<std::string> names = ReadManifest(path_);
    std::stable_partition(names.begin(), names.end(),
                          [](const std::string& name) { return !IsFolder(name); });
    for (const std::string& name : names) RemoveListed(fd_, name);
    for (const char* sub : {".", "snapshots"}) RemoveDeadTemporaries(fd_, sub);
    WriteManifest();
  } catch (...) {
    close(fd_);
    fd_ = -1;
    throw;
  }
}

OutputFolder::~OutputFolder() {
  if (fd_ >= 0) close(fd_);
}

void OutputFolder::List(const std::vector<std::string>& paths) {
  bool added = false;
  for (const std::string& path : paths) {
    const std::string prefix = path_ + "/";
    const std::string relative = path.rfind(prefix, 0) == 0 ? path.substr(prefix.size()) : "";
    if (!Inside(relative)) throw Error(path + ": not a file inside the output folder " + path_);
    // a file a next run would not remove (IsRunFile) is a name to add there
    if (!IsRunFile(relative)) throw Error(path + ": not a name of a run's files (IsRunFile)");
    if (std::find(listed_.begin(), listed_.end(), relative) != listed_.end()) continue;
    listed_.push_back(relative);
    added = true;
  }
  if (added) WriteManifest();
}

void OutputFolder::Finish() {
  std::vector<std::string> written;
  for (const std::string& name : listed_) {
    struct stat info;
    if (fstatat(fd_, name.c_str(), &info, AT_SYMLINK_NOFOLLOW) == 0) written.push_back(name);
  }
  listed_ = written;
  WriteManifest();
}

void OutputFolder::WriteManifest() const {
  nlohmann::json json = {{"written_by", kWrittenBy},
                         {"format", kManifestFormat},
                         {"about", "the files of the last run in this folder, which the next "
                                   "run into it removes first"},
                         {"files", listed_}};
  WriteFileAtomically(File(kManifestName), json.dump(1) + "\n");
}

}  // namespace hbal
