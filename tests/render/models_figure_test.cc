// the figure of a run's models (the paper's fig. 10): two models of the robot, double support
// and left foot only, give a png of the expected size and geometry that marks each model's
// contact feet and puts the com where mujoco does.
#include "render/models_figure.h"

#include <stdlib.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "model/pose/pose_ik.h"
#include "model/robot.h"
#include "model/util/error.h"
#include "reduction/reduced_model.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

namespace fs = std::filesystem;

ReducedModel Derive(Robot& robot, const std::vector<std::string>& contacts) {
  DeriveOptions options;
  options.contacts = contacts;
  return DeriveReducedModel(robot, robot.PoseQpos("upright"), options);
}

// the png's width and height from its ihdr chunk
std::pair<uint32_t, uint32_t> PngSize(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  unsigned char header[24] = {};
  file.read(reinterpret_cast<char*>(header), sizeof(header));
  EXPECT_EQ(std::string(reinterpret_cast<char*>(header) + 1, 3), "PNG") << path;
  auto big_endian = [&](int at) {
    return uint32_t{header[at]} << 24 | uint32_t{header[at + 1]} << 16 |
           uint32_t{header[at + 2]} << 8 | uint32_t{header[at + 3]};
  };
  return {big_endian(16), big_endian(20)};
}

class ModelsFigureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new Robot(Robot::Load(testing::HumanoidPath()));
    models_ = new std::vector<ReducedModel>{Derive(*robot_, {"left_foot", "right_foot"}),
                                            Derive(*robot_, {"left_foot"})};
  }
  static void TearDownTestSuite() {
    delete models_;
    delete robot_;
  }
  static Robot* robot_;
  static std::vector<ReducedModel>* models_;
  const std::vector<std::string> titles_ = {"P1: double support", "P2: left foot"};
};

Robot* ModelsFigureTest::robot_ = nullptr;
std::vector<ReducedModel>* ModelsFigureTest::models_ = nullptr;

// the upright keyframe's left leg worked out by hand from the mjcf: the pelvis at
// (−0.0067, 0, 0.841068) unrotated, the hip 0.09 m to the left, hip pitch −0.0964, thigh
// 0.38801 m, knee 0.3, shank 0.39885 m, ankle pitch −0.2036 (the pitches sum to 0: the foot is
// level); the sole box (class "sole") 0.05 m ahead of and 0.04 m below the ankle, half sizes
// 0.11 x 0.05 x 0.025. a pitch p turns (0, 0, −l) into (−l sin p, 0, −l cos p)
struct LeftLeg {
  Eigen::Vector3d knee, ankle;
  std::vector<Eigen::Vector3d> sole_corners;
  LeftLeg() {
    const Eigen::Vector3d hip(-0.0067, 0.09, 0.841068);
    auto link = [](double pitch, double length) {
      return Eigen::Vector3d(-length * std::sin(pitch), 0, -length * std::cos(pitch));
    };
    knee = hip + link(-0.0964, 0.38801);
    ankle = knee + link(-0.0964 + 0.3, 0.39885);
    const Eigen::Vector3d bottom = ankle + Eigen::Vector3d(0.05, 0, -0.04 - 0.025);
    for (double x : {0.11, -0.11}) {
      for (double y : {0.05, -0.05}) sole_corners.push_back(bottom + Eigen::Vector3d(x, y, 0));
    }
  }
};

// whether p is within tolerance of one of the points
bool Near(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p, double tolerance) {
  for (const Eigen::Vector3d& q : points) {
    if ((q - p).norm() <= tolerance) return true;
  }
  return false;
}

Eigen::Vector3d Vec(const nlohmann::json& point) {
  return Eigen::Vector3d(point[0].get<double>(), point[1].get<double>(), point[2].get<double>());
}

TEST_F(ModelsFigureTest, GeometryMarksTheContactFeetAndTheCom) {
  const nlohmann::json figure = ModelsFigureGeometry(*robot_, *models_, titles_);
  ASSERT_EQ(figure["panels"].size(), 2u);
  const mjModel* m = robot_->model();
  const LeftLeg leg;
  // the hand-made numbers carry the keyframe's 4-6 digits: 1e-9 m is rounding of sin, cos
  const double tolerance = 1e-9;
  for (int i = 0; i < 2; ++i) {
    const nlohmann::json& panel = figure["panels"][i];
    EXPECT_EQ(panel["title"], titles_[i]);
    // both models stand at upright
    ASSERT_EQ((*models_)[i].qpos0, robot_->PoseQpos("upright"));

    // the com: the mass-weighted mean of the bodies' own coms, and on the mirror plane of the
    // left-right symmetric keyframe
    MjDataPtr d = robot_->MakeData();
    mju_copy(d->qpos, (*models_)[i].qpos0.data(), m->nq);
    mj_kinematics(m, d.get());
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    for (int b = 1; b < m->nbody; ++b) weighted += m->body_mass[b] * Eigen::Vector3d(d->xipos + 3 * b);
    weighted /= robot_->TotalMass();
    const Eigen::Vector3d com = Vec(panel["com"]);
    EXPECT_LE((com - weighted).norm(), 1e-12);
    EXPECT_NEAR(com.y(), 0.0, 1e-12);

    // the skeleton has a segment from the knee to the ankle where the hand-made leg has them
    bool shin = false;
    for (const nlohmann::json& segment : panel["skeleton"]) {
      shin = shin || ((Vec(segment[0]) - leg.knee).norm() <= tolerance &&
                      (Vec(segment[1]) - leg.ankle).norm() <= tolerance);
    }
    EXPECT_TRUE(shin) << "no knee-to-ankle segment at " << leg.knee.transpose();
    // the mode's red lines start at the hinges' anchors: one at the knee, two at the ankle
    int at_knee = 0, at_ankle = 0;
    for (const nlohmann::json& line : panel["red"]) {
      if ((Vec(line[0]) - leg.knee).norm() <= tolerance) ++at_knee;
      if ((Vec(line[0]) - leg.ankle).norm() <= tolerance) ++at_ankle;
    }
    EXPECT_EQ(at_knee, 1);
    EXPECT_EQ(at_ankle, 2);

    // both feet in both panels (the union of the contacts), the left one's sole where the
    // hand-made leg puts it
    ASSERT_EQ(panel["feet"].size(), 2u);
    for (const nlohmann::json& foot : panel["feet"]) {
      ASSERT_EQ(foot["corners"].size(), 4u);
      if (foot["body"] != "left_foot") continue;
      for (int c = 0; c < 4; ++c) {
        EXPECT_TRUE(Near(leg.sole_corners, Vec(foot["corners"][c]), tolerance))
            << Vec(foot["corners"][c]).transpose();
      }
    }
    // the first mode: a red line per hinge and three about the base, three green for its
    // linear part
    EXPECT_EQ(panel["red"].size(), static_cast<size_t>(m->njnt - 1 + 3));
    EXPECT_EQ(panel["green"].size(), 3u);
  }
  auto contact = [&](int panel, const std::string& body) {
    for (const nlohmann::json& foot : figure["panels"][panel]["feet"]) {
      if (foot["body"] == body) return foot["contact"].get<bool>();
    }
    ADD_FAILURE() << "no " << body << " in panel " << panel;
    return false;
  };
  EXPECT_TRUE(contact(0, "left_foot"));
  EXPECT_TRUE(contact(0, "right_foot"));
  EXPECT_TRUE(contact(1, "left_foot"));
  EXPECT_FALSE(contact(1, "right_foot"));
}

TEST_F(ModelsFigureTest, WritesThePngAndNoTemporaryFiles) {
  const testing::ScopedTempDir temp("models_figure");
  const std::string folder = temp.path();
  const std::string png = folder + "/models.png";
  RenderModelsFigure(*robot_, *models_, titles_, png);
  ASSERT_TRUE(fs::exists(png));
  // tools/plot_models.py: 2.8 x 6.8 in per column at 100 dpi, saved without trimming
  const auto [width, height] = PngSize(png);
  EXPECT_EQ(width, 560u);
  EXPECT_EQ(height, 680u);
  // drawn, not blank: a blank 560 x 680 png is a few kilobytes
  EXPECT_GT(fs::file_size(png), 20000u);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    EXPECT_EQ(entry.path().filename().string(), "models.png");
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST_F(ModelsFigureTest, ClearErrors) {
  // titles and models must match, and a png that cannot be written names its path
  EXPECT_THROW(ModelsFigureGeometry(*robot_, *models_, {"P1: only one"}), Error);
  EXPECT_THROW(ModelsFigureGeometry(*robot_, {}, {}), Error);
  try {
    RenderModelsFigure(*robot_, *models_, titles_, "/no/such/dir/models.png");
    ADD_FAILURE() << "no error for a missing folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/dir/models.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hbal
