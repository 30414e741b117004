#include "model/mujoco_memory.h"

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

std::size_t DataBytes(const mjModel* m) {
  return mjcompat::StackBytes(m);
}

// a freed mjData's blocks are kept and the next mjData of the model takes them, without the
// page faults of fresh memory: robot A's buffer is 3.6 MB, ~890 pages, each faulted in at
// mj_makeData's clearing when new; reused, a tenth of that is the bound (a few pages of the
// small blocks the system may still fault in)
TEST(MujocoMemoryTest, AFreedDataIsTakenByTheNextOfItsSizeWithoutPageFaults) {
  Robot robot = Robot::Load(testing::HumanoidPath());
  MjDataPtr first = robot.MakeData();
  const std::size_t kept_before = MujocoKeptBytes();
  const std::size_t buffer_bytes = first->nbuffer;
  first.reset();
  EXPECT_EQ(MujocoKeptBytes(), kept_before + buffer_bytes + DataBytes(robot.model()));
  const long faults_before = MinorFaults();
  MjDataPtr second = robot.MakeData();
  const long faults = MinorFaults() - faults_before;
  EXPECT_EQ(MujocoKeptBytes(), kept_before);
  EXPECT_LT(faults, static_cast<long>(buffer_bytes / 4096 / 10));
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
  used.reset();
  MjDataPtr reused = robot.MakeData();
  ASSERT_EQ(reused->buffer, used_buffer);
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
