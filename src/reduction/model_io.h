// MODEL.json: a reduced model written and read back.
#ifndef HBAL_REDUCTION_MODEL_IO_H_
#define HBAL_REDUCTION_MODEL_IO_H_

#include <string>

#include "reduction/reduced_model.h"

namespace hbal {

// writes to a temporary name beside path, then renames: never a half-written file
void SaveReducedModel(const ReducedModel& model, const std::string& path);

// throws Error naming the file and the key at fault
ReducedModel LoadReducedModel(const std::string& path);

}  // namespace hbal

#endif  // HBAL_REDUCTION_MODEL_IO_H_
