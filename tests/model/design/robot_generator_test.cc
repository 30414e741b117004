#include "model/design/robot_generator.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "model/robot.h"
#include "model/util/error.h"

namespace hbal {
namespace {

// the file's numbers are written with at most 6 decimals; anything the generator computes
// differently shows up far above 1e-9
constexpr double kTolerance = 1e-9;

void ExpectSame(const char* what, const mjtNum* a, const mjtNum* b, int n) {
  for (int i = 0; i < n; ++i) EXPECT_NEAR(a[i], b[i], kTolerance) << what << "[" << i << "]";
}

Robot& RobotA() {
  static Robot robot = Robot::Load(HBAL_SOURCE_DIR "/mjcf/humanoid.xml");
  return robot;
}

TEST(RobotGeneratorTest, DefaultsReproduceRobotA) {
  const GeneratedRobot generated = GenerateHumanoid(HumanoidDesign{}, "test");
  Robot robot = Robot::FromXml(generated.xml, "generated");
  const mjModel* a = RobotA().model();
  const mjModel* g = robot.model();
  ASSERT_EQ(g->nq, a->nq);
  ASSERT_EQ(g->nv, a->nv);
  ASSERT_EQ(g->nu, a->nu);
  ASSERT_EQ(g->nbody, a->nbody);
  ASSERT_EQ(g->njnt, a->njnt);
  ASSERT_EQ(g->ngeom, a->ngeom);
  ASSERT_EQ(g->nkey, a->nkey);
  for (int b = 0; b < a->nbody; ++b) {
    EXPECT_EQ(robot.BodyName(b), RobotA().BodyName(b));
    EXPECT_EQ(g->body_parentid[b], a->body_parentid[b]) << b;
  }
  ExpectSame("body_mass", g->body_mass, a->body_mass, a->nbody);
  ExpectSame("body_inertia", g->body_inertia, a->body_inertia, 3 * a->nbody);
  ExpectSame("body_pos", g->body_pos, a->body_pos, 3 * a->nbody);
  ExpectSame("body_quat", g->body_quat, a->body_quat, 4 * a->nbody);
  ExpectSame("body_ipos", g->body_ipos, a->body_ipos, 3 * a->nbody);
  ExpectSame("body_iquat", g->body_iquat, a->body_iquat, 4 * a->nbody);
  for (int j = 0; j < a->njnt; ++j) {
    EXPECT_EQ(ObjectName(g, mjOBJ_JOINT, j, "j"), ObjectName(a, mjOBJ_JOINT, j, "j"));
    EXPECT_EQ(g->jnt_type[j], a->jnt_type[j]) << j;
    EXPECT_EQ(g->jnt_bodyid[j], a->jnt_bodyid[j]) << j;
    EXPECT_EQ(g->jnt_limited[j], a->jnt_limited[j]) << j;
  }
  ExpectSame("jnt_range", g->jnt_range, a->jnt_range, 2 * a->njnt);
  ExpectSame("jnt_axis", g->jnt_axis, a->jnt_axis, 3 * a->njnt);
  ExpectSame("jnt_pos", g->jnt_pos, a->jnt_pos, 3 * a->njnt);
  ExpectSame("dof_armature", g->dof_armature, a->dof_armature, a->nv);
  ExpectSame("dof_damping", g->dof_damping, a->dof_damping, a->nv);
  for (int i = 0; i < a->ngeom; ++i) {
    EXPECT_EQ(ObjectName(g, mjOBJ_GEOM, i, "g"), ObjectName(a, mjOBJ_GEOM, i, "g"));
    EXPECT_EQ(g->geom_type[i], a->geom_type[i]) << i;
    EXPECT_EQ(g->geom_bodyid[i], a->geom_bodyid[i]) << i;
    EXPECT_EQ(g->geom_contype[i], a->geom_contype[i]) << i;
    EXPECT_EQ(g->geom_conaffinity[i], a->geom_conaffinity[i]) << i;
  }
  ExpectSame("geom_size", g->geom_size, a->geom_size, 3 * a->ngeom);
  ExpectSame("geom_pos", g->geom_pos, a->geom_pos, 3 * a->ngeom);
  ExpectSame("geom_quat", g->geom_quat, a->geom_quat, 4 * a->ngeom);
  ExpectSame("geom_friction", g->geom_friction, a->geom_friction, 3 * a->ngeom);
  for (int i = 0; i < a->nu; ++i) EXPECT_EQ(g->actuator_trnid[2 * i], a->actuator_trnid[2 * i]);
  ExpectSame("key_qpos", g->key_qpos, a->key_qpos, a->nq);
  ExpectSame("cam_pos", g->cam_pos, a->cam_pos, 3 * a->ncam);
  EXPECT_EQ(g->opt.timestep, a->opt.timestep);
  // robot a's file documents a vertical residual of −0.18 N at its keyframe height
  EXPECT_NEAR(generated.residual_fz, -0.18, 0.005);
}

TEST(RobotGeneratorTest, LongerSolesMoveOnlyTheToes) {
  HumanoidDesign design;
  design.foot_length = 0.26;
  Robot robot = Robot::FromXml(GenerateHumanoid(design, "test").xml, "generated");
  const int sole = mj_name2id(robot.model(), mjOBJ_GEOM, "left_foot_sole");
  const int sole_a = mj_name2id(RobotA().model(), mjOBJ_GEOM, "left_foot_sole");
  EXPECT_NEAR(robot.model()->geom_size[3 * sole], 0.13, kTolerance);
  // the back edge stays 0.06 m behind the ankle: the centre moves forward by half of 0.04 m
  EXPECT_NEAR(robot.model()->geom_pos[3 * sole] - RobotA().model()->geom_pos[3 * sole_a], 0.02,
              kTolerance);
  EXPECT_NEAR(robot.TotalMass(), 60.0, 1e-6);  // the sole adds no mass
}

TEST(RobotGeneratorTest, MassAndHeightScaleTheSegments) {
  HumanoidDesign design;
  design.mass = 90;
  design.height = 1.8;
  Robot robot = Robot::FromXml(GenerateHumanoid(design, "test").xml, "generated");
  // masses are rounded to 1e-6 kg per body: 32 bodies, so well under 1e-4
  EXPECT_NEAR(robot.TotalMass(), 90.0, 1e-4);
  const int chest = robot.BodyId("chest");
  const int chest_a = RobotA().BodyId("chest");
  // inertia ∝ m L²: 1.5 × (1.8 / 1.6)², to the 1e-6 rounding of the file's inertia
  EXPECT_NEAR(robot.model()->body_inertia[3 * chest],
              RobotA().model()->body_inertia[3 * chest_a] * 1.5 * std::pow(1.8 / 1.6, 2), 2e-5);
  // the keyframe's soles are flat and level: the soft-contact height stays within 1 mm of touch
  const Eigen::VectorXd qpos = robot.PoseQpos("upright");
  mjData* d = robot.data();
  Eigen::Map<Eigen::VectorXd>(d->qpos, robot.nq()) = qpos;
  mj_forward(robot.model(), d);
  const int sole = mj_name2id(robot.model(), mjOBJ_GEOM, "left_foot_sole");
  const double bottom = d->geom_xpos[3 * sole + 2] - robot.model()->geom_size[3 * sole + 2];
  EXPECT_LT(bottom, 0);
  EXPECT_GT(bottom, -1e-3);
}

TEST(RobotGeneratorTest, ImpossibleDesignsNameTheParameter) {
  HumanoidDesign design;
  design.foot_length = 0.05;
  try {
    GenerateHumanoid(design, "test");
    FAIL() << "a 5 cm sole must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("foot_length = 0.05"), std::string::npos) << e.what();
  }
  design = HumanoidDesign{};
  design.stance = 0.09;  // narrower than the 0.10 m soles
  EXPECT_THROW(GenerateHumanoid(design, "test"), Error);
  EXPECT_THROW(SetDesignParameter(&design, "toe", 1), Error);
}

}  // namespace
}  // namespace hbal
