#include "reduction/reduced_model.h"

#include <cmath>
#include <string>

#include "model/constrained_dynamics.h"
#include "model/holding_torque.h"
#include "model/tangent.h"
#include "model/util/error.h"
#include "reduction/linearization.h"

namespace hbal {

Eigen::VectorXd ReducedModel::ReducedCoordinates(const mjModel* m,
                                                 const Eigen::VectorXd& qpos) const {
  Eigen::VectorXd difference, q;
  ReducedCoordinates(m, qpos.data(), &difference, &q);
  return q;
}

void ReducedModel::ReducedCoordinates(const mjModel* m, const double* qpos,
                                      Eigen::VectorXd* difference, Eigen::VectorXd* q) const {
  PoseDifference(m, qpos0.data(), qpos, difference);
  q->noalias() = U.transpose() * *difference;
}

Eigen::VectorXd ReducedModel::FullPose(const mjModel* m, const Eigen::VectorXd& q) const {
  return IntegratePose(m, qpos0, U * q);
}

void StateSpace(const Eigen::VectorXd& sigma, const Eigen::MatrixXd& g, const Eigen::MatrixXd& c,
                Eigen::MatrixXd* a, Eigen::MatrixXd* b) {
  const int k = static_cast<int>(sigma.size());
  a->setZero(2 * k, 2 * k);
  a->topRightCorner(k, k).setIdentity();
  a->bottomLeftCorner(k, k) = -(sigma.asDiagonal() * g);
  a->bottomRightCorner(k, k) = -(sigma.asDiagonal() * c);
  b->setZero(2 * k, k);
  b->bottomRows(k) = sigma.asDiagonal();
}

ReducedModel DeriveReducedModel(Robot& robot, const Eigen::VectorXd& qpos0,
                                const DeriveOptions& options, DeriveWorkspace* workspace) {
  const mjModel* m = robot.model();
  mjData* d = robot.data();
  if (workspace && &workspace->robot() != &robot) {
    throw Error("derivation: the workspace belongs to another robot");
  }
  const std::vector<mjData*> data = workspace ? workspace->data() : std::vector<mjData*>{d};
  if (qpos0.size() != m->nq) {
    throw Error("qpos0 has " + std::to_string(qpos0.size()) + " numbers; the model has nq = " +
                std::to_string(m->nq));
  }
  for (int i = 0; i < qpos0.size(); ++i) {
    if (!std::isfinite(qpos0[i])) throw Error("qpos0[" + std::to_string(i) + "] is not finite");
  }
  ReducedModel model;
  model.mjcf = robot.path();
  model.contacts = options.contacts;
  model.contact_bodies = robot.BodyIds(options.contacts);
  model.qpos0 = qpos0;
  model.nv = m->nv;
  model.epsilon = options.epsilon;
  model.sampling = options.sampling;
  model.method = options.method == TermsMethod::kSampled ? "sampled" : "analytic";
  model.selection = ModeSelectionName(options.selection);

  // eq. (8) and Φ₀ (eq. 7), one on each of two threads
  ContactTorque hold;
  ConstrainedDynamics dyn0;
  ParallelFor(2, data, [&](int i, mjData* scratch) {
    if (i == 0) {
      hold = ComputeHoldingTorque(m, scratch, qpos0, model.contact_bodies);
    } else {
      dyn0 = ComputeConstrainedDynamics(m, scratch, qpos0, Eigen::VectorXd::Zero(m->nv),
                                        model.contact_bodies, DynamicsTerms::kPhiOnly);
    }
  });
  model.tau0 = hold.tau;
  model.tau0_floor_can_hold = hold.FloorCanHold();

  // eqs. (11)-(12), (24)-(27)
  ModeBasis basis = SelectModes(dyn0.Phi, options.order, options.selection, options.rank_tolerance);
  model.rank = basis.rank;
  model.Phi = dyn0.Phi;
  model.constraints = static_cast<int>(dyn0.Jc.rows());
  model.independent_constraints = model.constraints - static_cast<int>(dyn0.dependent_rows.size());
  model.singular_values = basis.singular_values;
  model.k = options.order;
  model.Sigma = basis.Sigma;
  model.U = basis.U;
  model.input_map = basis.U.transpose() * dyn0.St;

  // eqs. (10), (21)-(22): only Γ Û and Λ Û are needed, along the k modes
  ModeLinearization lin = LinearizeAlongModes(m, data, qpos0, model.tau0, model.contact_bodies,
                                              basis.U, options.epsilon);
  model.G_analytic = AnalyticG(lin, basis);
  model.C_analytic = AnalyticC(lin, basis);
  // eq. (23)
  SampledTerms sampled = FitSampledTerms(m, data, qpos0, model.tau0, model.contact_bodies, basis,
                                         model.input_map, options.sampling);
  model.G_sampled = sampled.G;
  model.C_sampled = sampled.C;
  model.G_fit_residual = sampled.G_residual;
  model.C_fit_rms = sampled.C_rms;
  model.G_relative_difference =
      (sampled.G - model.G_analytic).norm() / model.G_analytic.norm();
  bool use_sampled = options.method == TermsMethod::kSampled;
  model.G = use_sampled ? model.G_sampled : model.G_analytic;
  model.C = use_sampled ? model.C_sampled : model.C_analytic;
  StateSpace(model.Sigma, model.G, model.C, &model.A, &model.B);

  // what each mode does: the com shift per unit q, and the dof names
  Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq) = qpos0;
  mj_kinematics(m, d);
  mj_comPos(m, d);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> com_jac(3, m->nv);
  mj_jacSubtreeCom(m, d, com_jac.data(), 0);
  model.com_directions = com_jac * model.U;
  for (int dof = 0; dof < m->nv; ++dof) model.dof_names.push_back(robot.DofName(dof));
  return model;
}

}  // namespace hbal
