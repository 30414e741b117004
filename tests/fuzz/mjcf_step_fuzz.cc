// libFuzzer target: an MJCF text loaded and 10 steps run under a balance controller made for
// it (fuzz_inputs.h, RunMjcfStep): mujoco's parser and compiler, the model checks, the
// reduction, the controller's set-up and its first steps. built with -DHBAL_FUZZ=ON, run by
// tools/fuzz.sh; every hbal::Error (mujoco's own errors among them) is an expected outcome.
#include "fuzz/fuzz_target.h"

HBAL_FUZZ_TARGET(RunMjcfStep)
