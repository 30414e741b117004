// libFuzzer target: the MODEL.json reader (LoadReducedModel): the input is the file.
// built with -DHBAL_FUZZ=ON, run by tools/fuzz.sh; every hbal::Error is an expected outcome.
#include "fuzz/fuzz_target.h"

HBAL_FUZZ_TARGET(RunModelIo)
