// the figure of a run's models (the paper's fig. 10): two models of the robot, double support
// and left foot only, give a png of the expected size and geometry that marks each model's
// contact feet and puts the com where mujoco does.
#include "cli/models_figure.h"

#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "model/error.h"
#include "model/pose_ik.h"
#include "model/robot.h"
#include "model/sole.h"
#include "reduction/reduced_model.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

namespace fs = std::filesystem;

ReducedModel Derive(const Robot& robot, const std::vector<std::string>& contacts) {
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

TEST_F(ModelsFigureTest, GeometryMarksTheContactFeetAndTheCom) {
  const nlohmann::json figure = ModelsFigureGeometry(*robot_, *models_, titles_);
  ASSERT_EQ(figure["panels"].size(), 2u);
  const mjModel* m = robot_->model();
  MjDataPtr d = robot_->MakeData();
  for (int i = 0; i < 2; ++i) {
    const nlohmann::json& panel = figure["panels"][i];
    EXPECT_EQ(panel["title"], titles_[i]);
    const ReducedModel& model = (*models_)[i];
    mju_copy(d->qpos, model.qpos0.data(), m->nq);
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    const Eigen::Vector3d com = CenterOfMass(d.get());
    // the same mujoco computation on the same pose: equal up to round-off
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(panel["com"][r].get<double>(), com[r], 1e-12);

    // both feet in both panels (the union of the contacts), each with its sole
    ASSERT_EQ(panel["feet"].size(), 2u);
    for (const nlohmann::json& foot : panel["feet"]) {
      const Sole sole = FindSole(m, d.get(), robot_->BodyId(foot["body"].get<std::string>()));
      ASSERT_EQ(foot["corners"].size(), 4u);
      for (int c = 0; c < kSoleCorners; ++c) {
        // FindSole at the same kinematics: equal up to round-off
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(foot["corners"][c][r].get<double>(), sole.corners[c][r], 1e-12);
        }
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
