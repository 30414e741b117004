#include "study/sweep.h"

#include <cctype>

#include "model/util/error.h"

namespace hbal {

std::string FolderName(const std::string& value) {
  std::string out;
  for (char c : value) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-';
    out += keep ? c : '_';
  }
  return out.empty() ? "_" : out;
}

RunOutcome RunWithValue(const std::string& scenario, const std::vector<std::string>& overrides,
                        const std::string& assignment, const std::string& value,
                        const std::string& out_root, const std::string& folder,
                        bool trajectory) {
  RunRequest run;
  run.trajectory = trajectory;
  run.scenario = scenario;
  run.overrides = overrides;
  run.overrides.push_back(FillTemplate(assignment, value));
  run.render = false;
  run.plots = false;
  run.progress = false;
  run.out_root = out_root;
  // the folder is named after the scenario, which the run reads: resolved there
  run.out_suffix = folder + "/" + FolderName(value);
  return RunScenarioFile(run);
}

std::string FillTemplate(const std::string& assignment, const std::string& value) {
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos || assignment.find("{}", equals) == std::string::npos) {
    throw Error("'" + assignment + "' must be KEY=VALUE with {} where the value goes");
  }
  std::string filled = assignment;
  for (size_t at = filled.find("{}", equals); at != std::string::npos;
       at = filled.find("{}", at + value.size())) {
    filled.replace(at, 2, value);
  }
  return filled;
}

}  // namespace hbal
