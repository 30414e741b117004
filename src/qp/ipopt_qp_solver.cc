#include "qp/ipopt_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
// ipopt's headers have unused parameters; with -I (pkg-config) rather than -isystem they warn
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#pragma GCC diagnostic pop

#include "model/util/error.h"

namespace hbal {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// ipopt takes a bound at or beyond ±1e19 (nlp_{lower,upper}_bound_inf) as absent
constexpr double kIpoptInfinity = 2e19;

// where ipopt starts: x, and for a warm start the multipliers of the previous solution too
struct StartPoint {
  Eigen::VectorXd x;
  Eigen::VectorXd z_lower, z_upper, lambda;
  bool multipliers = false;
};

// the qp seen as an ipopt nlp. it points at the problem of the solve in progress and keeps the
// solution ipopt hands back; its buffers are reused from one solve to the next.
class QpNlp : public Ipopt::TNLP {
 public:
  // qp and start must outlive the solve
  void Set(const QuadraticProgram* qp, const StartPoint* start) {
    qp_ = qp;
    start_ = start;
    const int n = qp->variables();
    equalities_ = static_cast<int>(qp->A_eq.rows());
    inequalities_ = static_cast<int>(qp->A_in.rows());
    hessian_ = qp->H;
    hessian_ += qp->H.transpose();
    hessian_ *= 0.5;
    gradient_.resize(n);
    finalized_ = false;
    // the nonzeros of this qp only: ipopt asks for the structure anew in every solve
    jacobian_rows_.clear();
    jacobian_cols_.clear();
    for (int r = 0; r < equalities_; ++r) {
      for (int c = 0; c < n; ++c) {
        if (qp->A_eq(r, c) != 0) {
          jacobian_rows_.push_back(r);
          jacobian_cols_.push_back(c);
        }
      }
    }
    for (int r = 0; r < inequalities_; ++r) {
      for (int c = 0; c < n; ++c) {
        if (qp->A_in(r, c) != 0) {
          jacobian_rows_.push_back(equalities_ + r);
          jacobian_cols_.push_back(c);
        }
      }
    }
    hessian_rows_.clear();
    hessian_cols_.clear();
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c <= r; ++c) {
        if (hessian_(r, c) != 0) {
          hessian_rows_.push_back(r);
          hessian_cols_.push_back(c);
        }
      }
    }
  }

  bool finalized() const { return finalized_; }
  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& z_lower() const { return z_lower_; }
  const Eigen::VectorXd& z_upper() const { return z_upper_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = qp_->variables();
    m = equalities_ + inequalities_;
    nnz_jac_g = static_cast<Index>(jacobian_rows_.size());
    nnz_h_lag = static_cast<Index>(hessian_rows_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::isinf(qp_->lower[i]) ? -kIpoptInfinity : qp_->lower[i];
      x_u[i] = std::isinf(qp_->upper[i]) ? kIpoptInfinity : qp_->upper[i];
    }
    for (Index i = 0; i < equalities_; ++i) g_l[i] = g_u[i] = qp_->b_eq[i];
    for (Index i = 0; i < inequalities_; ++i) {
      g_l[equalities_ + i] = qp_->b_in[i];
      g_u[equalities_ + i] = kIpoptInfinity;
    }
    return m == equalities_ + inequalities_;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) {
      if (start_->x.size() != n) return false;
      Eigen::Map<Eigen::VectorXd>(x, n) = start_->x;
    }
    if (init_z) {
      if (!start_->multipliers || start_->z_lower.size() != n) return false;
      Eigen::Map<Eigen::VectorXd>(z_L, n) = start_->z_lower;
      Eigen::Map<Eigen::VectorXd>(z_U, n) = start_->z_upper;
    }
    if (init_lambda) {
      if (!start_->multipliers || start_->lambda.size() != m) return false;
      Eigen::Map<Eigen::VectorXd>(lambda, m) = start_->lambda;
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool /*new_x*/, Number& obj_value) override {
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    gradient_.noalias() = hessian_ * xv;
    obj_value = 0.5 * xv.dot(gradient_) + qp_->g.dot(xv);
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index n, const Number* x, bool /*new_x*/, Number* grad_f) override {
    Eigen::Map<Eigen::VectorXd> grad(grad_f, n);
    grad.noalias() = hessian_ * Eigen::Map<const Eigen::VectorXd>(x, n);
    grad += qp_->g;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool /*new_x*/, Index m, Number* g) override {
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd> gv(g, m);
    if (equalities_ > 0) gv.head(equalities_).noalias() = qp_->A_eq * xv;
    if (inequalities_ > 0) gv.tail(inequalities_).noalias() = qp_->A_in * xv;
    return true;
  }

  // the nonzeros of [A_eq; A_in], row by row
  bool eval_jac_g(Index /*n*/, const Number* /*x*/, bool /*new_x*/, Index /*m*/, Index nele_jac,
                  Index* iRow, Index* jCol, Number* values) override {
    if (nele_jac != static_cast<Index>(jacobian_rows_.size())) return false;
    for (Index k = 0; k < nele_jac; ++k) {
      const int r = jacobian_rows_[k], c = jacobian_cols_[k];
      if (values == nullptr) {
        iRow[k] = r;
        jCol[k] = c;
      } else {
        values[k] = r < equalities_ ? qp_->A_eq(r, c) : qp_->A_in(r - equalities_, c);
      }
    }
    return true;
  }

  // the nonzeros of the lower triangle of (H + Hᵀ)/2; the constraints add nothing (linear)
  bool eval_h(Index /*n*/, const Number* /*x*/, bool /*new_x*/, Number obj_factor, Index /*m*/,
              const Number* /*lambda*/, bool /*new_lambda*/, Index nele_hess, Index* iRow,
              Index* jCol, Number* values) override {
    if (nele_hess != static_cast<Index>(hessian_rows_.size())) return false;
    for (Index k = 0; k < nele_hess; ++k) {
      if (values == nullptr) {
        iRow[k] = hessian_rows_[k];
        jCol[k] = hessian_cols_[k];
      } else {
        values[k] = obj_factor * hessian_(hessian_rows_[k], hessian_cols_[k]);
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x,
                         const Number* z_L, const Number* z_U, Index m, const Number* /*g*/,
                         const Number* lambda, Number /*obj_value*/,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    z_lower_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    z_upper_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    finalized_ = true;
  }

 private:
  const QuadraticProgram* qp_ = nullptr;
  const StartPoint* start_ = nullptr;
  int equalities_ = 0;
  int inequalities_ = 0;
  Eigen::MatrixXd hessian_;                         // (H + Hᵀ)/2
  Eigen::VectorXd gradient_;                        // scratch of eval_f
  std::vector<int> jacobian_rows_, jacobian_cols_;  // nonzeros of [A_eq; A_in]
  std::vector<int> hessian_rows_, hessian_cols_;    // nonzeros of the lower triangle

  bool finalized_ = false;
  Eigen::VectorXd x_, z_lower_, z_upper_, lambda_;
};

}  // namespace

class IpoptQpSolver::Impl {
 public:
  // one ipopt run; fills solution->x and objective when ipopt hands back a point and adds its
  // iterations to solution->iterations
  QpStatus Run(const QuadraticProgram& qp, bool warm, double tolerance, QpSolution* solution);

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<QpNlp> nlp;
  StartPoint start;

  // the last solve that ipopt ended kSolved, for the warm start
  bool warm_ready = false;
  Eigen::Index previous_variables = -1, previous_equalities = -1, previous_inequalities = -1;
};

QpStatus IpoptQpSolver::Impl::Run(const QuadraticProgram& qp, bool warm, double tolerance,
                                  QpSolution* solution) {
  const Eigen::Index n = qp.g.size();
  if (warm) {
    // the previous primal-dual point is in start already
    start.multipliers = true;
  } else {
    start.x = Eigen::VectorXd::Zero(n).cwiseMax(qp.lower).cwiseMin(qp.upper);
    start.multipliers = false;
  }
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  try {
    app->Options()->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    nlp->Set(&qp, &start);
    status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
    // without finalize_solution the statistics may still be the previous run's
    if (!nlp->finalized()) return QpStatus::kFailed;
    Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app->Statistics();
    if (Ipopt::IsValid(statistics)) solution->iterations += statistics->IterationCount();
  } catch (...) {
    // ipopt catches its own exceptions and returns a status; this is for anything else
    return QpStatus::kFailed;
  }

  solution->x = nlp->x();
  solution->objective = qp.Objective(solution->x);
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level: {
      const bool finite = solution->x.allFinite() && std::isfinite(solution->objective);
      if (!finite || !(qp.Violation(solution->x) <= tolerance)) return QpStatus::kFailed;
      // the primal-dual point of this solve starts the next one
      start.x = nlp->x();
      start.z_lower = nlp->z_lower();
      start.z_upper = nlp->z_upper();
      start.lambda = nlp->lambda();
      return QpStatus::kSolved;
    }
    case Ipopt::Infeasible_Problem_Detected:
      return QpStatus::kInfeasible;
    default:
      return QpStatus::kFailed;
  }
}

IpoptQpSolver::IpoptQpSolver(IpoptQpOptions options) : options_(options), impl_(new Impl) {
  // no console journal at all: nothing of ipopt's reaches stdout
  impl_->app = new Ipopt::IpoptApplication(/*create_console_out=*/false);
  impl_->nlp = new QpNlp;
  Ipopt::SmartPtr<Ipopt::OptionsList> list = impl_->app->Options();
  bool ok = true;
  ok &= list->SetIntegerValue("print_level", 0);
  ok &= list->SetStringValue("sb", "yes");
  ok &= list->SetStringValue("option_file_name", "");  // never read an ipopt.opt
  ok &= list->SetStringValue("hessian_constant", "yes");
  ok &= list->SetStringValue("jac_c_constant", "yes");
  ok &= list->SetStringValue("jac_d_constant", "yes");
  ok &= list->SetStringValue("mu_strategy", "adaptive");
  ok &= list->SetNumericValue("tol", options_.tolerance);
  ok &= list->SetNumericValue("constr_viol_tol", options_.feasibility_tolerance);
  ok &= list->SetNumericValue("acceptable_constr_viol_tol", 10 * options_.feasibility_tolerance);
  ok &= list->SetIntegerValue("max_iter", options_.max_iterations);
  // ipopt's default relaxes every bound by 1e-8·max(1, |bound|), which lets an inequality with
  // a right-hand side of 1e3 end 1e-5 short; without it constr_viol_tol is absolute and exact
  ok &= list->SetNumericValue("bound_relax_factor", 0.0);
  // used only when warm_start_init_point is yes (a warm solve): keep the previous point close
  // to where it was instead of pushing it 1e-3 into the interior
  for (const char* push :
       {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
        "warm_start_slack_bound_frac", "warm_start_mult_bound_push"}) {
    ok &= list->SetNumericValue(push, 1e-8);
  }
  if (!ok) throw Error("ipopt: an option was refused");
  if (impl_->app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw Error("ipopt: initialisation failed");
  }
}

IpoptQpSolver::~IpoptQpSolver() = default;

// warm start with the multipliers as well as x: measured on 94-variable problems of the torque
// optimisation's shape, consecutive slowly changing problems take a median of 3-4 iterations
// instead of 11-14 with x alone (13-18 cold), but unrelated consecutive problems take ~25-30
// instead of ~15-20 and the worst case after a jump grew from ~22 to ~65. every warm run
// converged; a warm run that does not end kSolved is run again cold, so the warm start costs
// time, never an answer.
QpSolution IpoptQpSolver::Solve(const QuadraticProgram& qp) {
  ValidateQuadraticProgram(qp);
  Impl& impl = *impl_;
  const Eigen::Index n = qp.g.size();
  QpSolution solution;
  const bool warm = options_.warm_start && impl.warm_ready && impl.previous_variables == n &&
                    impl.previous_equalities == qp.A_eq.rows() &&
                    impl.previous_inequalities == qp.A_in.rows();
  impl.warm_ready = false;
  impl.previous_variables = n;
  impl.previous_equalities = qp.A_eq.rows();
  impl.previous_inequalities = qp.A_in.rows();

  // an empty bound interval is infeasible before ipopt is asked (it would refuse it)
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (qp.lower[i] > qp.upper[i] || qp.lower[i] == kInf || qp.upper[i] == -kInf) {
      solution.status = QpStatus::kInfeasible;
      return solution;
    }
  }
  const double tolerance =
      10 * options_.feasibility_tolerance + 1e-12 * (1 + qp.RightHandSideScale());

  // nothing for ipopt to vary (it would stop on too few degrees of freedom): x is the bounds
  if ((qp.lower.array() == qp.upper.array()).all()) {
    solution.x = qp.lower;
    solution.objective = qp.Objective(solution.x);
    solution.status =
        qp.Violation(solution.x) <= tolerance ? QpStatus::kSolved : QpStatus::kInfeasible;
    return solution;
  }

  solution.status = impl.Run(qp, warm, tolerance, &solution);
  if (warm && solution.status != QpStatus::kSolved) {
    solution.status = impl.Run(qp, /*warm=*/false, tolerance, &solution);
  }
  impl.warm_ready = solution.status == QpStatus::kSolved;
  return solution;
}

}  // namespace hbal
