#include "model/floor.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "model/util/error.h"
#include "test_paths.h"

namespace hbal {
namespace {

namespace fs = std::filesystem;

// a binary stl of a box of half sizes (hx, hy, hz) about the origin
void WriteBoxStl(const fs::path& path, float hx, float hy, float hz) {
  const float v[8][3] = {{-hx, -hy, -hz}, {-hx, -hy, hz}, {-hx, hy, -hz}, {-hx, hy, hz},
                         {hx, -hy, -hz},  {hx, -hy, hz},  {hx, hy, -hz},  {hx, hy, hz}};
  const int faces[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                            {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, '\0');
  out.write(header.data(), 80);
  const uint32_t count = 12;
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& face : faces) {
    const float normal[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(normal), 12);
    for (int i : face) out.write(reinterpret_cast<const char*>(v[i]), 12);
    const uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
}

// a two-body robot with mesh feet found through a relative meshdir, and no floor
const char* kMeshRobot = R"(<mujoco model="mesh feet">
  <compiler meshdir="meshes"/>
  <asset><mesh name="foot" file="foot.stl"/></asset>
  <worldbody>
    <body name="trunk" pos="0 0 0.5">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1" mass="10"/>
      <body name="foot" pos="0 0 -0.4"><joint type="hinge" axis="0 1 0"/>
        <geom type="mesh" mesh="foot" mass="1"/></body>
    </body>
  </worldbody>
</mujoco>
)";

class FloorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // quotes, an apostrophe, an ampersand and spaces in the folder's name
    folder_ = fs::temp_directory_path() /
              ("hbal floor \"it's\" & <test> " + std::to_string(::getpid()));
    fs::create_directories(folder_ / "meshes");
    WriteBoxStl(folder_ / "meshes" / "foot.stl", 0.1f, 0.05f, 0.02f);
    std::ofstream(folder_ / "robot \"a\".xml") << kMeshRobot;
    // read-only, as an installed robot's folder (root writes anyway: the listing checks it)
    fs::permissions(folder_, fs::perms::owner_read | fs::perms::owner_exec);
  }
  void TearDown() override {
    fs::permissions(folder_, fs::perms::owner_all);
    fs::remove_all(folder_);
  }
  std::vector<std::string> Listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path folder_;
};

TEST_F(FloorTest, AFloorIsAddedToAMeshFootedRobotInAReadOnlyFolder) {
  const std::vector<std::string> before = Listing();
  const std::string path = (folder_ / "robot \"a\".xml").string();
  const LoadedRobot alone = LoadRobotWithFloor(path, FloorMode::kNone);
  EXPECT_FALSE(alone.floor_added);
  EXPECT_FALSE(HasFloor(alone.robot.model()));
  const LoadedRobot loaded = LoadRobotWithFloor(path, FloorMode::kAuto);
  EXPECT_TRUE(loaded.floor_added);
  EXPECT_TRUE(HasFloor(loaded.robot.model()));
  EXPECT_GE(mj_name2id(loaded.robot.model(), mjOBJ_GEOM, kAddedFloorName), 0);
  // the same robot: the mesh found through the relative meshdir, the same bodies and masses
  const mjModel* a = alone.robot.model();
  const mjModel* b = loaded.robot.model();
  ASSERT_EQ(b->nmesh, 1);
  EXPECT_EQ(a->nbody, b->nbody);
  EXPECT_EQ(a->ngeom + 1, b->ngeom);
  EXPECT_EQ(a->mesh_vertnum[0], b->mesh_vertnum[0]);
  for (int i = 0; i < a->nbody; ++i) EXPECT_EQ(a->body_mass[i], b->body_mass[i]);
  // errors name the robot file, not the wrapper
  EXPECT_EQ(loaded.robot.path(), path);
  // nothing written in the robot's folder
  EXPECT_EQ(Listing(), before);
}

TEST_F(FloorTest, ARobotWithAFloorKeepsItsOwn) {
  const LoadedRobot loaded = LoadRobotWithFloor(testing::HumanoidPath(), FloorMode::kAuto);
  EXPECT_FALSE(loaded.floor_added);
  EXPECT_LT(mj_name2id(loaded.robot.model(), mjOBJ_GEOM, kAddedFloorName), 0);
}

TEST_F(FloorTest, AMissingFileIsOneErrorNamingIt) {
  try {
    LoadRobotWithFloor((folder_ / "missing.xml").string(), FloorMode::kAuto);
    FAIL() << "a missing file loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hbal
