// hbal study's one call: a study file's points (scenarios over axes of --set values, with an
// optional bisection each) on every core as separate processes, resumable; a chunk of them in
// this process; their collection; or a slurm job array.
#ifndef HBAL_STUDY_STUDY_RUNNER_H_
#define HBAL_STUDY_STUDY_RUNNER_H_

#include <string>

#include "study/study_request.h"
#include "study/study_results.h"

namespace hbal {

// what a study run did, for the command line to print
struct StudyOutcome {
  enum class Kind { kChunk, kLocal, kCollected, kSubmitted, kScriptOnly };
  Kind kind = Kind::kChunk;
  bool orphaned = false;  // a chunk whose study had ended before it started: nothing run
  std::string name;
  std::string out;  // absolute
  int count = 0;    // the study's points
  StudyCollection collection;  // kLocal, kCollected (and kSubmitted with wait)
  bool collected = false;
  std::string script;  // the slurm job script
  int tasks = 0;
  std::string job;  // the submitted job's id
};

// runs what the request asks; throws Error for bad input (before anything is written)
StudyOutcome RunStudy(const StudyRequest& request);

}  // namespace hbal

#endif  // HBAL_STUDY_STUDY_RUNNER_H_
