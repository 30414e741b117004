// what a study run is asked to do: hbal study's options, read by the study stage.
#ifndef HBAL_STUDY_STUDY_REQUEST_H_
#define HBAL_STUDY_STUDY_REQUEST_H_

#include <string>

namespace hbal {

struct StudyRequest {
  std::string file;
  std::string out;  // default renders/studies/NAME
  int jobs = 0;     // 0: the number of cores
  bool force = false;
  std::string points;  // I:J
  bool collect = false;
  bool slurm = false;
  bool dry_run = false;
  bool wait = false;  // with --slurm: sbatch --wait, then collect
  int chunk = 0;  // 0: the study's
  std::string partition, time;
  bool figure = true;
  bool quiet = false;
  int parent = 0;  // a local study's child: the study's pid
};

}  // namespace hbal

#endif  // HBAL_STUDY_STUDY_REQUEST_H_
