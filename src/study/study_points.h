// one study point run in this process: its scenario with the point's --set values (or hbal
// limit's bisection), the recorded summary.json values, written to OUT/points/NNNNN.json.
#ifndef HBAL_STUDY_STUDY_POINTS_H_
#define HBAL_STUDY_STUDY_POINTS_H_

#include <string>

#include <nlohmann/json.hpp>

#include "study/study_file.h"

namespace hbal {

// OUT/points/NNNNN.json and the run's folder OUT/points/NNNNN/
std::string PointRecordPath(const std::string& out, int index);
std::string PointFolder(int index);  // relative to OUT

// the point's definition as its record holds it: a record of another definition is stale
nlohmann::json PointDefinition(const StudyPoint& point);

// runs the point and writes its record; a point that errors is recorded with its one-line error
void RunStudyPoint(const Study& study, const StudyPoint& point, const std::string& out);

// the record of a finished point with this definition, or null
nlohmann::json ReadPointRecord(const StudyPoint& point, const std::string& out);

// the record of a point whose process ended without writing one
void WritePointError(const StudyPoint& point, const std::string& out, const std::string& error);

}  // namespace hbal

#endif  // HBAL_STUDY_STUDY_POINTS_H_
