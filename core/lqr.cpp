#include "lqr.h"

#include "matrix2.h"
#include "number_format.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armtune {

namespace {

// One algorithm for every size: the templates below take N = 2 (Eigen's fixed-size 2 x 2
// types, the arm's model, with its closed forms from matrix2.h) or N = Eigen::Dynamic (an
// augmented model, docs/method.md section 8.4), and only the few operations that differ by
// size are overloaded.
template <int N> using Mat = Eigen::Matrix<double, N, N>;
template <int N> using Vec = Eigen::Matrix<double, N, 1>;
template <int N> using Row = Eigen::Matrix<double, 1, N>;
constexpr int squared(int n) { return n == Eigen::Dynamic ? Eigen::Dynamic : n * n; }
template <int N> using SteinMat = Eigen::Matrix<double, squared(N), squared(N)>;
template <int N> using SteinVec = Eigen::Matrix<double, squared(N), 1>;

double smallestSymmetricEigenvalue(const Eigen::Matrix2d& S) {
    return smallestSymmetricEigenvalue2(S);
}
double smallestSymmetricEigenvalue(const Eigen::MatrixXd& S) {
    const Eigen::MatrixXd sym = 0.5 * (S + S.transpose());
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym, Eigen::EigenvaluesOnly)
        .eigenvalues()
        .minCoeff();
}
double spectralRadius(const Eigen::Matrix2d& M) { return spectralRadius2(M); }
double spectralRadius(const Eigen::MatrixXd& M) {
    return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}
Eigen::Matrix2d inverseOf(const Eigen::Matrix2d& W) {
    return W.inverse(); // 2 x 2: the closed form, with its determinant
}
Eigen::MatrixXd inverseOf(const Eigen::MatrixXd& W) { return W.fullPivLu().inverse(); }

template <int N> void requireWeights(const char* function, const Mat<N>& Q, double R) {
    if (!Q.allFinite() || (Q - Q.transpose()).norm() > 1e-14 * Q.norm()) {
        throw std::invalid_argument(std::string(function) + ": Q must be finite and symmetric");
    }
    const double smallest = smallestSymmetricEigenvalue(Q);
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

template <int N> Row<N> gainOf(const Mat<N>& A, const Vec<N>& B, double R, const Mat<N>& P) {
    const double s = R + B.dot(P * B);
    return (B.transpose() * P * A) / s;
}

template <int N> Mat<N> symmetrize(const Mat<N>& M) { return 0.5 * (M + M.transpose()); }

/// I - Ac' (x) Ac' for the column-major vec: block (j, i) of kron(Ac', Ac') is Ac(i, j) Ac'.
template <int N> SteinMat<N> steinOperatorOf(const Mat<N>& Ac) {
    const Eigen::Index n = Ac.rows();
    SteinMat<N> M = SteinMat<N>::Identity(n * n, n * n);
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < n; ++j) {
            M.block(n * j, n * i, n, n) -= Ac(i, j) * Ac.transpose();
        }
    }
    return M;
}

/// Solves the Stein (discrete Lyapunov) equation P = Ac' P Ac + W for symmetric W.
template <int N> Mat<N> solveStein(const Mat<N>& Ac, const Mat<N>& W) {
    const Eigen::Index n = Ac.rows();
    const SteinVec<N> v = Eigen::Map<const SteinVec<N>>(W.data(), n * n); // vec(W)
    const SteinVec<N> x = steinOperatorOf<N>(Ac).fullPivLu().solve(v);
    const Mat<N> P = Eigen::Map<const Mat<N>>(x.data(), n, n);
    return symmetrize<N>(P);
}

/// The closed loop A - B K with one rounding per entry (a fused multiply-add). Where A is
/// huge (an unstable arm sampled slowly: entries near 1e8) and A - BK is of order 1, the
/// rounding of the product B K alone would put an absolute error of eps ||A|| into it.
template <int N> Mat<N> closedLoopOf(const Mat<N>& A, const Vec<N>& B, const Row<N>& K) {
    Mat<N> Ac(A.rows(), A.cols());
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
        for (Eigen::Index i = 0; i < A.rows(); ++i) {
            Ac(i, j) = std::fma(-B(i), K(j), A(i, j));
        }
    }
    return Ac;
}

/// The gain K = K(P) of a candidate P, its closed loop Ac = A - BK and its residual in Joseph
/// form: Q + Ac' P Ac + R K'K - P relative to ||Q|| + ||Ac' P Ac|| + R ||K||^2 + ||P||. That
/// equals the residual of residualOf() (exactly, for the exact K(P); to second order in the
/// error of a computed K), but its terms are all of the size of P, where A'PA and the
/// correction term can be far larger than P and cancel: their rounding then hides errors in
/// P that this one shows. K and Ac are those of the next Newton (Hewer) step from P.
template <int N> struct JosephForm {
    Row<N> K;
    Mat<N> Ac;
    double residual = 0.0;
};

template <int N>
JosephForm<N> josephFormOf(const Mat<N>& A, const Vec<N>& B, const Mat<N>& Q, double R,
                           const Mat<N>& P) {
    JosephForm<N> j;
    j.K = gainOf<N>(A, B, R, P);
    j.Ac = closedLoopOf<N>(A, B, j.K);
    const Mat<N> acpac = j.Ac.transpose() * P * j.Ac;
    const Mat<N> rkk = R * j.K.transpose() * j.K;
    const Mat<N> res = Q + acpac + rkk - P;
    const double scale = Q.norm() + acpac.norm() + rkk.norm() + P.norm();
    j.residual = scale > 0.0 ? res.norm() / scale : res.norm();
    return j;
}

template <int N>
double residualOf(const Mat<N>& A, const Vec<N>& B, const Mat<N>& Q, double R, const Mat<N>& P) {
    const Mat<N> apa = A.transpose() * P * A;
    const Vec<N> apb = A.transpose() * P * B;
    const Mat<N> corr = apb * apb.transpose() / (R + B.dot(P * B));
    const Mat<N> res = Q + apa - corr - P;
    const double scale = Q.norm() + apa.norm() + corr.norm() + P.norm();
    return scale > 0.0 ? res.norm() / scale : res.norm();
}

/// How one of the iterations below ended, for the messages: the steps it took out of its
/// budget, whether it met its stopping test, and the last relative change of its iterate.
struct IterationEnd {
    int iterations = 0;
    int budget = 0;
    bool converged = false;
    bool overflowed = false; ///< an iterate stopped being finite
    bool singular = false;   ///< Newton's start: [B AB ...] is singular
    double change = 0.0;     ///< ||X_k - X_{k-1}|| / ||X_k|| at the last step

    /// "converged in 12 iterations", "did not converge in 100 iterations (last relative change
    /// 3e-06)", "overflowed at iteration 7" or "could not start: [B AB] is singular".
    std::string words() const {
        if (singular) {
            return "could not start: the controllability matrix [H GH ...] is singular";
        }
        if (overflowed) {
            return "overflowed at iteration " + std::to_string(iterations);
        }
        if (converged) {
            return "converged in " + std::to_string(iterations) +
                   (iterations == 1 ? " iteration" : " iterations");
        }
        return "did not converge in " + std::to_string(budget) +
               " iterations (last relative change " + formatNumber(change, 2) + ")";
    }
};

double relativeChange(double change, double norm) {
    return norm > 0.0 && std::isfinite(norm) ? change / norm : change;
}

/// The budget of the doubling below: it converges quadratically, in under 30 steps on every
/// design of the envelope test; 100 is where it has stalled.
constexpr int kDoublingBudget = 100;
/// The budget of Newton's iteration from the deadbeat gain: its convergence is quadratic too,
/// but only linear where the closed loop nears the unit circle.
constexpr int kNewtonBudget = 200;
/// The polishing Newton steps after either (see solve()).
constexpr int kPolishBudget = 8;

/// Structured doubling: A_{k+1} = A_k W^-1 A_k, G_{k+1} = G_k + A_k W^-1 G_k A_k',
/// H_{k+1} = H_k + A_k' H_k W^-1 A_k with W = I + G_k H_k; H_k -> P. At most kDoublingBudget
/// steps; P is set only when it converged to finite values.
template <int N>
IterationEnd doubling(const Mat<N>& A, const Vec<N>& B, const Mat<N>& Q, double R, Mat<N>& P) {
    const Eigen::Index n = A.rows();
    Mat<N> Ak = A;
    Mat<N> Gk = B * B.transpose() / R;
    Mat<N> Hk = Q;
    IterationEnd end;
    end.budget = kDoublingBudget;
    for (end.iterations = 1; end.iterations <= kDoublingBudget; ++end.iterations) {
        const Mat<N> W = Mat<N>::Identity(n, n) + Gk * Hk;
        const Mat<N> Wi = inverseOf(W);
        const Mat<N> WiA = Wi * Ak;
        const Mat<N> WiG = Wi * Gk;
        const Mat<N> Hn = symmetrize<N>(Hk + Ak.transpose() * Hk * WiA);
        Gk = symmetrize<N>(Gk + Ak * WiG * Ak.transpose());
        Ak = Ak * WiA;
        const double change = (Hn - Hk).norm();
        Hk = Hn;
        if (!Hk.allFinite() || !Gk.allFinite() || !Ak.allFinite()) {
            end.overflowed = true;
            return end;
        }
        end.change = relativeChange(change, Hk.norm());
        if (change <= 1e-15 * Hk.norm() || Ak.norm() == 0.0) {
            P = Hk;
            end.converged = true;
            return end;
        }
    }
    end.iterations = kDoublingBudget;
    return end;
}

/// Newton (Hewer) iteration from the deadbeat gain K0 = e_n' [B AB ... A^{n-1}B]^-1 A^n,
/// which is stabilizing whenever (A, B) is controllable. It converges to the maximal
/// solution, the stabilizing one where it exists, also when (A, Q) is not detectable and the
/// doubling above stops at another solution. At most kNewtonBudget steps; P is the last
/// iterate unless it could not start or overflowed.
template <int N>
IterationEnd newtonFromDeadbeat(const Mat<N>& A, const Vec<N>& B, const Mat<N>& Q, double R,
                                Mat<N>& P) {
    const Eigen::Index n = A.rows();
    IterationEnd end;
    end.budget = kNewtonBudget;
    Mat<N> ctrb = Mat<N>::Zero(n, n);
    ctrb.col(0) = B;
    for (Eigen::Index i = 1; i < n; ++i) {
        ctrb.col(i) = A * ctrb.col(i - 1);
    }
    const Eigen::FullPivLU<Mat<N>> lu(ctrb);
    if (!lu.isInvertible()) {
        end.singular = true;
        return end;
    }
    Row<N> last = Row<N>::Zero(n);
    last(n - 1) = 1.0;
    Row<N> K = last * lu.inverse();
    for (Eigen::Index i = 0; i < n; ++i) {
        K = K * A;
    }
    Mat<N> prev = Mat<N>::Constant(n, n, INFINITY);
    Mat<N> next;
    for (end.iterations = 1; end.iterations <= kNewtonBudget; ++end.iterations) {
        next = solveStein<N>(closedLoopOf<N>(A, B, K), Q + R * K.transpose() * K);
        if (!next.allFinite()) {
            end.overflowed = true;
            return end;
        }
        P = next;
        K = gainOf<N>(A, B, R, P);
        const double change = (P - prev).norm();
        end.change = relativeChange(change, P.norm());
        if (change <= 1e-15 * P.norm()) {
            end.converged = true;
            return end;
        }
        prev = P;
    }
    end.iterations = kNewtonBudget;
    return end; // linear convergence near the boundary; the residual and stability decide
}

template <int N> struct Solution {
    Mat<N> P;
    double residual = 0.0;
    int iterations = 0;
};

/// "doubling converged in 12 iterations; Newton from the deadbeat gain did not converge in
/// 200 iterations (...)": what each iteration reached, for a message.
std::string iterationWords(const IterationEnd& doubled, const IterationEnd* newton, int polished) {
    std::string text = "the doubling algorithm " + doubled.words();
    if (newton) {
        text += ", Newton's iteration from the deadbeat gain " + newton->words();
    }
    if (polished > 0) {
        text += ", then " + std::to_string(polished) + " of at most " +
                std::to_string(kPolishBudget) + " polishing Newton steps";
    }
    return text;
}

template <int N> Solution<N> solve(const Mat<N>& A, const Vec<N>& B, const Mat<N>& Q, double R) {
    requireWeights<N>("the Riccati equation", Q, R);
    if (!A.allFinite() || !B.allFinite()) {
        throw std::invalid_argument("the Riccati equation: G and H must be finite");
    }
    Solution<N> sol;
    sol.P = Mat<N>::Zero(A.rows(), A.rows());
    const IterationEnd doubled = doubling<N>(A, B, Q, R, sol.P);
    sol.iterations = doubled.iterations;
    bool found =
        doubled.converged && spectralRadius(Mat<N>(A - B * gainOf<N>(A, B, R, sol.P))) < 1.0;
    IterationEnd newton;
    bool newtonRan = false;
    if (!found) {
        newton = newtonFromDeadbeat<N>(A, B, Q, R, sol.P);
        newtonRan = true;
        sol.iterations = newton.iterations;
        found = !newton.singular && !newton.overflowed;
    }
    if (!found) {
        throw std::runtime_error(
            "no stabilizing solution: (G, H) is not stabilizable (the sampled arm "
            "cannot be steered): " +
            iterationWords(doubled, &newton, 0));
    }
    // Newton (Hewer) steps polish what doubling left, each kept only while it lowers the
    // residual in Joseph form (josephFormOf), whose rounding is that of P: the residual of
    // residualOf() is rounded at the size of A'PA, which can hide an error of 3e-5 in P (A near
    // 1e8, case B of test_lqr's highPrecisionReferences) or of 1e-9 (A'PA 190 times P, a pole
    // at 0.9999924, case A). Up to 8 are taken while that residual keeps falling (several with a
    // very cheap control, R far below H'PH) and the last one changed P by more than rounding.
    JosephForm<N> current = josephFormOf<N>(A, B, Q, R, sol.P);
    int polished = 0;
    for (int step = 0; step < kPolishBudget; ++step) {
        const Mat<N> refined = solveStein<N>(current.Ac, Q + R * current.K.transpose() * current.K);
        if (!refined.allFinite()) {
            break;
        }
        const JosephForm<N> next = josephFormOf<N>(A, B, Q, R, refined);
        if (!(spectralRadius(next.Ac) < 1.0) || !(next.residual < current.residual)) {
            break; // where rounding swamps the equation, a step can leave the stabilizing P
        }
        const double change = (refined - sol.P).norm();
        sol.P = refined;
        current = next;
        ++polished;
        if (change <= 1e-15 * sol.P.norm()) {
            break; // Newton's step is its own error estimate: the next would change nothing
        }
    }
    sol.residual = residualOf<N>(A, B, Q, R, sol.P);
    if (!(sol.residual <= kDareResidualBound)) {
        // Doubling can stall on a wrong fixed point when the control is very cheap (R far
        // below H'PH: it then inverts I + G_k H_k with entries near 1e23). Newton from the
        // deadbeat gain only ever solves Stein equations with a stable closed loop.
        Solution<N> alt;
        alt.P = Mat<N>::Zero(A.rows(), A.rows());
        newton = newtonFromDeadbeat<N>(A, B, Q, R, alt.P);
        newtonRan = true;
        alt.iterations = newton.iterations;
        if (!newton.singular && !newton.overflowed) {
            alt.residual = residualOf<N>(A, B, Q, R, alt.P);
            if (alt.residual < sol.residual) {
                sol = alt;
            }
        }
    }
    const std::string reached = iterationWords(doubled, newtonRan ? &newton : nullptr, polished);
    if (!(sol.residual <= kDareResidualBound)) {
        throw std::runtime_error("the Riccati equation is too ill-conditioned here: " + reached +
                                 "; the best solution found leaves a relative residual of " +
                                 (std::isfinite(sol.residual)
                                      ? formatNumber(sol.residual, 3)
                                      : std::string("too large to compute")) +
                                 ", above the bound " + formatNumber(kDareResidualBound) +
                                 " (try a larger R or smaller weights q1, q2)");
    }
    const double rho = spectralRadius(Mat<N>(A - B * gainOf<N>(A, B, R, sol.P)));
    if (!(rho < 1.0 - 1e-12)) {
        throw std::runtime_error(
            "no stabilizing solution (closed-loop spectral radius " +
            (std::isfinite(rho) ? formatNumber(rho) : std::string("not finite")) +
            " >= 1): (G, H) is not stabilizable or (G, Q) has "
            "unobservable modes on the unit circle (e.g. q1 = 0 with an undamped arm); " +
            reached);
    }
    return sol;
}

/// The sizes of an n-state DARE: A n x n with 1 <= n <= kMaxDareStates, B and Q to match.
void requireSizes(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::MatrixXd& Q) {
    const auto size = [](const Eigen::MatrixXd& M) {
        return std::to_string(M.rows()) + " x " + std::to_string(M.cols());
    };
    if (A.rows() != A.cols() || A.rows() < 1 || A.rows() > kMaxDareStates) {
        throw std::invalid_argument("the Riccati equation: A must be square with 1 to " +
                                    std::to_string(kMaxDareStates) + " rows (got " + size(A) + ")");
    }
    if (B.size() != A.rows()) {
        throw std::invalid_argument("the Riccati equation: B must have " +
                                    std::to_string(A.rows()) + " entries, one per state (got " +
                                    std::to_string(B.size()) + ")");
    }
    if (Q.rows() != A.rows() || Q.cols() != A.rows()) {
        throw std::invalid_argument("the Riccati equation: Q must be " + size(A) + " (got " +
                                    size(Q) + ")");
    }
}

} // namespace

Eigen::Matrix4d steinOperator(const Eigen::Matrix2d& Ac) { return steinOperatorOf<2>(Ac); }

double dareResidual(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, const Eigen::Matrix2d& Q,
                    double R, const Eigen::Matrix2d& P) {
    return residualOf<2>(A, B, Q, R, P);
}

DareSolution solveDare(const Eigen::Matrix2d& A, const Eigen::Vector2d& B, const Eigen::Matrix2d& Q,
                       double R) {
    const Solution<2> s = solve<2>(A, B, Q, R);
    DareSolution sol;
    sol.P = s.P;
    sol.residual = s.residual;
    sol.iterations = s.iterations;
    return sol;
}

double dareResidual(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, const Eigen::MatrixXd& Q,
                    double R, const Eigen::MatrixXd& P) {
    requireSizes(A, B, Q);
    if (P.rows() != A.rows() || P.cols() != A.rows()) {
        throw std::invalid_argument("the Riccati equation's residual: P must be " +
                                    std::to_string(A.rows()) + " x " + std::to_string(A.rows()));
    }
    return residualOf<Eigen::Dynamic>(A, B, Q, R, P);
}

Eigen::RowVectorXd dareGain(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, double R,
                            const Eigen::MatrixXd& P) {
    requireSizes(A, B, P);
    return gainOf<Eigen::Dynamic>(A, B, R, P);
}

DareSolutionN solveDare(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                        const Eigen::MatrixXd& Q, double R) {
    requireSizes(A, B, Q);
    Solution<Eigen::Dynamic> s = solve<Eigen::Dynamic>(A, B, Q, R);
    DareSolutionN sol;
    sol.P = std::move(s.P);
    sol.residual = s.residual;
    sol.iterations = s.iterations;
    sol.K = gainOf<Eigen::Dynamic>(A, B, R, sol.P);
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
    d.K = gainOf<2>(discrete.G, discrete.H, r, sol.P);
    d.holdingTorque = uss;
    d.feedForward = uss + d.K(0) * setpoint;
    d.poles = eigenvalues2(discrete.G - discrete.H * d.K);
    return d;
}

FiniteHorizonLqr designFiniteHorizonLqr(const DiscreteModel& discrete, double q1, double q2,
                                        double r, int horizon, double setpoint, double uss) {
    const Eigen::Matrix2d Q = diagonalQ("LQR, finite horizon", q1, q2);
    requireWeights<2>("LQR, finite horizon", Q, r);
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
        const Eigen::RowVector2d K = gainOf<2>(G, H, r, F);
        const Eigen::Matrix2d Ac = G - H * K;
        const Eigen::Matrix2d next =
            symmetrize<2>(Q + r * K.transpose() * K + Ac.transpose() * F * Ac);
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
