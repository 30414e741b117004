// a study as a slurm job array: its job script written and submitted with sbatch.
#ifndef HBAL_STUDY_SLURM_JOB_H_
#define HBAL_STUDY_SLURM_JOB_H_

#include <string>

#include "study/study_file.h"
#include "study/study_request.h"

namespace hbal {

// throws Error for a partition or time that is not plain (letters, digits, ':', '-', '_'):
// checked before the study's folder is made
void CheckSlurmOptions(const StudyRequest& request, const Study& study);

// OUT/slurm/job.sh: array task k runs points [k chunk, (k + 1) chunk) with the program at
// `self`; the number of tasks to *tasks. throws Error for a partition or time that is not plain
std::string WriteJobScript(const StudyRequest& request, const Study& study, int count,
                           const std::string& out, const std::string& self, int* tasks);

// sbatch the job array and return its job id; with wait, until every task has ended (a failed
// task is the study's failed point, seen by the collection that follows)
std::string SubmitJob(const std::string& script, const std::string& out, bool wait);

}  // namespace hbal

#endif  // HBAL_STUDY_SLURM_JOB_H_
