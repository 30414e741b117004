// a study's results: every point's record merged into OUT/results.csv and OUT/results.json (one
// row per point, in point order), and the study's figure (tools/plot_study.py).
#ifndef HBAL_STUDY_STUDY_RESULTS_H_
#define HBAL_STUDY_STUDY_RESULTS_H_

#include <string>
#include <vector>

#include "study/study_file.h"

namespace hbal {

struct StudyCollection {
  int done = 0;
  std::vector<int> failed;   // points recorded with an error
  std::vector<int> missing;  // points with no record (or a stale one)
};

// writes results.csv, results.json and, unless `figure` is false or the study has none,
// OUT/figure.png; a figure that fails is a warning
StudyCollection CollectStudy(const Study& study, const std::vector<StudyPoint>& points,
                             const std::string& out, bool figure);

}  // namespace hbal

#endif  // HBAL_STUDY_STUDY_RESULTS_H_
