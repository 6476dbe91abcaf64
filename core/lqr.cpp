#include "lqr.h"

#include "matrix2.h"
#include "number_format.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armtune {

namespace {

void requireWeights(const char* function, const Eigen::Matrix2d& Q, double R) {
    if (!Q.allFinite() || (Q - Q.transpose()).norm() > 1e-14 * Q.norm()) {
        throw std::invalid_argument(std::string(function) + ": Q must be finite and symmetric");
    }
    const double smallest = smallestSymmetricEigenvalue2(Q);
    if (smallest < -1e-14 * std::max(1.0, Q.norm())) {
        throw std::invalid_argument(std::string(function) +
                                    ": Q must be positive semi-definite (smallest eigenvalue " +
                                    formatNumber(smallest) + ")");
    }
    if (!(std::isfinite(R) && R > 0.0)) {
        throw std::invalid_argument(std::string(function) + ": R must be positive (got " +
                                    formatNumber(R) + ")");
    }
}

Eigen::Matrix2d diagonalQ(const char* function, double q1, double q2) {
    if (!(std::isfinite(q1) && q1 >= 0.0) || !(std::isfinite(q2) && q2 >= 0.0)) {
        throw std::invalid_argument(std::string(function) + ": q1 and q2 must be >= 0 (got " +
                                    formatNumber(q1) + ", " + formatNumber(q2) + ")");
    }
    return Eigen::Vector2d(q1, q2).asDiagonal();
}

Eigen::RowVector2d gainOf(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, double R,
                          const Eigen::Matrix2d& P) {
    const double s = R + B.dot(P * B);
    return (B.transpose() * P * A) / s;
}

Eigen::Matrix2d symmetrize(const Eigen::Matrix2d& M) { return 0.5 * (M + M.transpose()); }

/// Solves the Stein (discrete Lyapunov) equation P = Ac' P Ac + W for symmetric W.
Eigen::Matrix2d solveStein(const Eigen::Matrix2d& Ac, const Eigen::Matrix2d& W) {
    const Eigen::Vector4d v(W(0, 0), W(1, 0), W(0, 1), W(1, 1));
    const Eigen::Vector4d x = steinOperator(Ac).fullPivLu().solve(v);
    Eigen::Matrix2d P;
    P << x(0), x(2), x(1), x(3);
    return symmetrize(P);
}

/// One Newton (Hewer) step: the cost P of the gain K belonging to P0.
Eigen::Matrix2d newtonStep(const Eigen::Matrix2d& A, const Eigen::Vector2d& B,
                           const Eigen::Matrix2d& Q, double R, const Eigen::Matrix2d& P0) {
    const Eigen::RowVector2d K = gainOf(A, B, R, P0);
    return solveStein(A - B * K, Q + R * K.transpose() * K);
}

} // namespace

Eigen::Matrix4d steinOperator(const Eigen::Matrix2d& Ac) {
    // vec(P) - kron(Ac', Ac') vec(P), column-major vec: block (j, i) of kron(Ac', Ac') is
    // Ac(i, j) Ac'.
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) {
            M.block<2, 2>(2 * j, 2 * i) -= Ac(i, j) * Ac.transpose();
        }
    }
    return M;
}

double dareResidual(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, const Eigen::Matrix2d& Q,
                    double R, const Eigen::Matrix2d& P) {
    const Eigen::Matrix2d apa = A.transpose() * P * A;
    const Eigen::Vector2d apb = A.transpose() * P * B;
    const Eigen::Matrix2d corr = apb * apb.transpose() / (R + B.dot(P * B));
    const Eigen::Matrix2d res = Q + apa - corr - P;
    const double scale = Q.norm() + apa.norm() + corr.norm() + P.norm();
    return scale > 0.0 ? res.norm() / scale : res.norm();
}

namespace {

/// Structured doubling: A_{k+1} = A_k W^-1 A_k, G_{k+1} = G_k + A_k W^-1 G_k A_k',
/// H_{k+1} = H_k + A_k' H_k W^-1 A_k with W = I + G_k H_k; H_k -> P. Returns false when it
/// does not converge to finite values.
bool doubling(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, const Eigen::Matrix2d& Q,
              double R, Eigen::Matrix2d& P, int& iterations) {
    Eigen::Matrix2d Ak = A;
    Eigen::Matrix2d Gk = B * B.transpose() / R;
    Eigen::Matrix2d Hk = Q;
    constexpr int kMaxIterations = 100;
    for (iterations = 1; iterations <= kMaxIterations; ++iterations) {
        const Eigen::Matrix2d W = Eigen::Matrix2d::Identity() + Gk * Hk;
        const Eigen::Matrix2d Wi = W.inverse(); // 2 x 2: the closed form, with its determinant
        const Eigen::Matrix2d WiA = Wi * Ak;
        const Eigen::Matrix2d WiG = Wi * Gk;
        const Eigen::Matrix2d Hn = symmetrize(Hk + Ak.transpose() * Hk * WiA);
        Gk = symmetrize(Gk + Ak * WiG * Ak.transpose());
        Ak = Ak * WiA;
        const double change = (Hn - Hk).norm();
        Hk = Hn;
        if (!Hk.allFinite() || !Gk.allFinite() || !Ak.allFinite()) {
            return false;
        }
        if (change <= 1e-15 * Hk.norm() || Ak.norm() == 0.0) {
            P = Hk;
            return true;
        }
    }
    return false;
}

/// Newton (Hewer) iteration from the deadbeat gain, which is stabilizing whenever (A, B) is
/// controllable. It converges to the maximal solution, the stabilizing one where it exists,
/// also when (A, Q) is not detectable and the doubling above stops at another solution.
bool newtonFromDeadbeat(const Eigen::Matrix2d& A, const Eigen::Vector2d& B,
                        const Eigen::Matrix2d& Q, double R, Eigen::Matrix2d& P, int& iterations) {
    Eigen::Matrix2d ctrb;
    ctrb << B, A * B;
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(ctrb);
    if (!lu.isInvertible()) {
        return false;
    }
    Eigen::RowVector2d K = Eigen::RowVector2d(0.0, 1.0) * lu.inverse() * A * A;
    Eigen::Matrix2d prev = Eigen::Matrix2d::Constant(INFINITY);
    constexpr int kMaxIterations = 200;
    for (iterations = 1; iterations <= kMaxIterations; ++iterations) {
        P = solveStein(A - B * K, Q + R * K.transpose() * K);
        if (!P.allFinite()) {
            return false;
        }
        K = gainOf(A, B, R, P);
        if ((P - prev).norm() <= 1e-15 * P.norm()) {
            return true;
        }
        prev = P;
    }
    return true; // linear convergence near the boundary; the stability check decides
}

} // namespace

DareSolution solveDare(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, const Eigen::Matrix2d& Q,
                       double R) {
    requireWeights("the Riccati equation", Q, R);
    if (!A.allFinite() || !B.allFinite()) {
        throw std::invalid_argument("the Riccati equation: G and H must be finite");
    }
    DareSolution sol;
    bool found = doubling(A, B, Q, R, sol.P, sol.iterations) &&
                 spectralRadius2(A - B * gainOf(A, B, R, sol.P)) < 1.0;
    if (!found) {
        found = newtonFromDeadbeat(A, B, Q, R, sol.P, sol.iterations);
    }
    if (!found) {
        throw std::runtime_error(
            "no stabilizing solution: (G, H) is not stabilizable (the sampled arm "
            "cannot be steered)");
    }
    sol.residual = dareResidual(A, B, Q, R, sol.P);
    // Newton (Hewer) steps polish what doubling left, each kept only while it lowers the
    // residual. One is usually enough, and is taken even when the residual is already tiny:
    // where the equation is ill-conditioned a residual of 5e-16 can still hide an error of
    // 2e-9 in P (th0 = 2.8, T = 1 s in test_lqr), which one step removes. More follow only
    // while the residual is still above 1e-14: with a very cheap control (R far below H'PH)
    // several are needed.
    for (int step = 0; step < 8 && (step == 0 || sol.residual > 1e-14); ++step) {
        const Eigen::Matrix2d refined = newtonStep(A, B, Q, R, sol.P);
        if (!refined.allFinite()) {
            break;
        }
        const double r2 = dareResidual(A, B, Q, R, refined);
        if (!(r2 < sol.residual)) {
            break;
        }
        sol.P = refined;
        sol.residual = r2;
    }
    if (!(sol.residual <= kDareResidualBound)) {
        // Doubling can stall on a wrong fixed point when the control is very cheap (R far
        // below H'PH: it then inverts I + G_k H_k with entries near 1e23). Newton from the
        // deadbeat gain only ever solves Stein equations with a stable closed loop.
        DareSolution alt;
        if (newtonFromDeadbeat(A, B, Q, R, alt.P, alt.iterations)) {
            alt.residual = dareResidual(A, B, Q, R, alt.P);
            if (alt.residual < sol.residual) {
                sol = alt;
            }
        }
    }
    if (!(sol.residual <= kDareResidualBound)) {
        throw std::runtime_error(
            "the Riccati equation is too ill-conditioned here: the best solution "
            "found leaves a relative residual of " +
            formatNumber(sol.residual, 3) + ", above the bound " +
            formatNumber(kDareResidualBound) + " (try a larger R or smaller weights q1, q2)");
    }
    const double rho = spectralRadius2(A - B * gainOf(A, B, R, sol.P));
    if (!(rho < 1.0 - 1e-12)) {
        throw std::runtime_error(
            "no stabilizing solution (closed-loop spectral radius " + formatNumber(rho) +
            " >= 1): (G, H) is not stabilizable or (G, Q) has "
            "unobservable modes on the unit circle (e.g. q1 = 0 with an undamped arm)");
    }
    return sol;
}

LqrDesign designLqr(const DiscreteModel& discrete, double q1, double q2, double r, double setpoint,
                    double uss) {
    const Eigen::Matrix2d Q = diagonalQ("LQR", q1, q2);
    const DareSolution sol = solveDare(discrete.G, discrete.H, Q, r);
    LqrDesign d;
    d.P = sol.P;
    d.residual = sol.residual;
    d.iterations = sol.iterations;
    d.K = gainOf(discrete.G, discrete.H, r, sol.P);
    d.holdingTorque = uss;
    d.feedForward = uss + d.K(0) * setpoint;
    d.poles = eigenvalues2(discrete.G - discrete.H * d.K);
    return d;
}

FiniteHorizonLqr designFiniteHorizonLqr(const DiscreteModel& discrete, double q1, double q2,
                                        double r, int horizon, double setpoint, double uss) {
    const Eigen::Matrix2d Q = diagonalQ("LQR, finite horizon", q1, q2);
    requireWeights("LQR, finite horizon", Q, r);
    if (horizon < 1) {
        throw std::invalid_argument("LQR, finite horizon: N must be at least 1 sample (got " +
                                    std::to_string(horizon) + ")");
    }
    const Eigen::Matrix2d& G = discrete.G;
    const Eigen::Vector2d& H = discrete.H;
    FiniteHorizonLqr d;
    d.holdingTorque = uss;
    d.gains.resize(static_cast<std::size_t>(horizon));
    d.feedForward.resize(static_cast<std::size_t>(horizon));
    Eigen::Matrix2d F = Eigen::Matrix2d::Zero(); // F(N)
    for (int k = horizon - 1; k >= 0; --k) {
        const Eigen::RowVector2d K = gainOf(G, H, r, F);
        const Eigen::Matrix2d Ac = G - H * K;
        const Eigen::Matrix2d next =
            symmetrize(Q + r * K.transpose() * K + Ac.transpose() * F * Ac);
        d.gains[static_cast<std::size_t>(k)] = K;
        d.feedForward[static_cast<std::size_t>(k)] = uss + K(0) * setpoint;
        if (next == F) {
            // A fixed point to the last bit: every earlier step would compute exactly this K
            // and F again, so they are copied (a horizon of 10^5 costs what convergence costs).
            std::fill(d.gains.begin(), d.gains.begin() + k, K);
            std::fill(d.feedForward.begin(), d.feedForward.begin() + k, uss + K(0) * setpoint);
            break;
        }
        F = next;
    }
    if (!F.allFinite()) {
        throw std::runtime_error("the Riccati recursion of the finite horizon overflowed");
    }
    d.F0 = F;
    return d;
}

} // namespace armtune
