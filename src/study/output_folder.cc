#include "study/output_folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/util/error.h"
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
// missing, or a folder listed as a file, stays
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
  if (dirs.size() == parts.size()) {
    unlinkat(dirs.back(), parts.back().c_str(), is_folder ? AT_REMOVEDIR : 0);
  }
  for (size_t i = dirs.size() - 1; i > 0; --i) {
    close(dirs[i]);
    unlinkat(dirs[i - 1], parts[i - 1].c_str(), AT_REMOVEDIR);  // fails unless empty
  }
}

// the pid in a temporary's name ".NAME.tmp.PID" or ".NAME.tmp.PID.N" (UniqueTemporaryPath,
// the plot scripts), 0 for any other name
pid_t TemporaryOwner(const std::string& name) {
  const size_t tmp = name.rfind(".tmp.");
  if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos || tmp == 0) return 0;
  const std::string rest = name.substr(tmp + 5);
  const size_t dot = rest.find('.');
  const std::string pid = rest.substr(0, dot);
  const std::string n = dot == std::string::npos ? "0" : rest.substr(dot + 1);
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 10 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  return digits(pid) && digits(n) ? static_cast<pid_t>(std::stol(pid)) : 0;
}

// the temporaries in FOLDER/sub of processes that no longer exist: a run killed outright
// (SIGKILL, no handler) left them; with the lock held no live run of ours writes here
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
    const pid_t owner = TemporaryOwner(entry->d_name);
    if (owner > 0 && kill(owner, 0) != 0 && errno == ESRCH) dead.push_back(entry->d_name);
  }
  for (const std::string& name : dead) unlinkat(dirfd(stream), name.c_str(), 0);
  closedir(stream);
}

std::string Trimmed(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

}  // namespace

std::vector<std::string> ReadManifest(const std::string& folder) {
  const std::string path = folder + "/" + kManifestName;
  std::ifstream in(path);
  if (!in) return {};
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path + ": not a manifest of hbal (" + e.what() + "); remove it to reuse the folder");
  }
  if (!json.is_object() || !json.contains("files") || !json["files"].is_array()) {
    throw Error(path + ": not a manifest of hbal (no \"files\" list); remove it to reuse the folder");
  }
  std::vector<std::string> names;
  for (const nlohmann::json& name : json["files"]) {
    if (name.is_string() && Inside(name.get<std::string>())) names.push_back(name);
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
  nlohmann::json json = {{"written_by", "hbal"},
                         {"about", "the files of the last run in this folder, which the next "
                                   "run into it removes first"},
                         {"files", listed_}};
  WriteFileAtomically(File(kManifestName), json.dump(1) + "\n");
}

}  // namespace hbal
