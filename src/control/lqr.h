// continuous-time lqr of the reduced model (paper eq. 33): the stabilising solution of the care.
#ifndef HBAL_CONTROL_LQR_H_
#define HBAL_CONTROL_LQR_H_

#include <Eigen/Core>

namespace hbal {

struct LinearQuadraticRegulatorResult {
  Eigen::MatrixXd K;  // u = −K x, K = R⁻¹ Bᵀ S, m x n
  Eigen::MatrixXd S;  // the stabilising solution of the care, n x n
};

// solves AᵀS + SA − SBR⁻¹BᵀS + Q = 0 by the matrix-sign-function iteration on the hamiltonian
// (Byers 1987) with determinant scaling, as drake does, then refines S by newton-kleinman steps
// (n ≤ 20). R must be symmetric positive definite, Q symmetric psd. throws Error if (A, B) is
// not stabilisable, the iteration does not converge or the relative residual exceeds 1e-9.
LinearQuadraticRegulatorResult LinearQuadraticRegulator(const Eigen::MatrixXd& A,
                                                        const Eigen::MatrixXd& B,
                                                        const Eigen::MatrixXd& Q,
                                                        const Eigen::MatrixXd& R);

// relative residual |AᵀS + SA − SBR⁻¹BᵀS + Q| / (|Q| + |AᵀS| + |SA| + |SBR⁻¹BᵀS|), frobenius
double CareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& R, const Eigen::MatrixXd& S);

}  // namespace hbal

#endif  // HBAL_CONTROL_LQR_H_
