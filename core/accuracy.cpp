#include "accuracy.h"

#include "matrix2.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armtune {

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
} // namespace

double eigenvalueAccuracy2(const Eigen::Matrix2d& A, double perturbation) {
    const double delta = perturbation;
    if (!(delta > 0.0)) {
        return 0.0;
    }
    const auto l = eigenvalues2(A);
    const double t = std::sqrt(std::max(0.0, A.squaredNorm() - std::norm(l[0]) - std::norm(l[1])));
    const double coupling = (t + delta) * delta;
    const double gap = std::abs(l[0] - l[1]) - 2.0 * delta;
    const double split =
        gap > 0.0 ? std::min(std::sqrt(coupling), 2.0 * coupling / gap) : std::sqrt(coupling);
    return 2.0 * delta + split;
}

double closedLoopPoleAccuracy(const DiscreteModel& model, const Eigen::RowVector2d& K,
                              double gainRelativeError) {
    const double T = model.period;
    const Eigen::Matrix2d S = Eigen::Vector2d(1.0, T).asDiagonal();
    const Eigen::Matrix2d Si = Eigen::Vector2d(1.0, 1.0 / T).asDiagonal();
    const Eigen::Matrix2d G = S * model.G * Si;
    const Eigen::Matrix2d HK = (S * model.H) * (K * Si);
    const double rounding = kClosedLoopEntryUlps * kEps * (G.cwiseAbs() + HK.cwiseAbs()).norm();
    return eigenvalueAccuracy2(G - HK, rounding + gainRelativeError * HK.norm());
}

double restAccuracy(double setpoint, double angle) {
    return kSampleUlps * kEps * std::max(std::abs(setpoint), std::abs(angle));
}

double sampleAccuracy(const std::vector<double>& column) {
    double largest = 0.0;
    for (double x : column) {
        largest = std::max(largest, std::abs(x));
    }
    return kSampleUlps * kEps * largest;
}

} // namespace armtune
