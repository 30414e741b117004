#include "scenario/controller_sequence.h"

#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "model/util/error.h"

namespace hbal {
namespace {

constexpr double kDt = 1e-3;
constexpr int kLeft = 1, kRight = 2;

// measured vertical forces by body id, set by the test step by step
struct Forces {
  std::map<int, double> fz;
  double operator()(int body) const { return fz.at(body); }
};

TEST(ControllerSequenceTest, LiftSwitchesAfterTenFramesUnderThirtyNewtons) {
  ControllerSequence sequence({{kLeft, kRight}, {kLeft}}, SwitchingSpec(), kDt);
  EXPECT_EQ(sequence.next_kind(), SwitchKind::kLift);
  Forces forces{{{kLeft, 500}, {kRight, 200}}};
  // over 120 N: no ramp
  EXPECT_FALSE(sequence.Update(0, forces, 1.0));
  EXPECT_EQ(sequence.weight_scale(), Eigen::Vector2d(1, 1));
  // under 120 N: the lifted foot's W_c grows tenfold per ramp_time (0.1 s), the other's stays
  forces.fz[kRight] = 100;
  EXPECT_FALSE(sequence.Update(0.001, forces, 1.0));
  EXPECT_NEAR(sequence.weight_scale()[1], std::pow(10.0, 0.01), 1e-12);
  EXPECT_EQ(sequence.weight_scale()[0], 1.0);
  // 29 N for nine frames, then 31 N once: the count starts again
  forces.fz[kRight] = 29;
  for (int i = 0; i < 9; ++i) EXPECT_FALSE(sequence.Update(0.002 + i * kDt, forces, 1.0));
  forces.fz[kRight] = 31;
  EXPECT_FALSE(sequence.Update(0.011, forces, 1.0));
  forces.fz[kRight] = 29;
  for (int i = 0; i < 9; ++i) EXPECT_FALSE(sequence.Update(0.012 + i * kDt, forces, 1.0));
  // the tenth consecutive frame switches, at that frame's time
  EXPECT_TRUE(sequence.Update(0.021, forces, 1.0));
  EXPECT_EQ(sequence.current(), 1);
  ASSERT_EQ(sequence.switches().size(), 1u);
  EXPECT_DOUBLE_EQ(sequence.switches()[0].time, 0.021);
  EXPECT_EQ(sequence.switches()[0].kind, SwitchKind::kLift);
  // the next controller starts without a ramp; after the last nothing switches
  EXPECT_EQ(sequence.weight_scale().size(), 1);
  EXPECT_EQ(sequence.weight_scale()[0], 1.0);
  EXPECT_TRUE(sequence.finished());
  EXPECT_FALSE(sequence.Update(0.022, forces, 0.0));
}

TEST(ControllerSequenceTest, LandingRampsTheStanceFootAndSwitchesOverThirtyNewtons) {
  ControllerSequence sequence({{kLeft}, {kLeft, kRight}}, SwitchingSpec(), kDt);
  EXPECT_EQ(sequence.next_kind(), SwitchKind::kLand);
  Forces forces{{{kLeft, 580}, {kRight, 5}}};
  EXPECT_FALSE(sequence.Update(0, forces, 1.0));
  EXPECT_EQ(sequence.weight_scale()[0], 1.0);
  // over 10 N on the landing foot: the stance foot's W_c starts rising and keeps rising
  forces.fz[kRight] = 15;
  EXPECT_FALSE(sequence.Update(0.001, forces, 1.0));
  forces.fz[kRight] = 5;
  EXPECT_FALSE(sequence.Update(0.002, forces, 1.0));
  EXPECT_NEAR(sequence.weight_scale()[0], std::pow(10.0, 0.02), 1e-12);
  forces.fz[kRight] = 35;
  for (int i = 0; i < 9; ++i) EXPECT_FALSE(sequence.Update(0.003 + i * kDt, forces, 1.0));
  EXPECT_TRUE(sequence.Update(0.012, forces, 1.0));
  EXPECT_EQ(sequence.switches()[0].kind, SwitchKind::kLand);
}

TEST(ControllerSequenceTest, SameContactsSwitchOnceTheJointErrorIsUnderTheThreshold) {
  ControllerSequence sequence({{kLeft, kRight}, {kLeft, kRight}, {kLeft}}, SwitchingSpec(),
                              kDt);
  Forces forces{{{kLeft, 300}, {kRight, 300}}};
  EXPECT_FALSE(sequence.Update(0, forces, 0.051));
  EXPECT_TRUE(sequence.Update(0.001, forces, 0.049));
  EXPECT_EQ(sequence.switches()[0].kind, SwitchKind::kPose);
  EXPECT_EQ(sequence.current(), 1);
  EXPECT_FALSE(sequence.finished());
}

TEST(ControllerSequenceTest, RampStopsAtItsMaximum) {
  SwitchingSpec spec;
  spec.ramp_max = 100;
  ControllerSequence sequence({{kLeft, kRight}, {kLeft}}, spec, kDt);
  Forces forces{{{kLeft, 500}, {kRight, 100}}};
  // 100 steps make ×10 per 0.1 s ... 1 s would be ×1e10 without the cap
  for (int i = 0; i < 1000; ++i) sequence.Update(i * kDt, forces, 1.0);
  EXPECT_DOUBLE_EQ(sequence.weight_scale()[1], 100.0);
}

TEST(ControllerSequenceTest, ContactsChangingBothWaysAreAnError) {
  try {
    ControllerSequence sequence({{kLeft}, {kRight}}, SwitchingSpec(), kDt);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("controllers 1 and 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hbal
