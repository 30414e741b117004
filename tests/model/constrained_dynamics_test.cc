#include "model/constrained_dynamics.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "model/mujoco_compat.h"
#include "model/robot.h"
#include "model/tangent.h"
#include "temp_dir.h"
#include "test_paths.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd RandomVector(int size, double scale, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, scale);
  VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = normal(rng);
  return v;
}

class ConstrainedDynamicsTest : public ::testing::Test {
 protected:
  ConstrainedDynamicsTest() : robot_(Robot::Load(testing::HumanoidPath())) {
    both_feet_ = robot_.BodyIds({"left_foot", "right_foot"});
    upright_ = robot_.PoseQpos("upright");
  }
  // the upright pose and two poses around it, for properties that hold at any pose
  std::vector<VectorXd> Poses() {
    std::mt19937 rng(7);
    std::vector<VectorXd> poses = {upright_};
    for (int i = 0; i < 2; ++i) {
      poses.push_back(IntegratePose(robot_.model(), upright_, RandomVector(38, 0.1, rng)));
    }
    return poses;
  }
  ConstrainedDynamics Dynamics(const VectorXd& qpos, const VectorXd& qvel,
                               const std::vector<int>& bodies) {
    return ComputeConstrainedDynamics(robot_.model(), robot_.data(), qpos, qvel, bodies);
  }

  Robot robot_;
  std::vector<int> both_feet_;
  VectorXd upright_;
};

TEST_F(ConstrainedDynamicsTest, TheStagesUsedGiveMujocosOwnNumbers) {
  // the dynamics skip mujoco's collision and constraint stages: M, h and Sᵀ must be exactly those
  // of mj_forward (every stage), and each choice of terms the same numbers as all of them
  std::mt19937 rng(3);
  const mjModel* m = robot_.model();
  MjDataPtr other = robot_.MakeData(), reference = robot_.MakeData();
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (const VectorXd& qpos : Poses()) {
    const VectorXd qvel = RandomVector(38, 0.5, rng);
    mju_copy(reference->qpos, qpos.data(), m->nq);
    mju_copy(reference->qvel, qvel.data(), m->nv);
    mj_forward(m, reference.get());
    RowMatrix dense(m->nv, m->nv);
    mj_fullM(m, dense.data(), reference->qM);
    const VectorXd h = Eigen::Map<const VectorXd>(reference->qfrc_bias, m->nv) -
                       Eigen::Map<const VectorXd>(reference->qfrc_passive, m->nv);
    std::vector<mjtNum> moment;
    const MatrixXd st = Eigen::Map<const RowMatrix>(
        mjcompat::DenseActuatorMoment(m, reference.get(), &moment), m->nu, m->nv).transpose();
    const ConstrainedDynamics full = Dynamics(qpos, qvel, both_feet_);
    EXPECT_TRUE(full.M == MatrixXd(dense));
    EXPECT_TRUE(full.h == h);
    EXPECT_TRUE(full.St == st);
    const ConstrainedDynamics eom =
        ComputeConstrainedDynamics(m, other.get(), qpos, qvel, both_feet_,
                                   DynamicsTerms::kEquationOfMotion);
    EXPECT_TRUE(eom.M == full.M);
    EXPECT_TRUE(eom.h == full.h);
    EXPECT_TRUE(eom.St == full.St);
    EXPECT_TRUE(eom.Jc == full.Jc);
    EXPECT_TRUE(eom.Jcdot_qvel == full.Jcdot_qvel);
    EXPECT_EQ(eom.Phi.size(), 0);
    const ConstrainedDynamics phi_only = ComputeConstrainedDynamics(
        m, other.get(), qpos, qvel, both_feet_, DynamicsTerms::kPhiOnly);
    EXPECT_TRUE(phi_only.Phi == full.Phi);
  }
}

TEST_F(ConstrainedDynamicsTest, PhiIsSymmetricPsdAndAnnihilatesTheContacts) {
  for (const VectorXd& qpos : Poses()) {
    ConstrainedDynamics dyn = Dynamics(qpos, VectorXd::Zero(38), both_feet_);
    EXPECT_EQ((dyn.Phi - dyn.Phi.transpose()).norm(), 0.0);
    Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(dyn.Phi);
    double largest = eigen.eigenvalues().maxCoeff();
    // round-off of Φ is about 1e-16 times its largest entries
    EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-12 * largest);
    // J_C Φ = 0 (eq. 7), relative to |J_C| |Φ|
    double relative = (dyn.Jc * dyn.Phi).norm() / (dyn.Jc.norm() * dyn.Phi.norm());
    EXPECT_LE(relative, 1e-9);
  }
}

// Φ and φ come from mujoco's sparse factor of M (M⁻¹ = SᵀS); they must be those of eq. (7)
// written out with a dense cholesky of M, to round-off: 1e-12 of the largest entry (both are
// backward stable; M's condition number here is ~1e4)
TEST_F(ConstrainedDynamicsTest, PhiFromTheSparseFactorIsTheDenseFormula) {
  std::mt19937 rng(11);
  const std::vector<std::vector<int>> contacts = {both_feet_, robot_.BodyIds({"left_foot"}), {}};
  for (const VectorXd& qpos : Poses()) {
    const VectorXd qvel = RandomVector(38, 0.5, rng);
    for (const std::vector<int>& bodies : contacts) {
      const ConstrainedDynamics dyn = Dynamics(qpos, qvel, bodies);
      Eigen::LLT<MatrixXd> m_llt(dyn.M);
      ASSERT_EQ(m_llt.info(), Eigen::Success);
      MatrixXd phi = m_llt.solve(MatrixXd::Identity(38, 38));
      VectorXd phi_vector = VectorXd::Zero(38);
      if (!bodies.empty()) {
        const MatrixXd x = m_llt.solve(dyn.Jc.transpose());
        Eigen::LLT<MatrixXd> a_llt(dyn.Jc * x);
        phi -= x * a_llt.solve(x.transpose());
        phi_vector = -x * a_llt.solve(dyn.Jcdot_qvel);
      }
      phi_vector -= phi * dyn.h;
      const double scale = phi.cwiseAbs().maxCoeff();
      EXPECT_LE((dyn.Phi - phi).cwiseAbs().maxCoeff(), 1e-12 * scale) << bodies.size();
      EXPECT_LE((dyn.phi - phi_vector).cwiseAbs().maxCoeff(),
                1e-12 * std::max(1.0, phi_vector.cwiseAbs().maxCoeff()))
          << bodies.size();
      EXPECT_EQ((dyn.Phi - dyn.Phi.transpose()).norm(), 0.0);
    }
  }
}

int ZeroEigenvalues(const MatrixXd& phi) {
  Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(phi, Eigen::EigenvaluesOnly);
  const VectorXd& values = eigen.eigenvalues();
  return static_cast<int>((values.array() <= 1e-9 * values.maxCoeff()).count());
}

TEST_F(ConstrainedDynamicsTest, ZeroEigenvaluesAreSixPerFoot) {
  std::vector<int> left_foot = robot_.BodyIds({"left_foot"});
  for (const VectorXd& qpos : Poses()) {
    EXPECT_EQ(ZeroEigenvalues(Dynamics(qpos, VectorXd::Zero(38), both_feet_).Phi), 12);
    EXPECT_EQ(ZeroEigenvalues(Dynamics(qpos, VectorXd::Zero(38), left_foot).Phi), 6);
    EXPECT_EQ(ZeroEigenvalues(Dynamics(qpos, VectorXd::Zero(38), {}).Phi), 0);
    EXPECT_EQ(SymmetricRank(Dynamics(qpos, VectorXd::Zero(38), both_feet_).Phi), 26);
  }
}

TEST_F(ConstrainedDynamicsTest, EquationSevenKeepsTheFeetOnTheGround) {
  std::mt19937 rng(11);
  for (const VectorXd& qpos : Poses()) {
    for (int trial = 0; trial < 5; ++trial) {
      VectorXd qvel = RandomVector(38, 0.5, rng);
      VectorXd tau = RandomVector(32, 20.0, rng);
      ConstrainedDynamics dyn = Dynamics(qpos, qvel, both_feet_);
      VectorXd qacc = dyn.Acceleration(tau);
      // eq. (6): J_C θ̈ + J̇_C θ̇ = 0, relative to the size of either term
      double scale = dyn.Jc.norm() * qacc.norm() + dyn.Jcdot_qvel.norm();
      EXPECT_LE((dyn.Jc * qacc + dyn.Jcdot_qvel).norm(), 1e-8 * scale);
    }
  }
}

TEST_F(ConstrainedDynamicsTest, ContactJacobianRateIsTheFootAccelerationAtZeroQacc) {
  // along θ(t) = θ ⊕ t θ̇ the generalized acceleration is zero, so the foot's acceleration
  // there is J̇_C θ̇: its position by a second difference, its angular acceleration from mujoco
  const mjModel* m = robot_.model();
  mjData* d = robot_.data();
  std::mt19937 rng(3);
  VectorXd qvel = RandomVector(38, 0.5, rng);
  ConstrainedDynamics dyn = Dynamics(upright_, qvel, both_feet_);
  double scale = dyn.Jcdot_qvel.norm();
  const double h = 1e-4;
  for (int i = 0; i < 2; ++i) {
    int foot = both_feet_[i];
    Eigen::Vector3d position[3];
    for (int s = -1; s <= 1; ++s) {
      Eigen::Map<VectorXd>(d->qpos, 39) = IntegratePose(m, upright_, qvel, s * h);
      mj_kinematics(m, d);
      position[s + 1] = Eigen::Map<Eigen::Vector3d>(d->xpos + 3 * foot);
    }
    Eigen::Vector3d linear = (position[0] - 2 * position[1] + position[2]) / (h * h);
    // the second difference errs by about h² times the fourth derivative plus 4e-16 / h²,
    // near 1e-7 relative: 1e-5 leaves margin
    EXPECT_LE((dyn.Jcdot_qvel.segment<3>(6 * i) - linear).norm(), 1e-5 * scale)
        << dyn.Jcdot_qvel.segment<3>(6 * i).transpose() << " vs " << linear.transpose();

    // mujoco's body acceleration with qacc = 0 and gravity off: its rotational part
    MjModelPtr model(mj_copyModel(nullptr, m));
    mju_zero3(model->opt.gravity);
    MjDataPtr data(mj_makeData(model.get()));
    Eigen::Map<VectorXd>(data->qpos, 39) = upright_;
    Eigen::Map<VectorXd>(data->qvel, 38) = qvel;
    mj_forward(model.get(), data.get());
    mju_zero(data->qacc, 38);
    mj_rnePostConstraint(model.get(), data.get());
    double acc[6];  // rotational, then translational
    mj_objectAcceleration(model.get(), data.get(), mjOBJ_BODY, foot, acc, 0);
    // the same recursion as mujoco's: equal to round-off
    EXPECT_LE((dyn.Jcdot_qvel.segment<3>(6 * i + 3) - Eigen::Map<Eigen::Vector3d>(acc)).norm(),
              1e-12 * scale);
    // (its translational part is not the classical acceleration in 2.2: the second difference
    // above checks ours)
  }
}

// the humanoid with both feet welded to the world by stiff weld equalities, contacts off
class WeldedHumanoid {
 public:
  WeldedHumanoid(Robot& robot, const VectorXd& qpos, const std::vector<int>& feet) {
    // mujoco resolves an include relative to the including file's folder
    const testing::ScopedTempDir temp("constrained_dynamics");
    const std::string folder = temp.path();
    std::string include = std::filesystem::relative(testing::HumanoidPath(), folder).string();
    std::string xml = "<mujoco><include file=\"" + include +
                      "\"/><option><flag contact=\"disable\"/></option><equality>";
    for (int foot : feet) {
      // the stiffest impedance mujoco allows; solref is irrelevant at zero error
      xml += "<weld body1=\"" + robot.BodyName(foot) +
             "\" solimp=\"0.9999 0.9999 0.001\" solref=\"0.002 1\"/>";
    }
    xml += "</equality></mujoco>";
    std::string path = folder + "/welded_humanoid.xml";
    std::ofstream(path) << xml;
    robot_ = std::make_unique<Robot>(Robot::Load(path));
    mjModel* m = robot_->mutable_model();
    mjData* d = robot_->data();
    // weld each foot where it is at qpos: relpose = the world's pose in the foot frame
    Eigen::Map<VectorXd>(d->qpos, m->nq) = qpos;
    mj_kinematics(m, d);
    for (int e = 0; e < m->neq; ++e) {
      int foot = m->eq_obj1id[e];
      mjtNum* data = m->eq_data + e * mjNEQDATA;
      mju_zero3(data);
      mjtNum quat[4], pos[3];
      mju_negQuat(quat, d->xquat + 4 * foot);
      mju_rotVecQuat(pos, d->xpos + 3 * foot, quat);
      mju_scl3(data + 3, pos, -1);
      mju_copy4(data + 6, quat);
    }
  }
  // mujoco's forward dynamics at (qpos, qvel) with ctrl = tau
  VectorXd Acceleration(const VectorXd& qpos, const VectorXd& qvel, const VectorXd& tau,
                        double* weld_error) {
    const mjModel* m = robot_->model();
    mjData* d = robot_->data();
    Eigen::Map<VectorXd>(d->qpos, m->nq) = qpos;
    Eigen::Map<VectorXd>(d->qvel, m->nv) = qvel;
    Eigen::Map<VectorXd>(d->ctrl, m->nu) = tau;
    mj_forward(m, d);
    *weld_error = Eigen::Map<VectorXd>(d->efc_pos, d->nefc).norm();
    return Eigen::Map<VectorXd>(d->qacc, m->nv);
  }
  // how soft mujoco's welds were at the last Acceleration: the largest R_i / A_ii over the weld
  // rows, R its regulariser ((1 − d)/d times its estimate of A_ii) and A = J M⁻¹ Jᵀ of its own
  // rows J (a rotational row is half of J_C's). a row's force falls short of a rigid weld's by
  // about R_i / (A_ii + R_i). 2.2.2 estimates every row from the body's translational inverse
  // weight (0.449 for robot A's feet, R 4.5e-5), 3.5.0 a rotational row from the rotational one
  // (56.9, R 5.7e-3, 127x): robot A's softness 6.7e-5 to 1.5e-4 (2.2.2), 8.0e-4 to 1.1e-3
  // (3.5.0) at the poses below
  double Softness(const MatrixXd& mass) const {
    const mjModel* m = robot_->model();
    const mjData* d = robot_->data();
    EXPECT_FALSE(mj_isSparse(m));  // efc_J dense, row-major
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                         Eigen::RowMajor>> j(d->efc_J, d->nefc, m->nv);
    const MatrixXd a = j * mass.llt().solve(j.transpose());
    double softness = 0;
    for (int i = 0; i < d->nefc; ++i) softness = std::max(softness, d->efc_R[i] / a(i, i));
    return softness;
  }

 private:
  std::unique_ptr<Robot> robot_;
};

// mujoco 3 has J̇ itself (mj_jacDot): the hand-written J̇_C θ̇ (the bodies' accelerations from
// cdof_dot, only along the feet's chains) is its J̇ θ̇ at each foot's origin, to round-off
// (1e-12 of the rate's norm: a sum of ~40 terms of that size). under 2.2.2, skipped
TEST_F(ConstrainedDynamicsTest, ContactJacobianRateIsMujoco3sJacDot) {
  const mjModel* m = robot_.model();
  mjData* d = robot_.data();
  std::mt19937 rng(5);
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMatrix jacp(3, m->nv), jacr(3, m->nv);
  for (const VectorXd& qpos : Poses()) {
    const VectorXd qvel = RandomVector(38, 0.5, rng);
    const ConstrainedDynamics dyn = Dynamics(qpos, qvel, both_feet_);
    for (int i = 0; i < 2; ++i) {
      const int foot = both_feet_[i];
      if (!mjcompat::JacobianDot(m, d, jacp.data(), jacr.data(), d->xpos + 3 * foot, foot)) {
        GTEST_SKIP() << "mujoco " << mj_versionString() << " has no mj_jacDot";
      }
      VectorXd rate(6);
      rate << jacp * qvel, jacr * qvel;
      EXPECT_LE((dyn.Jcdot_qvel.segment<6>(6 * i) - rate).norm(),
                1e-12 * dyn.Jcdot_qvel.norm())
          << dyn.Jcdot_qvel.segment<6>(6 * i).transpose() << " vs " << rate.transpose();
    }
  }
}

TEST_F(ConstrainedDynamicsTest, EquationSevenMatchesMujocoWithWeldedFeetAtRest) {
  std::mt19937 rng(5);
  for (const VectorXd& qpos : Poses()) {
    WeldedHumanoid welded(robot_, qpos, both_feet_);
    for (int trial = 0; trial < 5; ++trial) {
      VectorXd tau = RandomVector(32, 20.0, rng);
      ConstrainedDynamics dyn = Dynamics(qpos, VectorXd::Zero(38), both_feet_);
      double weld_error;
      VectorXd mujoco = welded.Acceleration(qpos, VectorXd::Zero(38), tau, &weld_error);
      ASSERT_LE(weld_error, 1e-12);
      // mujoco's welds are soft, at impedance d = 0.9999 too, the stiffest it allows (Softness).
      // measured, |θ̈ − ours| / |θ̈| over the softness: at most 1.0 (2.2.2) and 5.1 (3.5.0);
      // 10 bounds it with margin
      VectorXd ours = dyn.Acceleration(tau);
      const double softness = welded.Softness(dyn.M);
      EXPECT_LE((mujoco - ours).norm(), 10 * softness * ours.norm())
          << "softness " << softness << "\nmujoco " << mujoco.transpose() << "\nours "
          << ours.transpose();
    }
  }
}

TEST_F(ConstrainedDynamicsTest, WeldedMujocoInMotionOmitsTheJacobianRateTerm) {
  // mujoco's equality constraints ask J θ̈ = a_ref, with a_ref from the constraint's position
  // and velocity errors only; the J̇θ̇ term of eq. (6) is left to that stabilisation. so in
  // motion mujoco's θ̈ is eq. (7) without the J̇θ̇ part of φ, up to the soft-weld error above.
  std::mt19937 rng(9);
  for (const VectorXd& qpos : Poses()) {
    WeldedHumanoid welded(robot_, qpos, both_feet_);
    ConstrainedDynamics at_rest = Dynamics(qpos, VectorXd::Zero(38), both_feet_);
    const MatrixXd& jc = at_rest.Jc;
    for (int trial = 0; trial < 3; ++trial) {
      // a velocity the welds allow (J_C θ̇ = 0), so mujoco's reference acceleration is zero
      VectorXd raw = RandomVector(38, 0.5, rng);
      VectorXd qvel = raw - jc.transpose() * (jc * jc.transpose()).ldlt().solve(jc * raw);
      VectorXd tau = RandomVector(32, 2.0, rng);
      ConstrainedDynamics dyn = Dynamics(qpos, qvel, both_feet_);
      double weld_error;
      VectorXd mujoco = welded.Acceleration(qpos, qvel, tau, &weld_error);
      VectorXd ours = dyn.Acceleration(tau);
      MatrixXd x = dyn.M.llt().solve(dyn.Jc.transpose());
      VectorXd rate_term = -x * (dyn.Jc * x).llt().solve(dyn.Jcdot_qvel);
      // the welds' softness as at rest; here the weight they carry is a larger part of the
      // forces than the torques (2 N·m): measured at most 6.2 (2.2.2) and 29 (3.5.0) times the
      // softness, relative to |θ̈|; 60 bounds it
      const double softness = welded.Softness(dyn.M);
      EXPECT_LE((mujoco - (ours - rate_term)).norm(), 60 * softness * ours.norm())
          << "softness " << softness;
      EXPECT_GE((mujoco - ours).norm(), 0.5 * rate_term.norm());
    }
  }
}

// a floating body with two one-hinge bodies below it, side by side (`nested` false) or one below
// the other: the same nv (8) and nu (2), other trees, motors of other gears
std::string TwoHingeModel(bool nested, double gear) {
  const std::string b = R"(<body name="b" pos="0 .1 -.2"><joint name="jb" axis="0 1 0"/>
      <geom size=".05" mass="0.7"/></body>)";
  return std::string(R"(<mujoco><worldbody><body name="base" pos="0 0 1"><freejoint/>
    <geom size=".1" mass="3"/><body name="a" pos="0 0 -.2"><joint name="ja" axis="1 0 0"/>
      <geom size=".05" mass="0.5"/>)") +
         (nested ? b + "</body>" : "</body>" + b) + R"(</body></worldbody><actuator>
    <motor joint="ja" gear=")" + std::to_string(gear) + R"("/>
    <motor joint="jb" gear=")" + std::to_string(2 * gear) + R"("/></actuator></mujoco>)";
}

// Φ another way: a null-space basis Z of J_C (its right singular vectors past its rank),
// Φ = Z (Zᵀ M Z)⁻¹ Zᵀ (METHOD.md), which needs no independent rows
MatrixXd NullSpacePhi(const ConstrainedDynamics& dyn) {
  Eigen::JacobiSVD<MatrixXd> svd(dyn.Jc, Eigen::ComputeFullV);
  svd.setThreshold(1e-9);
  const MatrixXd z = svd.matrixV().rightCols(dyn.Jc.cols() - svd.rank());
  return z * (z.transpose() * dyn.M * z).ldlt().solve(z.transpose());
}

// legs of five joints (no ankle roll, tests/robots/five_joint_legs.xml), soles flat, knees bent
class FiveJointLegsTest : public ::testing::Test {
 protected:
  FiveJointLegsTest()
      : robot_(Robot::Load(testing::RepoPath("tests/robots/five_joint_legs.xml"))) {
    feet_ = robot_.BodyIds({"left_foot", "right_foot"});
    bent_ = Eigen::Map<const VectorXd>(robot_.model()->qpos0, robot_.nq());
    for (const char* side : {"left", "right"}) {
      const std::string s = side;
      Set(s + "_hip_pitch", -0.15);
      Set(s + "_knee", 0.3);
      Set(s + "_ankle_pitch", -0.15);
    }
  }
  void Set(const std::string& joint, double value) {
    bent_[robot_.model()->jnt_qposadr[mj_name2id(robot_.model(), mjOBJ_JOINT, joint.c_str())]] =
        value;
  }

  Robot robot_;
  std::vector<int> feet_;
  VectorXd bent_;
};

TEST_F(FiveJointLegsTest, TheFeetsRowsHaveRankElevenAndPhiIsTheNullSpaceFormula) {
  const mjModel* m = robot_.model();
  std::mt19937 rng(5);
  // a velocity the contacts allow: a random one less its part in J_C's row space
  const ConstrainedDynamics at_rest = ComputeConstrainedDynamics(
      m, robot_.data(), bent_, VectorXd::Zero(m->nv), feet_, DynamicsTerms::kEquationOfMotion);
  VectorXd qvel = RandomVector(m->nv, 0.3, rng);
  qvel -= at_rest.Jc.completeOrthogonalDecomposition().solve(at_rest.Jc * qvel);
  const ConstrainedDynamics dyn =
      ComputeConstrainedDynamics(m, robot_.data(), bent_, qvel, feet_);
  // one of the 12 rows depends on the others: the lateral force through both hips' centres
  ASSERT_EQ(dyn.Jc.rows(), 12);
  EXPECT_EQ(dyn.dependent_rows.size(), 1u);
  Eigen::JacobiSVD<MatrixXd> svd(dyn.Jc);
  svd.setThreshold(1e-9);
  EXPECT_EQ(svd.rank(), 11);
  EXPECT_EQ(IndependentRows(dyn.Jc).size(), 11u);
  // 1e-9 of Φ's largest entry: the two formulas' round-off (J_C's singular values span 1e-2..1e1)
  const MatrixXd reference = NullSpacePhi(dyn);
  EXPECT_LT((dyn.Phi - reference).cwiseAbs().maxCoeff(), 1e-9 * reference.cwiseAbs().maxCoeff());
  // n − 11 non-zero eigenvalues, and Φ J_Cᵀ = 0 on all 12 rows
  EXPECT_EQ(SymmetricRank(dyn.Phi), m->nv - 11);
  EXPECT_LT((dyn.Phi * dyn.Jc.transpose()).cwiseAbs().maxCoeff(), 1e-9);
  // φ keeps the independent rows' contact: J_C θ̈ + J̇_C θ̇ = 0 at θ̈ = Φ Sᵀ τ + φ (eq. 7), any
  // τ (the dependent row's J̇_C θ̇ is the others' only to first order in the pose: a motion that
  // rolls the pelvis parts the two hips' lines), to 1e-9 of the largest term
  const VectorXd tau = RandomVector(m->nu, 5, rng);
  const VectorXd qacc = dyn.Acceleration(tau);
  const std::vector<int> rows = IndependentRows(dyn.Jc);
  const VectorXd residual = dyn.Jc(rows, Eigen::all) * qacc + dyn.Jcdot_qvel(rows);
  EXPECT_LT(residual.cwiseAbs().maxCoeff(),
            1e-9 * std::max((dyn.Jc * qacc).cwiseAbs().maxCoeff(),
                            dyn.Jcdot_qvel.cwiseAbs().maxCoeff()));
}

TEST(DependentRowsTest, ARowInTheSpanOfTheRowsBeforeItIsDependent) {
  // rows 0 and 1 independent, row 2 = row 0 + row 1, row 3 zero, row 4 a new direction tilted
  // 0.1° from row 0: 3e-6 of sin² is below kDependentRow (1e-4), so it depends too
  MatrixXd a = MatrixXd::Zero(6, 4);
  a.row(0) << 1, 0, 0, 0;
  a.row(1) << 0, 2, 0, 0;
  a.row(2) = a.row(0) + a.row(1);
  const double tilt = 0.1 * M_PI / 180;
  a.row(4) << std::cos(tilt), 0, std::sin(tilt), 0;
  a.row(5) << 0, 0, 0, 3;
  EXPECT_EQ(DependentRows(a * a.transpose()), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(IndependentRows(a), (std::vector<int>{0, 1, 5}));
  // tilted 5°, sin² = 7.6e-3: independent
  a.row(4) << std::cos(50 * tilt), 0, std::sin(50 * tilt), 0;
  EXPECT_EQ(IndependentRows(a), (std::vector<int>{0, 1, 4, 5}));
}

TEST(EquationOfMotionFromDataTest, OneBufferFollowsModelsOfOneSizeWithOtherTrees) {
  // the equation of motion read into one ConstrainedDynamics from two models in turn: M must be
  // mujoco's mj_fullM and Sᵀ its actuator moments each time (M's scatter table is kept for a
  // tree, Sᵀ copied only when its bytes change: both must follow the model; with the table
  // kept from the other tree, M(7, 6) and M(7, 5) trade places)
  testing::ScopedTempDir dir("dense_inertia");
  char error[200] = "";
  MjModelPtr side(mj_loadXML(dir.Write("side.xml", TwoHingeModel(false, 2)).c_str(), nullptr,
                             error, sizeof(error)));
  ASSERT_TRUE(side) << error;
  MjModelPtr nested(mj_loadXML(dir.Write("nested.xml", TwoHingeModel(true, 5)).c_str(), nullptr,
                               error, sizeof(error)));
  ASSERT_TRUE(nested) << error;
  ASSERT_EQ(side->nv, nested->nv);
  ASSERT_NE(side->dof_parentid[7], nested->dof_parentid[7]);
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::mt19937 rng(11);
  ConstrainedDynamics dyn;
  for (int round = 0; round < 4; ++round) {
    const mjModel* m = round % 2 == 0 ? side.get() : nested.get();
    MjDataPtr d(mj_makeData(m));
    Eigen::Map<VectorXd>(d->qpos + 7, 2) = RandomVector(2, 0.5, rng);
    Eigen::Map<VectorXd>(d->qvel, m->nv) = RandomVector(m->nv, 0.5, rng);
    mj_forward(m, d.get());
    EquationOfMotionFromData(m, d.get(), {mj_name2id(m, mjOBJ_BODY, "b")}, &dyn);
    RowMatrix dense(m->nv, m->nv);
    mj_fullM(m, dense.data(), d->qM);
    EXPECT_TRUE(dyn.M == MatrixXd(dense)) << "round " << round << "\n" << dyn.M;
    std::vector<mjtNum> moment;
    const MatrixXd st = Eigen::Map<const RowMatrix>(
        mjcompat::DenseActuatorMoment(m, d.get(), &moment), m->nu, m->nv).transpose();
    EXPECT_TRUE(dyn.St == st) << "round " << round << "\n" << dyn.St;
  }
}

}  // namespace
}  // namespace hbal
