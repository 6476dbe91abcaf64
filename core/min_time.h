#pragma once

#include "arm_model.h"
#include "discretization.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

/// @file
/// Minimum-time control under the torque limit |u| <= u_max (docs/method.md section 10): the
/// least number of samples N in which the sampled linear model goes from x0 to the setpoint at
/// rest, an LP feasibility problem for each N (COIN-OR Clp) with an exponential search and a
/// bisection on N; among the sequences of that N the one of least sum |u(k) - u_ss|; then its
/// refinement on the nonlinear arm of eq. (1).

namespace armtune {

/// The largest horizon the search tries, in samples. 1000 samples is 100 s at the paper's
/// T = 0.1 s, far beyond any move whose limit is not within a hair of the holding torque; it
/// keeps one LP at 2000 columns (about a millisecond) and the whole search under ~15 LPs, so an
/// unreachable setpoint is reported in milliseconds. Above horizontal the sensitivity of the
/// final state to the first torques grows as e^{sqrt(-C1) N T}: the LP's rows are scaled in
/// the modal coordinates (docs/method.md section 10), and past ~1e12 that growth is the limit.
inline constexpr int kMinTimeMaxSamples = 1000;

/// The end-point accuracy a linear sequence is accepted with after polishing, in rad and rad/s
/// (each component of x(N) - (theta_r, 0) on the sampled linear model).
inline constexpr double kMinTimeEndTolerance = 1e-10;

/// The budget of one LP (README, "Solver budgets"): 100 + 20 N dual simplex iterations for N
/// torques, and kMinTimeLpSeconds of its own wall-clock time (an LP of N = 1000 takes a few
/// milliseconds; the time is a guard, never reached in the tests). An LP stopped there counts
/// as infeasible.
inline constexpr int minTimeLpIterations(int torques) { return 100 + 20 * torques; }
inline constexpr double kMinTimeLpSeconds = 2.0;

/// The budget of the nonlinear refinement: linearize-and-solve iterations (each at most one LP,
/// 2 N + 1 sample sensitivities and 7 simulations of N samples).
inline constexpr int kMinTimeNonlinearIterations = 40;

/// The nonlinear refinement's targets (docs/method.md section 10): rad and rad/s.
inline constexpr double kMinTimeNonlinearAngleTolerance = 1e-6;
inline constexpr double kMinTimeNonlinearVelocityTolerance = 1e-5;

/// Everything the minimum-time problem is posed on: the sampled linear model.
struct MinTimeProblem {
    LinearModel model;      ///< theta0, u0, C1, C2, D (core/arm_model.h)
    DiscreteModel discrete; ///< X(k+1) = G X(k) + H v(k) in deviations from (theta0, 0), v = u - u0
    double setpoint = 0.0;  ///< theta_r, rad
    double holdingTorque =
        0.0;           ///< u_ss, N m: the torque that holds theta_r (Design::holdingTorque)
    double umax = 1.0; ///< the torque limit, N m, > 0
};

/// A torque sequence that takes x0 = (theta, omega) to (theta_r, 0) in `samples` samples on the
/// linear model.
struct MinTimeSequence {
    int samples = 0;            ///< N; 0 when x0 is the setpoint at rest
    double time = 0.0;          ///< N T, s
    std::vector<double> torque; ///< u(0) ... u(N-1), absolute torques in N m, |u| <= umax
    Eigen::Vector2d final = Eigen::Vector2d::Zero(); ///< x(N) = (theta, omega) on the linear model
    /// Empty, or that some LP of the search stopped at its budget (minTimeBudgetWords()), so N
    /// may be more than the least.
    std::string note;
};

/// "3 LPs stopped at their budget (100 + 20 N simplex iterations or 2 s each) and counted as
/// infeasible", for the messages.
std::string minTimeBudgetWords(int stops);

/// The end state (theta, omega) of the sampled linear model after `torque` (absolute, N m) from
/// x0 = (theta, omega): the recurrence X(k+1) = G X(k) + H (u(k) - u0).
Eigen::Vector2d linearEndState(const MinTimeProblem& problem, const Eigen::Vector2d& x0,
                               const std::vector<double>& torque);

/// The least N <= maxSamples for which a sequence with |u(k)| <= umax takes x0 to (theta_r, 0)
/// on the linear model (to kMinTimeEndTolerance), found by one LP per N (N = 1, 2, 4, ... until
/// feasible, then bisection: feasibility is monotone in N because the setpoint can be held by
/// u_ss); among that N's sequences the one of least sum |u(k) - u_ss| (an LP; docs/method.md
/// section 10). Throws std::invalid_argument for umax not positive and finite, maxSamples
/// outside [1, 100000] or a non-finite x0, and std::runtime_error naming --umax and the holding
/// torque when |u_ss| > umax (the setpoint cannot be held), or naming the bound when no
/// N <= maxSamples reaches it. Every LP has an iteration and a time budget: it never hangs;
/// the LPs stopped there are named in the exception's message or in MinTimeSequence::note. A caller
/// that knows every N < atLeast infeasible (a shrinking horizon that broke) passes it: the search
/// then tries atLeast, atLeast + 1, atLeast + 3, ... first.
MinTimeSequence solveMinTime(const MinTimeProblem& problem, const Eigen::Vector2d& x0,
                             int maxSamples = kMinTimeMaxSamples, int atLeast = 1);

/// The fixed-horizon problem for a shrinking-horizon feedback: re-solves an LP of N samples
/// from the measured state at every call, reusing one ClpSimplex (a solver object per thread of
/// the caller: not shareable between threads).
class MinTimeSolver {
public:
    MinTimeSolver();
    ~MinTimeSolver();
    MinTimeSolver(const MinTimeSolver&) = delete;
    MinTimeSolver& operator=(const MinTimeSolver&) = delete;

    /// True and the torques (absolute, N m) of least sum |u - u_ss| that take x0 to the setpoint
    /// at rest in exactly N samples (N >= 1) with |u| <= umax, polished to kMinTimeEndTolerance;
    /// false (torque untouched) when there is none.
    bool solve(const MinTimeProblem& problem, const Eigen::Vector2d& x0, int N,
               std::vector<double>& torque);

    /// The same for a general 2-row problem: columns a_k (2 x N), right-hand side b, the bounds
    /// |u_k| <= umax, the objective sum |u_k - center|; no polish beyond the LP's solution and
    /// the exact solve for its free torques. Used by the nonlinear refinement.
    bool solveColumns(const Eigen::Matrix2Xd& columns, const Eigen::Vector2d& rhs, double umax,
                      double center, std::vector<double>& torque);

    /// How many of this solver's LPs stopped at their budget (Clp's status 3: the iteration
    /// cap minTimeLpIterations() or kMinTimeLpSeconds) since it was made.
    int budgetStops() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// One fixed-horizon solve with a solver of this thread (MinTimeSolver::solve).
bool solveFixedHorizon(const MinTimeProblem& problem, const Eigen::Vector2d& x0, int N,
                       std::vector<double>& torque);

/// The sequence refined on the nonlinear arm.
struct MinTimeNonlinear {
    int samples = 0;                                      ///< N on the nonlinear arm
    double time = 0.0;                                    ///< N T, s
    std::vector<double> torque;                           ///< N m, |u| <= umax
    Eigen::Vector2d finalError = Eigen::Vector2d::Zero(); ///< x(N) - (theta_r, 0), rad and rad/s
    int iterations = 0;                                   ///< linearize-and-solve iterations
    bool converged = false; ///< the final error is within 1e-6 rad and 1e-5 rad/s
    std::string message;    ///< why it did not converge (then the torques are the linear ones)
};

/// Refines `linear` on the nonlinear arm `arm` (eq. 1, integrated by RK4 with `substeps` steps a
/// sample, as the simulation does): linearizes the end state about the current trajectory (its
/// sensitivities to each torque), solves the LP of MinTimeSolver::solveColumns for the next
/// sequence (a step halved while it does not reduce the error), and adds a sample (holding
/// u_ss) when that LP is infeasible; until the end error meets 1e-6 rad and 1e-5 rad/s. On
/// failure (kMinTimeNonlinearIterations used, samples beyond kMinTimeMaxSamples, an end state
/// that is not finite) converged is false, the message says why and the error reached, and the
/// sequence is the linear one with its error on the nonlinear arm. Throws
/// std::invalid_argument for substeps < 1 or an arm linearize() refuses.
MinTimeNonlinear refineMinTimeNonlinear(const MinTimeProblem& problem, const ArmParameters& arm,
                                        int substeps, const Eigen::Vector2d& x0,
                                        const MinTimeSequence& linear);

/// The end state (theta, omega) of the nonlinear arm after `torque` from x0: `substeps` RK4
/// steps of T / substeps a sample (rk4Step, the simulation's formulas).
Eigen::Vector2d nonlinearEndState(const ArmParameters& arm, double period, int substeps,
                                  const Eigen::Vector2d& x0, const std::vector<double>& torque);

} // namespace armtune
