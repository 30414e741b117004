// mujoco's large allocations kept for reuse, through its allocation hooks.
#ifndef HBAL_MODEL_UTIL_MUJOCO_MEMORY_H_
#define HBAL_MODEL_UTIL_MUJOCO_MEMORY_H_

#include <cstddef>

namespace hbal {

// blocks smaller than this go to the system as mujoco's own allocator sends them
inline constexpr std::size_t kMinKeptBlockBytes = std::size_t{1} << 20;
// the most freed memory kept; past it the oldest kept block is returned to the system
inline constexpr std::size_t kMaxKeptBytes = std::size_t{128} << 20;

// from now on a block of at least kMinKeptBlockBytes that mujoco frees (an mjData's buffer and
// stack, a model's buffer) is kept and handed to the next request of the same size instead of
// going back to the system. fresh memory costs a page fault per 4 kB page at its first touch and
// mj_makeData clears its whole buffer: robot A's mjData takes 7-8 ms new on this machine's
// virtual cpu (~8 µs a fault), 0.06 ms reused. idempotent and thread-safe; a block mujoco
// allocated before the hooks is freed as mujoco would free it
void InstallMujocoBlockReuse();

// bytes of freed blocks kept now (for tests)
std::size_t MujocoKeptBytes();

}  // namespace hbal

#endif  // HBAL_MODEL_UTIL_MUJOCO_MEMORY_H_
