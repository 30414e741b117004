#include "model/util/mujoco_memory.h"

#include <cstring>
#include <vector>

#include <gtest/gtest.h>
#include <sys/resource.h>

#include "model/mujoco_compat.h"
#include "model/robot.h"
#include "test_paths.h"

namespace hbal {
namespace {

long MinorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// bytes of a block the pool keeps when freed: the large ones only
std::size_t Kept(std::size_t bytes) { return bytes >= kMinKeptBlockBytes ? bytes : 0; }

// a freed mjData's large blocks are kept and the next mjData of the model takes them, without
// the page faults of fresh memory: made and forwarded once, it faults in less than a tenth of
// the pages a data on fresh memory does (a few pages of the small blocks the system may still
// fault in). robot A's under 2.2.2: a 3.6 MB buffer, faulted in at mj_makeData's clearing, and
// an 11.6 MB stack; measured 901 faults fresh, 11 reused. under 3.5.0 the buffer is 50 kB,
// below the blocks kept (malloc's), and the 15.7 MB arena, kept, is not cleared by
// mj_makeData: 40-43 faults fresh or reused (the small blocks), nothing for the pool to save
// there, so no bound on them (the arena's reuse is the next test's)
TEST(MujocoMemoryTest, AFreedDataIsTakenByTheNextOfItsSizeWithoutPageFaults) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const long fresh_before = MinorFaults();
  MjDataPtr first = robot.MakeData();
  mj_forward(robot.model(), first.get());
  const long fresh_faults = MinorFaults() - fresh_before;
  const std::size_t kept_before = MujocoKeptBytes();
  const std::size_t buffer_bytes = first->nbuffer;
  first.reset();
  EXPECT_EQ(MujocoKeptBytes(),
            kept_before + Kept(buffer_bytes) + Kept(mjcompat::StackBytes(robot.model())));
  const long faults_before = MinorFaults();
  MjDataPtr second = robot.MakeData();
  mj_forward(robot.model(), second.get());
  const long faults = MinorFaults() - faults_before;
  EXPECT_EQ(MujocoKeptBytes(), kept_before);
  if (Kept(buffer_bytes)) {
    EXPECT_LT(faults, fresh_faults / 10 + 1) << faults << " faults reused, " << fresh_faults
                                             << " fresh";
  }
}

// mj_makeData clears what it takes: a data made on the blocks of one that ran 300 steps holds
// the same bytes as one made on fresh memory
TEST(MujocoMemoryTest, ADataOnReusedBlocksIsTheSameAsANewOne) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  const mjModel* m = robot.model();
  MjDataPtr used = robot.MakeData();
  mju_copy(used->qpos, m->key_qpos, m->nq);
  for (int i = 0; i < 300; ++i) mj_step(m, used.get());
  MjDataPtr fresh = robot.MakeData();  // nothing of its size kept: `used` took the load's
  const void* used_buffer = used->buffer;
  const void* used_stack = mjcompat::StackBlock(used.get());
  used.reset();
  MjDataPtr reused = robot.MakeData();
  // the large blocks are the freed data's (under 3.5.0 only its arena: the buffer is small)
  if (Kept(reused->nbuffer)) {
    ASSERT_EQ(reused->buffer, used_buffer);
  }
  ASSERT_EQ(mjcompat::StackBlock(reused.get()), used_stack);
  ASSERT_EQ(fresh->nbuffer, reused->nbuffer);
  EXPECT_EQ(std::memcmp(fresh->buffer, reused->buffer, fresh->nbuffer), 0);
}

// at most kMaxKeptBytes are kept, the oldest freed returned first; small blocks and blocks of
// another size are not handed out
TEST(MujocoMemoryTest, TheKeptBytesAreBoundedAndOnlyTheSameSizeIsReused) {
  InstallMujocoHooks();
  const std::size_t block = std::size_t{40} << 20;  // untouched: no memory is committed
  std::vector<void*> blocks;
  for (int i = 0; i < 5; ++i) blocks.push_back(mju_malloc(block));
  for (void* b : blocks) mju_free(b);
  const std::size_t kept = MujocoKeptBytes();
  EXPECT_LE(kept, kMaxKeptBytes);
  EXPECT_GE(kept, 3 * block);
  void* small = mju_malloc(1000);
  mju_free(small);
  EXPECT_EQ(MujocoKeptBytes(), kept);
  void* other = mju_malloc(block + 64);
  EXPECT_EQ(MujocoKeptBytes(), kept);
  void* same = mju_malloc(block);
  EXPECT_EQ(MujocoKeptBytes(), kept - block);
  mju_free(same);
  mju_free(other);
}

}  // namespace
}  // namespace hbal
