#pragma once
// TEMPORARY until the n-state DARE lands: the Riccati recursion iterated to convergence.
#include <Eigen/Core>
#include <cmath>
namespace armtune {
struct DareSolutionN {
    Eigen::MatrixXd P;
    double residual = 0.0;
    int iterations = 0;
};
inline Eigen::RowVectorXd dareGain(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, double R,
                                   const Eigen::MatrixXd& P) {
    return (B.transpose() * P * A) / (R + B.dot(P * B));
}
inline DareSolutionN solveDare(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                               const Eigen::MatrixXd& Q, double R) {
    DareSolutionN s;
    s.P = Q;
    for (int i = 0; i < 200000; ++i) {
        const Eigen::RowVectorXd K = dareGain(A, B, R, s.P);
        const Eigen::MatrixXd Ac = A - B * K;
        Eigen::MatrixXd next = Q + K.transpose() * R * K + Ac.transpose() * s.P * Ac;
        next = 0.5 * (next + next.transpose());
        const double change = (next - s.P).norm();
        s.P = next;
        s.iterations = i + 1;
        if (change <= 1e-15 * s.P.norm()) {
            break;
        }
    }
    return s;
}
} // namespace armtune
