#pragma once

#include "discretization.h"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <vector>

/// @file
/// The LQR of eq. (16)-(28): minimise J = 1/2 sum_k E'QE + u^ R u^ (eq. 17) on the sampled
/// model. Finite horizon: the Riccati recursion of eq. (26) with F(N) = 0 gives time-varying
/// gains K(k). Steady state: the stabilizing solution P of the discrete algebraic Riccati
/// equation (DARE)
///   P = Q + G'PG - G'PH (R + H'PH)^-1 H'PG,
/// and K = (R + H'PH)^-1 H'PG, which equals the paper's R^-1 H' G^-T (F - Q).
/// The law is u = u_ff - K X with u_ff = u_ss + K X_f (docs/method.md section 3), the paper's
/// u = u_f + K (X_f - X).

namespace armtune {

/// A DARE solution whose relative residual (DareSolution::residual) is above this is not
/// returned: solveDare reports the equation as too ill-conditioned instead.
inline constexpr double kDareResidualBound = 1e-12;

/// A solution of the DARE P = Q + A'PA - A'PB (R + B'PB)^-1 B'PA.
struct DareSolution {
    Eigen::Matrix2d P = Eigen::Matrix2d::Zero(); ///< the stabilizing solution, symmetric PSD.
    /// ||residual||_F / (||Q||_F + ||A'PA||_F + ||A'PB(R+B'PB)^-1 B'PA||_F + ||P||_F).
    double residual = 0.0;
    int iterations = 0; ///< doubling (or, in the fallback, Newton) steps taken.
};

/// I - Ac' (x) Ac': the 4 x 4 matrix of the Stein equation P - Ac' P Ac = W acting on the
/// column-major vec(P) (used to solve it, and its inverse's norm as the DARE's condition).
Eigen::Matrix4d steinOperator(const Eigen::Matrix2d& Ac);

/// Relative residual of P in the DARE, as defined in DareSolution::residual.
double dareResidual(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, const Eigen::Matrix2d& Q,
                    double R, const Eigen::Matrix2d& P);

/// Solves the DARE by the structured doubling algorithm (Chu, Fan, Lin, Wang 2004; Lin & Xu
/// 2006), which converges quadratically to the stabilizing solution when (A, Q) is
/// detectable. When it does not reach a stabilizing solution (Q = 0 on an unstable arm, say),
/// Newton (Hewer) iteration from the deadbeat gain finds the maximal solution instead. Up to
/// 8 Newton refinement steps follow, each kept while it lowers the residual in Joseph form
/// ||Q + Ac'PAc + RK'K - P|| (Ac = A - BK) and its gain stabilizes (docs/method.md 6.5).
/// Budgets: 100 doubling steps, 200 Newton steps, 8 polishing steps (README, "Solver
/// budgets"); none loops beyond them.
/// Preconditions: Q symmetric PSD, R > 0 (std::invalid_argument otherwise).
/// Throws std::runtime_error when (A, B) is not stabilizable or no stabilizing solution exists
/// (closed-loop spectral radius not below 1, or the doubling does not converge), and when the
/// best solution's residual is above kDareResidualBound; each message says what every
/// iteration reached ("the doubling algorithm did not converge in 100 iterations (last
/// relative change 3e-06), Newton's iteration ... converged in 9 iterations") and the residual.
DareSolution solveDare(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, const Eigen::Matrix2d& Q,
                       double R);

/// The largest state the n-state DARE below takes: the arm's 2 states, up to 4 delayed
/// torques (a delay of up to 3 T, fractional) and an integrator (docs/method.md section 8.4).
inline constexpr int kMaxDareStates = 8;

/// A solution of the n-state DARE, with its gain.
struct DareSolutionN {
    Eigen::MatrixXd P;     ///< the stabilizing solution, n x n, symmetric PSD.
    Eigen::RowVectorXd K;  ///< (R + B'PB)^-1 B'PA, 1 x n: u = -K x.
    double residual = 0.0; ///< as DareSolution::residual.
    int iterations = 0;    ///< as DareSolution::iterations.
};

/// The DARE for n states, 1 <= n <= kMaxDareStates: A n x n, B n x 1, Q n x n symmetric PSD,
/// R > 0. The same algorithm, checks, exceptions and messages as the 2 x 2 solveDare() (one
/// template serves both), with Eigen's general eigen solver for the spectral radius. Throws
/// std::invalid_argument also when the sizes do not match (naming A, B or Q and the size).
/// With arguments of mixed fixed and dynamic types the call is ambiguous: pass MatrixXd,
/// VectorXd and MatrixXd.
DareSolutionN solveDare(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                        const Eigen::MatrixXd& Q, double R);

/// Relative residual of P in the n-state DARE, as DareSolution::residual.
double dareResidual(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::MatrixXd& Q,
                    double R, const Eigen::MatrixXd& P);

/// The gain K = (R + B'PB)^-1 B'PA (1 x n) of a solution P of the n-state DARE.
Eigen::RowVectorXd dareGain(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, double R,
                            const Eigen::MatrixXd& P);

/// Steady-state LQR design.
struct LqrDesign {
    Eigen::RowVector2d K = Eigen::RowVector2d::Zero(); ///< (K1, K2) in N m/rad, N m s/rad.
    Eigen::Matrix2d P = Eigen::Matrix2d::Zero();       ///< DARE solution.
    double feedForward = 0.0;   ///< u_ff = u_ss + K1 theta_r in N m, the law's constant.
    double holdingTorque = 0.0; ///< u_ss (the paper's u_f) in N m.
    std::array<std::complex<double>, 2> poles{}; ///< eigenvalues of G - H K, inside |z| < 1.
    double residual = 0.0;                       ///< relative DARE residual.
    int iterations = 0;
};

/// Designs the steady-state LQR for Q = diag(q1, q2) (q1, q2 >= 0), R = r > 0, setpoint
/// theta_r (rad) and holding torque uss (N m). Throws as solveDare.
LqrDesign designLqr(const DiscreteModel& discrete, double q1, double q2, double r, double setpoint,
                    double uss);

/// Finite-horizon LQR: F(N) = 0 and, for k = N-1 ... 0,
///   K(k) = (R + H'F(k+1)H)^-1 H'F(k+1)G,
///   F(k) = Q + K(k)'R K(k) + (G - H K(k))' F(k+1) (G - H K(k))  (= eq. 26, in Joseph form).
struct FiniteHorizonLqr {
    std::vector<Eigen::RowVector2d> gains; ///< K(k), k = 0 ... N-1; K(N-1) = 0 since F(N) = 0.
    std::vector<double> feedForward;       ///< u_ff(k) = u_ss + K1(k) theta_r, N m.
    Eigen::Matrix2d F0 = Eigen::Matrix2d::Zero(); ///< F(0).
    double holdingTorque = 0.0;                   ///< u_ss in N m.
    int horizon() const { return static_cast<int>(gains.size()); }
};

/// Runs the recursion above for horizon N >= 1 (std::invalid_argument otherwise, and for
/// negative weights or r <= 0). Beyond k = N the law applies u_ss alone.
FiniteHorizonLqr designFiniteHorizonLqr(const DiscreteModel& discrete, double q1, double q2,
                                        double r, int horizon, double setpoint, double uss);

} // namespace armtune
