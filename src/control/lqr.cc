#include "control/lqr.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "model/util/error.h"

namespace hbal {
namespace {

using Eigen::MatrixXd;

constexpr int kMaxSignIterations = 100;
constexpr double kSignTolerance = 1e-12;      // relative change of the sign iterate, 1-norm
constexpr double kResidualTolerance = 1e-9;   // CareResidual of the returned S
constexpr double kSymmetryTolerance = 1e-10;  // |X − Xᵀ| / |X| for Q and R
constexpr double kRankTolerance = 1e-10;      // pbh test: σ_min / (|A| + |B|)
constexpr int kMaxRefinementSize = 20;        // newton-kleinman's kronecker solve is n² x n²

std::string Size(const MatrixXd& x) {
  return std::to_string(x.rows()) + " x " + std::to_string(x.cols());
}

double OneNorm(const MatrixXd& x) { return x.cwiseAbs().colwise().sum().maxCoeff(); }

void CheckSymmetric(const MatrixXd& x, const char* name) {
  if ((x - x.transpose()).norm() > kSymmetryTolerance * x.norm()) {
    throw Error(std::string("lqr: ") + name + " is not symmetric");
  }
}

void CheckInputs(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n == 0 || A.cols() != n) throw Error("lqr: A must be square and non-empty, not " + Size(A));
  if (m == 0 || B.rows() != n) {
    throw Error("lqr: B must have " + std::to_string(n) + " rows and some columns, not " +
                Size(B));
  }
  if (Q.rows() != n || Q.cols() != n) {
    throw Error("lqr: Q must be " + Size(A) + ", not " + Size(Q));
  }
  if (R.rows() != m || R.cols() != m) {
    throw Error("lqr: R must be " + std::to_string(m) + " x " + std::to_string(m) + ", not " +
                Size(R));
  }
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) {
    throw Error("lqr: A, B, Q or R is not finite");
  }
  CheckSymmetric(Q, "Q");
  CheckSymmetric(R, "R");
  Eigen::SelfAdjointEigenSolver<MatrixXd> q_eigen(0.5 * (Q + Q.transpose()),
                                                  Eigen::EigenvaluesOnly);
  const Eigen::VectorXd q_values = q_eigen.eigenvalues();
  if (q_values[0] < -kSymmetryTolerance * q_values.cwiseAbs().maxCoeff()) {
    throw Error("lqr: Q is not positive semidefinite");
  }
  Eigen::LLT<MatrixXd> r_llt(0.5 * (R + R.transpose()));
  if (r_llt.info() != Eigen::Success) throw Error("lqr: R is not positive definite");
}

// pbh test: every mode with Re λ ≥ 0 must be controllable, rank [A − λI, B] = n
void CheckStabilisable(const MatrixXd& A, const MatrixXd& B) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::EigenSolver<MatrixXd> eigen(A, false);
  if (eigen.info() != Eigen::Success) throw Error("lqr: eigenvalues of A failed");
  const double tolerance = kRankTolerance * (A.norm() + B.norm());
  for (const std::complex<double>& lambda : eigen.eigenvalues()) {
    if (lambda.real() < 0) continue;
    Eigen::MatrixXcd pbh(n, n + m);
    pbh << A.cast<std::complex<double>>() - lambda * Eigen::MatrixXcd::Identity(n, n),
        B.cast<std::complex<double>>();
    Eigen::JacobiSVD<Eigen::MatrixXcd> svd(pbh);
    if (svd.singularValues()[n - 1] <= tolerance) {
      char text[160];
      std::snprintf(text, sizeof(text),
                    "lqr: (A, B) is not stabilisable: the mode at %.6g%+.6gi is uncontrollable",
                    lambda.real(), lambda.imag());
      throw Error(text);
    }
  }
}

// sign(H) by z ← (z/c + c z⁻¹)/2, c = |det z|^(1/dim) (byers 1987)
MatrixXd MatrixSign(const MatrixXd& H) {
  const double dim = static_cast<double>(H.rows());
  MatrixXd Z = H;
  for (int iteration = 0; iteration < kMaxSignIterations; ++iteration) {
    Eigen::PartialPivLU<MatrixXd> lu(Z);
    // log|det| from the lu factors: det itself under- or overflows
    const Eigen::VectorXd pivots = lu.matrixLU().diagonal().cwiseAbs();
    if (pivots.minCoeff() == 0) break;
    const double c = std::exp(pivots.array().log().sum() / dim);
    MatrixXd next = 0.5 * (Z / c + c * lu.inverse());
    if (!next.allFinite()) break;
    const double change = OneNorm(next - Z);
    const double size = OneNorm(Z);
    Z = std::move(next);
    if (change <= kSignTolerance * size) return Z;
  }
  throw Error("lqr: the sign iteration did not converge (eigenvalues of the hamiltonian lie on "
              "or near the imaginary axis; is (A, B) stabilisable and (Q, A) detectable?)");
}

// one newton-kleinman step: X solves (A − BK)ᵀX + X(A − BK) = −(Q + KᵀRK), K = R⁻¹BᵀS
MatrixXd NewtonKleinmanStep(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                            const MatrixXd& R, const MatrixXd& S) {
  const Eigen::Index n = A.rows();
  const MatrixXd K = R.llt().solve(B.transpose() * S);
  const MatrixXd closed = A - B * K;
  const MatrixXd right = -(Q + K.transpose() * R * K);
  // column-major vec: vec(AᵀX + XA) = (I ⊗ Aᵀ + Aᵀ ⊗ I) vec X
  MatrixXd lyapunov = MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j) {
    lyapunov.block(j * n, j * n, n, n) += closed.transpose();
    for (Eigen::Index l = 0; l < n; ++l) {
      lyapunov.block(j * n, l * n, n, n).diagonal().array() += closed(l, j);
    }
  }
  Eigen::VectorXd x = lyapunov.partialPivLu().solve(right.reshaped());
  MatrixXd X = x.reshaped(n, n);
  return 0.5 * (X + X.transpose());
}

}  // namespace

double CareResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                    const MatrixXd& S) {
  const MatrixXd AtS = A.transpose() * S;
  const MatrixXd SA = S * A;
  const MatrixXd SGS = S * B * R.llt().solve(B.transpose() * S);
  const double scale = Q.norm() + AtS.norm() + SA.norm() + SGS.norm();
  const double residual = (AtS + SA - SGS + Q).norm();
  return scale > 0 ? residual / scale : residual;
}

LinearQuadraticRegulatorResult LinearQuadraticRegulator(const MatrixXd& A, const MatrixXd& B,
                                                        const MatrixXd& Q_in,
                                                        const MatrixXd& R_in) {
  CheckInputs(A, B, Q_in, R_in);
  CheckStabilisable(A, B);
  const MatrixXd Q = 0.5 * (Q_in + Q_in.transpose());
  const MatrixXd R = 0.5 * (R_in + R_in.transpose());
  const Eigen::Index n = A.rows();
  const Eigen::LLT<MatrixXd> r_llt(R);

  // the stable invariant subspace of H is range [I; S], the kernel of sign(H) + I
  MatrixXd H(2 * n, 2 * n);
  H << A, -B * r_llt.solve(B.transpose()), -Q, -A.transpose();
  const MatrixXd W = MatrixSign(H);
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << W.topRightCorner(n, n), W.bottomRightCorner(n, n) + I;
  rhs << W.topLeftCorner(n, n) + I, W.bottomLeftCorner(n, n);
  MatrixXd S = lhs.colPivHouseholderQr().solve(-rhs);
  S = (0.5 * (S + S.transpose())).eval();
  if (!S.allFinite()) throw Error("lqr: the riccati solution is not finite");

  // newton-kleinman refinement, kept only while it lowers the residual
  double residual = CareResidual(A, B, Q, R, S);
  for (int step = 0; step < 2 && n <= kMaxRefinementSize; ++step) {
    MatrixXd refined = NewtonKleinmanStep(A, B, Q, R, S);
    const double refined_residual = refined.allFinite() ? CareResidual(A, B, Q, R, refined) : 1;
    if (!(refined_residual < residual)) break;
    S = std::move(refined);
    residual = refined_residual;
  }

  LinearQuadraticRegulatorResult result;
  result.S = S;
  result.K = r_llt.solve(B.transpose() * S);
  Eigen::EigenSolver<MatrixXd> closed(A - B * result.K, false);
  if (closed.info() != Eigen::Success || closed.eigenvalues().real().maxCoeff() >= 0) {
    throw Error("lqr: A − BK is not stable (is (A, B) stabilisable and (Q, A) detectable?)");
  }
  if (!(residual <= kResidualTolerance)) {
    char text[96];
    std::snprintf(text, sizeof(text), "lqr: the riccati residual %.3g exceeds %.0e", residual,
                  kResidualTolerance);
    throw Error(text);
  }
  return result;
}

}  // namespace hbal
