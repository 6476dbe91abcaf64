#include "min_time.h"

#include "number_format.h"
#include "stick_slip.h"

#include <ClpSimplex.hpp>
#include <Eigen/Dense>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace armtune {

namespace {

/// How far a torque may sit beyond a bound (relative to umax) and still be snapped onto it.
constexpr double kBoundSlack = 1e-9;

/// The rows of the end-point equation made well scaled (docs/method.md section 10): when G has
/// an eigenvalue beyond 1 (the arm above horizontal), the modal coordinates z = V^-1 X with
/// the unstable row divided by lambda^(N-1), so that neither row is dominated by the growth of
/// the first torques' effect; otherwise the state itself.
struct RowFrame {
    bool modal = false;
    Eigen::Matrix2d Vinv = Eigen::Matrix2d::Identity();
    Eigen::Vector2d lambda = Eigen::Vector2d::Ones();
};

RowFrame rowFrame(const Eigen::Matrix2d& G) {
    RowFrame f;
    const double tr = G.trace(), det = G.determinant();
    const double disc = 0.25 * tr * tr - det;
    if (!(disc > 0.0)) {
        return f; // complex or repeated eigenvalues: |lambda| <= 1 (det G = e^{-DT} <= 1)
    }
    const double root = std::sqrt(disc);
    const double l1 = 0.5 * tr + (tr >= 0.0 ? root : -root); // the larger in modulus
    const double l2 = det / l1;
    if (!(std::abs(l1) > 1.0 + 1e-12) || std::abs(l1 - l2) < 1e-9 * std::abs(l1)) {
        return f;
    }
    Eigen::Matrix2d V;
    for (int i = 0; i < 2; ++i) {
        const double l = i == 0 ? l1 : l2;
        // (G - l I) v = 0: v = (g01, l - g00) or (l - g11, g10), the better conditioned.
        Eigen::Vector2d a(G(0, 1), l - G(0, 0)), b(l - G(1, 1), G(1, 0));
        const Eigen::Vector2d v = a.norm() >= b.norm() ? a : b;
        V.col(i) = v.normalized();
    }
    if (std::abs(V.determinant()) < 1e-8) {
        return f;
    }
    f.modal = true;
    f.Vinv = V.inverse();
    f.lambda << l1, l2;
    return f;
}

/// The end-point equation sum_k a_k u_k = b of N samples in the frame: a_k the row-scaled
/// G^(N-1-k) H, b the row-scaled (X_r - G^N X0) + u0 sum_k a_k (absolute torques).
struct EndPointRows {
    Eigen::Matrix2Xd columns;
    Eigen::Vector2d rhs;
    Eigen::Matrix2d weight; ///< maps an end-state error (X_r - X(N)) to the rows' residual
};

EndPointRows endPointRows(const MinTimeProblem& p, const Eigen::Vector2d& x0, int N) {
    const Eigen::Matrix2d& G = p.discrete.G;
    const Eigen::Vector2d& H = p.discrete.H;
    const Eigen::Vector2d X0(x0(0) - p.model.theta0, x0(1));
    const Eigen::Vector2d Xr(p.setpoint - p.model.theta0, 0.0);
    const RowFrame f = rowFrame(G);
    EndPointRows r;
    r.columns.resize(2, N);
    if (!f.modal) {
        Eigen::Vector2d m = H; // G^(N-1-k) H, from k = N-1 down
        Eigen::Vector2d g0 = X0;
        for (int k = N - 1; k >= 0; --k) {
            r.columns.col(k) = m;
            m = G * m;
            g0 = G * g0;
        }
        r.rhs = Xr - g0;
        r.weight.setIdentity();
    } else {
        const Eigen::Vector2d h = f.Vinv * H, z0 = f.Vinv * X0, zr = f.Vinv * Xr;
        for (int i = 0; i < 2; ++i) {
            const double l = f.lambda(i);
            if (std::abs(l) > 1.0) {
                // divided by l^(N-1): a_k = l^-k h, b = zr l^(1-N) - l z0
                double pw = 1.0; // l^-k
                for (int k = 0; k < N; ++k) {
                    r.columns(i, k) = pw * h(i);
                    pw /= l;
                }
                r.rhs(i) = zr(i) * std::pow(l, 1 - N) - l * z0(i);
                r.weight.row(i) = f.Vinv.row(i) * std::pow(l, 1 - N);
            } else {
                double pw = 1.0; // l^(N-1-k), from k = N-1 down
                for (int k = N - 1; k >= 0; --k) {
                    r.columns(i, k) = pw * h(i);
                    pw *= l;
                }
                r.rhs(i) = zr(i) - pw * z0(i); // pw = l^N
                r.weight.row(i) = f.Vinv.row(i);
            }
        }
    }
    r.rhs += p.model.u0 * r.columns.rowwise().sum();
    return r;
}

/// The least-norm x of A x = r for a 2-row A with unit rows: A^T (A A^T)^-1 r, or for nearly
/// parallel rows the least-squares fit of their mean (a 2 x 2 Gram matrix: no N x N work).
Eigen::VectorXd leastNormSolve(const Eigen::Matrix2Xd& A, const Eigen::Vector2d& r) {
    const Eigen::Matrix2d gram = A * A.transpose();
    if (gram.determinant() > 1e-14 * gram.trace() * gram.trace()) {
        return A.transpose() * gram.inverse() * r;
    }
    const Eigen::RowVectorXd row = A.colwise().sum();
    const double n2 = row.squaredNorm();
    return n2 > 0.0 ? Eigen::VectorXd(row.transpose() * ((r(0) + r(1)) / n2))
                    : Eigen::VectorXd::Zero(A.cols());
}

/// Corrects `torque` by the end-point `residual` (rhs - columns * torque), moving only the
/// torques not at +-umax: the least-norm change over them; a torque that would leave the band
/// is put on its bound and the rest solved again. The callers check the residual after.
void polish(const Eigen::Matrix2Xd& columns, const Eigen::Vector2d& residual, double umax,
            std::vector<double>& torque) {
    const int n = static_cast<int>(torque.size());
    Eigen::Vector2d r = residual;
    std::vector<char> fixed(n, 0);
    for (int k = 0; k < n; ++k) {
        fixed[k] = std::abs(torque[k]) >= umax * (1.0 - kBoundSlack);
        if (fixed[k]) {
            const double moved = std::copysign(umax, torque[k]) - torque[k];
            r -= columns.col(k) * moved;
            torque[k] = std::copysign(umax, torque[k]);
        }
    }
    for (int pass = 0; pass < n + 1; ++pass) {
        std::vector<int> free;
        for (int k = 0; k < n; ++k) {
            if (!fixed[k]) {
                free.push_back(k);
            }
        }
        if (free.empty()) {
            break;
        }
        Eigen::Matrix2Xd A(2, free.size());
        for (std::size_t j = 0; j < free.size(); ++j) {
            A.col(j) = columns.col(free[j]);
        }
        // Each row to unit size: the least-norm change is the same, the solve better posed.
        Eigen::Vector2d scale = A.rowwise().norm();
        for (int i = 0; i < 2; ++i) {
            scale(i) = scale(i) > 0.0 ? 1.0 / scale(i) : 1.0;
        }
        const Eigen::Matrix2Xd As = scale.asDiagonal() * A;
        const Eigen::VectorXd delta = leastNormSolve(As, scale.cwiseProduct(r));
        bool clipped = false;
        for (std::size_t j = 0; j < free.size(); ++j) {
            const int k = free[j];
            const double u = torque[k] + delta(j);
            if (std::abs(u) > umax) {
                fixed[k] = 1;
                clipped = true;
                r -= columns.col(k) * (std::copysign(umax, u) - torque[k]);
                torque[k] = std::copysign(umax, u);
            }
        }
        if (!clipped) {
            for (std::size_t j = 0; j < free.size(); ++j) {
                torque[free[j]] += delta(j);
            }
            break;
        }
    }
}

double scaledResidual(const Eigen::Matrix2Xd& columns, const Eigen::Vector2d& rhs,
                      const std::vector<double>& torque) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero(), mag = Eigen::Vector2d::Zero();
    for (int k = 0; k < columns.cols(); ++k) {
        sum += columns.col(k) * torque[k];
        mag += columns.col(k).cwiseAbs() * std::abs(torque[k]);
    }
    mag += rhs.cwiseAbs();
    const Eigen::Vector2d err = (rhs - sum).cwiseAbs();
    return std::max(err(0) / std::max(mag(0), 1e-300), err(1) / std::max(mag(1), 1e-300));
}

void requireProblem(const MinTimeProblem& p, const Eigen::Vector2d& x0) {
    if (!(std::isfinite(p.umax) && p.umax > 0.0)) {
        throw std::invalid_argument("min-time: --umax must be positive and finite (got " +
                                    formatNumber(p.umax) + " N m)");
    }
    if (!x0.allFinite() || !std::isfinite(p.setpoint) || !std::isfinite(p.holdingTorque)) {
        throw std::invalid_argument(
            "min-time: the initial state, setpoint and holding torque must be finite");
    }
}

/// The torque that holds theta_r on the linear model: u0 + (C1/C2)(theta_r - theta0).
double linearHoldingTorque(const MinTimeProblem& p) {
    return p.model.u0 + p.model.C1 / p.model.C2 * (p.setpoint - p.model.theta0);
}

bool atSetpoint(const MinTimeProblem& p, const Eigen::Vector2d& x) {
    return std::abs(x(0) - p.setpoint) <= kMinTimeEndTolerance &&
           std::abs(x(1)) <= kMinTimeEndTolerance;
}

} // namespace

struct MinTimeSolver::Impl {
    ClpSimplex lp;
    std::vector<CoinBigIndex> start;
    std::vector<int> index;
    std::vector<double> value, lower, upper, objective;
    int budgetStops = 0; ///< LPs stopped at their iteration or time budget

    Impl() {
        lp.setLogLevel(0);
        keepSmallFreesMapped();
    }

    /// Clp allocates and frees ~0.7 MB of factorization work areas in every solve; glibc then
    /// gives the heap's top back to the kernel and the next solve page-faults it in again,
    /// which made an LP of 2 rows cost ~200 us instead of ~25 us. Once per process: keep up to
    /// 4 MB of free heap mapped and serve blocks below 1 MB from the heap (glibc only).
    static void keepSmallFreesMapped() {
#if defined(__GLIBC__)
        static std::once_flag once;
        std::call_once(once, [] {
            mallopt(M_TRIM_THRESHOLD, 4 << 20);
            mallopt(M_MMAP_THRESHOLD, 1 << 20);
        });
#endif
    }
};

MinTimeSolver::MinTimeSolver() : m_impl(std::make_unique<Impl>()) {}
MinTimeSolver::~MinTimeSolver() = default;

int MinTimeSolver::budgetStops() const { return m_impl->budgetStops; }

std::string minTimeBudgetWords(int stops) {
    return std::to_string(stops) + (stops == 1 ? " LP" : " LPs") +
           " stopped at their budget (100 + 20 N simplex iterations or " +
           formatNumber(kMinTimeLpSeconds) + " s each) and counted as infeasible";
}

bool MinTimeSolver::solveColumns(const Eigen::Matrix2Xd& columns, const Eigen::Vector2d& rhs,
                                 double umax, double center, std::vector<double>& torque) {
    const int n = static_cast<int>(columns.cols());
    if (n < 1 || std::abs(center) > umax) {
        return false;
    }
    // s_k = (u_k - center) / umax = p_k - q_k, p_k in [0, 1 - c], q_k in [0, 1 + c]; minimize
    // sum (p_k + q_k) subject to the rows, each scaled to a largest coefficient of 1.
    const double c = center / umax;
    Eigen::Vector2d rowScale;
    for (int i = 0; i < 2; ++i) {
        const double m = columns.row(i).cwiseAbs().maxCoeff() * umax;
        rowScale(i) = m > 0.0 && std::isfinite(m) ? 1.0 / m : 1.0;
    }
    const Eigen::Vector2d b = rowScale.cwiseProduct(rhs - center * columns.rowwise().sum().eval());
    if (!b.allFinite() || !columns.allFinite()) {
        return false;
    }
    Impl& s = *m_impl;
    s.start.assign(1, 0);
    s.index.clear();
    s.value.clear();
    s.lower.assign(2 * n, 0.0);
    s.upper.resize(2 * n);
    s.objective.assign(2 * n, 1.0);
    for (int k = 0; k < n; ++k) {
        for (int sign = 0; sign < 2; ++sign) {
            const double sg = sign == 0 ? 1.0 : -1.0;
            for (int i = 0; i < 2; ++i) {
                s.index.push_back(i);
                s.value.push_back(sg * columns(i, k) * umax * rowScale(i));
            }
            s.start.push_back(static_cast<CoinBigIndex>(s.index.size()));
            s.upper[2 * k + sign] = sign == 0 ? 1.0 - c : 1.0 + c;
        }
    }
    const double rows[2] = {b(0), b(1)};
    s.lp.loadProblem(2 * n, 2, s.start.data(), s.index.data(), s.value.data(), s.lower.data(),
                     s.upper.data(), s.objective.data(), rows, rows);
    s.lp.setMaximumIterations(minTimeLpIterations(n));
    // Wall-clock time from here: Clp's setMaximumSeconds counts the CPU time of the whole
    // process (getrusage), so the workers busy beside it would use up this LP's budget.
    s.lp.setMaximumWallSeconds(kMinTimeLpSeconds);
    s.lp.dual(); // its bound flips make the bang-bang optimum cheap: ~1 ms for N = 200
    if (s.lp.isIterationLimitReached()) {
        ++s.budgetStops;
    }
    if (!s.lp.isProvenOptimal()) {
        return false;
    }
    const double* x = s.lp.primalColumnSolution();
    torque.resize(n);
    for (int k = 0; k < n; ++k) {
        torque[k] = std::clamp(center + umax * (x[2 * k] - x[2 * k + 1]), -umax, umax);
    }
    Eigen::Vector2d residual = rhs;
    for (int k = 0; k < n; ++k) {
        residual -= columns.col(k) * torque[k];
    }
    polish(columns, residual, umax, torque);
    return scaledResidual(columns, rhs, torque) < 1e-12;
}

bool MinTimeSolver::solve(const MinTimeProblem& p, const Eigen::Vector2d& x0, int N,
                          std::vector<double>& torque) {
    requireProblem(p, x0);
    if (N < 1 || N > 100000) {
        return false;
    }
    const EndPointRows rows = endPointRows(p, x0, N);
    std::vector<double> u;
    if (!solveColumns(rows.columns, rows.rhs, p.umax, p.holdingTorque, u)) {
        return false;
    }
    // Newton on the recurrence itself: its round-off differs from the rows'.
    const Eigen::Vector2d target(p.setpoint, 0.0);
    for (int pass = 0; pass < 3; ++pass) {
        const Eigen::Vector2d end = linearEndState(p, x0, u);
        if (atSetpoint(p, end)) {
            torque = std::move(u);
            return true;
        }
        polish(rows.columns, rows.weight * (target - end), p.umax, u);
    }
    if (atSetpoint(p, linearEndState(p, x0, u))) {
        torque = std::move(u);
        return true;
    }
    return false;
}

bool solveFixedHorizon(const MinTimeProblem& problem, const Eigen::Vector2d& x0, int N,
                       std::vector<double>& torque) {
    thread_local MinTimeSolver solver;
    return solver.solve(problem, x0, N, torque);
}

Eigen::Vector2d linearEndState(const MinTimeProblem& p, const Eigen::Vector2d& x0,
                               const std::vector<double>& torque) {
    Eigen::Vector2d X(x0(0) - p.model.theta0, x0(1));
    for (double u : torque) {
        X = p.discrete.G * X + p.discrete.H * (u - p.model.u0);
    }
    return {X(0) + p.model.theta0, X(1)};
}

MinTimeSequence solveMinTime(const MinTimeProblem& p, const Eigen::Vector2d& x0, int maxSamples,
                             int atLeast) {
    requireProblem(p, x0);
    if (maxSamples < 1 || maxSamples > 100000) {
        throw std::invalid_argument("min-time: the bound on the samples must be in [1, 100000] "
                                    "(got " +
                                    std::to_string(maxSamples) + ")");
    }
    const double ulin = linearHoldingTorque(p);
    for (double hold : {p.holdingTorque, ulin}) {
        if (std::abs(hold) > p.umax) {
            throw std::runtime_error("min-time: the setpoint " + formatNumber(p.setpoint) +
                                     " rad cannot be held: its holding torque " +
                                     formatNumber(hold) + " N m exceeds --umax " +
                                     formatNumber(p.umax) + " N m; raise --umax above " +
                                     formatNumber(std::abs(hold)) + " N m");
        }
    }
    MinTimeSequence result;
    const auto finish = [&](int N, std::vector<double> torque) {
        result.samples = N;
        result.time = N * p.discrete.period;
        result.torque = std::move(torque);
        result.final = linearEndState(p, x0, result.torque);
        return result;
    };
    if (atSetpoint(p, x0)) {
        return finish(0, {});
    }
    thread_local MinTimeSolver solver; // its work areas kept between searches
    const int stopsBefore = solver.budgetStops();
    const auto stops = [&] { return solver.budgetStops() - stopsBefore; };
    std::vector<double> best, trial;
    // lo infeasible (or 0), hi feasible; N = lo + 1, lo + 2, lo + 4, ... until feasible.
    const int known = std::clamp(atLeast, 1, maxSamples) - 1;
    int lo = known, hi = -1;
    for (int step = 1;; step = std::min(2 * step, maxSamples)) {
        const int N = std::min(known + step, maxSamples);
        if (solver.solve(p, x0, N, trial)) {
            hi = N;
            best = trial;
            break;
        }
        lo = N;
        if (N == maxSamples) {
            break;
        }
    }
    if (hi < 0) {
        throw std::runtime_error(
            "min-time: the setpoint " + formatNumber(p.setpoint) + " rad is not reachable in " +
            std::to_string(maxSamples) + " samples (" +
            formatNumber(maxSamples * p.discrete.period) + " s, the bound) under --umax " +
            formatNumber(p.umax) + " N m (holding torque " + formatNumber(p.holdingTorque) +
            " N m); raise --umax" + (stops() > 0 ? " (" + minTimeBudgetWords(stops()) + ")" : ""));
    }
    while (hi - lo > 1) {
        const int mid = lo + (hi - lo) / 2;
        if (solver.solve(p, x0, mid, trial)) {
            hi = mid;
            best = trial;
        } else {
            lo = mid;
        }
    }
    if (stops() > 0) {
        result.note = "min-time: " + minTimeBudgetWords(stops()) + ": N = " + std::to_string(hi) +
                      " may be more than the least";
    }
    return finish(hi, std::move(best));
}

namespace {

ArmCoefficients coefficients(const ArmParameters& arm) {
    return {inverseInertia(arm), gravityCoefficient(arm), arm.damping};
}

/// One sample of the nonlinear arm: `substeps` RK4 steps of h under torque u.
Eigen::Vector2d sampleStep(const ArmCoefficients& c, double h, int substeps,
                           const Eigen::Vector2d& x, double u) {
    double theta = x(0), omega = x(1);
    for (int s = 0; s < substeps; ++s) {
        rk4Step(theta, omega, u, c, h);
    }
    return {theta, omega};
}

/// The end error's size in units of the tolerances: <= 1 is converged.
double errorRatio(const Eigen::Vector2d& e) {
    return std::max(std::abs(e(0)) / kMinTimeNonlinearAngleTolerance,
                    std::abs(e(1)) / kMinTimeNonlinearVelocityTolerance);
}

} // namespace

Eigen::Vector2d nonlinearEndState(const ArmParameters& arm, double period, int substeps,
                                  const Eigen::Vector2d& x0, const std::vector<double>& torque) {
    const ArmCoefficients c = coefficients(arm);
    Eigen::Vector2d x = x0;
    for (double u : torque) {
        x = sampleStep(c, period / substeps, substeps, x, u);
    }
    return x;
}

MinTimeNonlinear refineMinTimeNonlinear(const MinTimeProblem& p, const ArmParameters& arm,
                                        int substeps, const Eigen::Vector2d& x0,
                                        const MinTimeSequence& linear) {
    requireProblem(p, x0);
    if (substeps < 1) {
        throw std::invalid_argument("min-time: substeps must be >= 1 (got " +
                                    std::to_string(substeps) + ")");
    }
    linearize(arm, p.setpoint); // validates the arm
    const ArmCoefficients c = coefficients(arm);
    const double T = p.discrete.period, h = T / substeps;
    const Eigen::Vector2d target(p.setpoint, 0.0);
    const RowFrame frame = rowFrame(p.discrete.G);

    MinTimeNonlinear out;
    std::vector<double> u = linear.torque;
    if (u.empty() && !atSetpoint(p, x0)) {
        u.push_back(p.holdingTorque);
    }
    std::vector<Eigen::Vector2d> traj;
    const auto simulateTrajectory = [&](const std::vector<double>& seq) {
        traj.assign(1, x0);
        for (double uk : seq) {
            traj.push_back(sampleStep(c, h, substeps, traj.back(), uk));
        }
        return Eigen::Vector2d(traj.back() - target);
    };
    Eigen::Vector2d err = simulateTrajectory(u);
    MinTimeSolver solver;
    std::string why;
    int it = 0;
    while (!(errorRatio(err) <= 1.0)) {
        if (!err.allFinite()) {
            why =
                "the nonlinear arm's end state is not finite after iteration " + std::to_string(it);
            break;
        }
        if (it >= kMinTimeNonlinearIterations) {
            why = "no convergence in " + std::to_string(kMinTimeNonlinearIterations) +
                  " iterations; the end error reached " + formatNumber(std::abs(err(0)), 2) +
                  " rad and " + formatNumber(std::abs(err(1)), 2) + " rad/s";
            break;
        }
        ++it;
        const int N = static_cast<int>(u.size());
        // Sensitivities of x(N) to each u(k): central differences of one sample, chained.
        Eigen::Matrix2Xd S(2, N);
        Eigen::Matrix2d P = Eigen::Matrix2d::Identity();
        for (int k = N - 1; k >= 0; --k) {
            const Eigen::Vector2d& x = traj[k];
            const double du = 1e-6 * std::max(1.0, p.umax);
            const Eigen::Vector2d Bk = (sampleStep(c, h, substeps, x, u[k] + du) -
                                        sampleStep(c, h, substeps, x, u[k] - du)) /
                                       (2.0 * du);
            S.col(k) = P * Bk;
            Eigen::Matrix2d Phi;
            for (int j = 0; j < 2; ++j) {
                const double dx = 1e-6 * std::max(1.0, std::abs(x(j)));
                Eigen::Vector2d e = Eigen::Vector2d::Zero();
                e(j) = dx;
                Phi.col(j) = (sampleStep(c, h, substeps, x + e, u[k]) -
                              sampleStep(c, h, substeps, x - e, u[k])) /
                             (2.0 * dx);
            }
            P = P * Phi;
        }
        // The rows in the linear model's frame (modal above horizontal), as the linear LP's.
        Eigen::Matrix2d W = frame.Vinv;
        for (int i = 0; frame.modal && i < 2; ++i) {
            if (std::abs(frame.lambda(i)) > 1.0) {
                W.row(i) *= std::pow(frame.lambda(i), 1 - N);
            }
        }
        const Eigen::Matrix2Xd A = W * S;
        Eigen::Vector2d rhs = -W * err;
        for (int k = 0; k < N; ++k) {
            rhs += A.col(k) * u[k];
        }
        std::vector<double> next;
        if (!solver.solveColumns(A, rhs, p.umax, p.holdingTorque, next)) {
            const int more = std::max(1, N / 8);
            if (N + more > kMinTimeMaxSamples) {
                why = "the nonlinear arm needs more than " + std::to_string(kMinTimeMaxSamples) +
                      " samples";
                break;
            }
            // Infeasible at N on the linearization: N/8 more samples (at least one), holding.
            u.insert(u.end(), more, p.holdingTorque);
            err = simulateTrajectory(u);
            continue;
        }
        // The step, halved while it does not reduce the error (the band is convex).
        const double before = errorRatio(err);
        std::vector<double> trial(N);
        Eigen::Vector2d trialErr = err;
        for (double alpha = 1.0; alpha > 1.0 / 64; alpha *= 0.5) {
            for (int k = 0; k < N; ++k) {
                trial[k] = u[k] + alpha * (next[k] - u[k]);
            }
            trialErr = simulateTrajectory(trial);
            if (errorRatio(trialErr) < before) {
                break;
            }
        }
        u = trial;
        err = simulateTrajectory(u);
    }
    out.iterations = it;
    if (errorRatio(err) <= 1.0) {
        out.converged = true;
        out.samples = static_cast<int>(u.size());
        out.torque = u;
        out.finalError = err;
    } else {
        out.converged = false;
        out.message = "min-time: the nonlinear refinement did not converge (" + why + ", targets " +
                      formatNumber(kMinTimeNonlinearAngleTolerance) + " rad and " +
                      formatNumber(kMinTimeNonlinearVelocityTolerance) +
                      " rad/s); the linear sequence is kept";
        out.samples = linear.samples;
        out.torque = linear.torque;
        out.finalError = nonlinearEndState(arm, T, substeps, x0, linear.torque) - target;
    }
    out.time = out.samples * T;
    return out;
}

} // namespace armtune
