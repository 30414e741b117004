// a run's output folder: one run at a time (flock for the run's life), the previous run's files
// removed (its manifest.json lists them) and this run's listed before they are written.
#ifndef HBAL_STUDY_OUTPUT_FOLDER_H_
#define HBAL_STUDY_OUTPUT_FOLDER_H_

#include <string>
#include <vector>

namespace hbal {

inline constexpr const char* kManifestName = "manifest.json";

class OutputFolder {
 public:
  // creates the folder, locks it (Error "<folder>: another run is using this folder" when
  // another process holds the lock) and removes every file the folder's manifest lists (names
  // a run writes, inside the folder only; nothing else, so a file of the user's stays) and
  // hbal's temporaries (".hbal-tmp.PID.N.NAME", here and in snapshots/) of processes that no
  // longer exist. a manifest.json hbal did not write is an Error, and nothing is removed
  explicit OutputFolder(std::string path);
  // releases the lock (so does the end of the process, a signal's too)
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& path() const { return path_; }
  // true when this run created the folder
  bool created() const { return created_; }
  // FOLDER/relative
  std::string File(const std::string& relative) const { return path_ + "/" + relative; }
  // adds FOLDER/... files (and folders, "FOLDER/NAME/", removed by the next run when empty) to
  // the manifest and rewrites it (atomically) before they are written, so an interrupted run's
  // files are removed by the next; throws Error for a path outside the folder or a name that
  // is not IsRunFile
  void List(const std::vector<std::string>& paths);
  // the final manifest: of the files listed, those that exist
  void Finish();
  // the relative names listed so far
  const std::vector<std::string>& listed() const { return listed_; }

 private:
  void WriteManifest() const;

  std::string path_;
  int fd_ = -1;  // the folder, open and flocked
  bool created_ = false;
  std::vector<std::string> listed_;
};

// whether `relative` is a name a run writes into its folder (study/run_folder.cc,
// render/scenario_recorder.cc: summary.json, ..., "snapshots/", snapshots/t_SS.SS.png): the
// only names a manifest may list
bool IsRunFile(const std::string& relative);

// the relative names of FOLDER/manifest.json ([] when there is none); throws Error naming it
// when it is not hbal's (no "written_by": "hbal", another format, a folder or a link). names
// that are absolute, empty, hold "." or "..", or are no IsRunFile are left out
std::vector<std::string> ReadManifest(const std::string& folder);

}  // namespace hbal

#endif  // HBAL_STUDY_OUTPUT_FOLDER_H_
