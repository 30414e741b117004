// mujoco 3's engine plugin humanoid_balance.balance (built and run under a mujoco 3 build only,
// tests/CMakeLists.txt): robot A naming it in <extension> stands through a push with no code
// of ours in the loop but mj_step; the same model without it falls.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

namespace {

// robot A's mjcf, with the plugin's instance when `balanced`
std::string RobotA(bool balanced) {
  std::ifstream file(std::string(HBAL_SOURCE_DIR) + "/mjcf/humanoid.xml");
  std::stringstream text;
  text << file.rdbuf();
  std::string xml = text.str();
  if (balanced) {
    const size_t body = xml.find("<worldbody>");
    xml.insert(body,
               "<extension><plugin plugin=\"humanoid_balance.balance\"><instance name=\"balance\">"
               "<config key=\"order\" value=\"5\"/><config key=\"pose\" value=\"upright\"/>"
               "<config key=\"contacts\" value=\"left_foot,right_foot\"/>"
               "</instance></plugin></extension>\n");
  }
  return xml;
}

mjModel* Compile(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  EXPECT_EQ(mj_addBufferVFS(&vfs, "robot.xml", xml.data(), static_cast<int>(xml.size())), 0);
  char error[1000] = "";
  mjModel* m = mj_loadXML("robot.xml", &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

// 3 s from the upright keyframe, 100 N from behind at the chest for 0.1 s at 0.5 s; the lowest
// the base came, over its starting height
double LowestBaseFraction(const mjModel* m) {
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "upright"));
  mj_forward(m, d);
  const double start = d->xpos[3 * 1 + 2];
  const int chest = mj_name2id(m, mjOBJ_BODY, "chest");
  double lowest = start;
  while (d->time < 3.0) {
    d->xfrc_applied[6 * chest] = d->time >= 0.5 && d->time < 0.6 ? 100 : 0;
    mj_step(m, d);
    lowest = std::min(lowest, d->xpos[3 * 1 + 2]);
  }
  mj_deleteData(d);
  return lowest / start;
}

TEST(BalancePlugin, RobotANamingItStandsThroughAPushAndFallsWithout) {
  mj_loadPluginLibrary(HBAL_PLUGIN_PATH);
  ASSERT_NE(mjp_getPlugin("humanoid_balance.balance", nullptr), nullptr);
  mjModel* balanced = Compile(RobotA(true));
  mjModel* passive = Compile(RobotA(false));
  ASSERT_TRUE(balanced && passive);
  ASSERT_EQ(balanced->nplugin, 1);
  // standing: the base within 5 % of its height (a fall drops it past 30 %: the runs' rule)
  const double with = LowestBaseFraction(balanced), without = LowestBaseFraction(passive);
  std::printf("lowest base over its start: %.3f with the plugin, %.3f without\n", with, without);
  EXPECT_GT(with, 0.95);
  EXPECT_LT(without, 0.7);
  mj_deleteModel(balanced);
  mj_deleteModel(passive);
}

}  // namespace
