// one scenario rerun with one key set to a value: the runs of hbal sweep, hbal limit and a
// study's bisection, each into OUT_ROOT/NAME<folder>/VALUE.
#ifndef HBAL_STUDY_SWEEP_H_
#define HBAL_STUDY_SWEEP_H_

#include <string>
#include <vector>

#include "study/run_folder.h"

namespace hbal {

// KEY=TEMPLATE with each {} in TEMPLATE replaced by value; throws Error without a {}
std::string FillTemplate(const std::string& assignment, const std::string& value);

// a value as a folder name: letters, digits, '.', '-' kept, the rest '_'
std::string FolderName(const std::string& value);

// one run without pictures or progress, `overrides` first and then KEY set to value, into
// OUT_ROOT/NAME<folder>/VALUE (hbal sweep and hbal limit)
RunOutcome RunWithValue(const std::string& scenario, const std::vector<std::string>& overrides,
                        const std::string& assignment, const std::string& value,
                        const std::string& out_root, const std::string& folder,
                        bool trajectory = true);

}  // namespace hbal

#endif  // HBAL_STUDY_SWEEP_H_
