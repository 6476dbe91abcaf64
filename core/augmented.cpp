#include "augmented.h"

#include "number_format.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace armtune {

namespace {

std::string sizeOf(Eigen::Index rows, Eigen::Index cols) {
    return std::to_string(rows) + " x " + std::to_string(cols);
}

/// The size n of `model`, which must have a square Phi of at least 2 x 2 and Gamma to match.
Eigen::Index requireModel(const char* function, const AugmentedModel& model) {
    const Eigen::Index n = model.Phi.rows();
    if (n < 2 || model.Phi.cols() != n || model.Gamma.size() != n) {
        throw std::invalid_argument(std::string(function) +
                                    ": the model must have a square Phi of at least 2 x 2 and a "
                                    "Gamma to match (got Phi " +
                                    sizeOf(n, model.Phi.cols()) + ", Gamma " +
                                    std::to_string(model.Gamma.size()) + ")");
    }
    return n;
}

} // namespace

AugmentedModel integralAugmented(const AugmentedModel& model) {
    const Eigen::Index n = requireModel("integral action", model);
    if (model.integratorStates != 0) {
        throw std::invalid_argument("integral action: the model has an integrator already");
    }
    if (!(std::isfinite(model.period) && model.period > 0.0)) {
        throw std::invalid_argument("integral action: the period must be positive (got " +
                                    formatNumber(model.period) + ")");
    }
    AugmentedModel out = model;
    out.Phi = Eigen::MatrixXd::Zero(n + 1, n + 1);
    out.Phi.topLeftCorner(n, n) = model.Phi;
    out.Phi(n, 0) = model.period; // xi(k+1) = xi(k) + T (theta(k) - theta_r)
    out.Phi(n, n) = 1.0;
    out.Gamma = Eigen::VectorXd::Zero(n + 1);
    out.Gamma.head(n) = model.Gamma;
    out.integratorStates = 1;
    return out;
}

Eigen::MatrixXd augmentedWeights(const AugmentedModel& model, double q1, double q2, double qi) {
    const Eigen::Index n = requireModel("augmented weights", model);
    for (const double q : {q1, q2, qi}) {
        if (!(std::isfinite(q) && q >= 0.0)) {
            throw std::invalid_argument("augmented weights: q1, q2 and qi must be >= 0 (got " +
                                        formatNumber(q1) + ", " + formatNumber(q2) + ", " +
                                        formatNumber(qi) + ")");
        }
    }
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
    Q(0, 0) = q1;
    Q(1, 1) = q2;
    if (model.integratorStates > 0) {
        Q(n - 1, n - 1) = qi;
    }
    return Q;
}

void requireLaw(const DynamicLaw& law) {
    const Eigen::Index nc = law.Kc.size();
    if (nc > kMaxLawStates) {
        throw std::invalid_argument("dynamic law: Kc must have 0 to " +
                                    std::to_string(kMaxLawStates) + " entries (got " +
                                    std::to_string(nc) + ")");
    }
    if (law.Ac.rows() != nc || law.Ac.cols() != nc) {
        throw std::invalid_argument("dynamic law: Ac must be " + sizeOf(nc, nc) + " (got " +
                                    sizeOf(law.Ac.rows(), law.Ac.cols()) + ")");
    }
    if (law.Bx.rows() != nc || law.Bx.cols() != 2) {
        throw std::invalid_argument("dynamic law: Bx must be " + sizeOf(nc, 2) + " (got " +
                                    sizeOf(law.Bx.rows(), law.Bx.cols()) + ")");
    }
    if (law.Bu.size() != nc) {
        throw std::invalid_argument("dynamic law: Bu must have " + std::to_string(nc) +
                                    " entries (got " + std::to_string(law.Bu.size()) + ")");
    }
    if (!law.Kx.allFinite() || !law.Kc.allFinite() || !law.Ac.allFinite() || !law.Bx.allFinite() ||
        !law.Bu.allFinite()) {
        throw std::invalid_argument("dynamic law: Kx, Kc, Ac, Bx and Bu must be finite");
    }
}

DynamicLaw staticLaw(const Eigen::RowVector2d& K) {
    DynamicLaw law;
    law.Kx = K;
    law.Kc = Eigen::RowVectorXd(0);
    law.Ac = Eigen::MatrixXd(0, 0);
    law.Bx = Eigen::MatrixXd(0, 2);
    law.Bu = Eigen::VectorXd(0);
    return law;
}

DynamicLaw augmentedLaw(const AugmentedModel& model, const Eigen::RowVectorXd& K) {
    const Eigen::Index n = requireModel("augmented law", model);
    if (K.size() != n) {
        throw std::invalid_argument("augmented law: K must have " + std::to_string(n) +
                                    " entries, one per state of the model (got " +
                                    std::to_string(K.size()) + ")");
    }
    const Eigen::Index nc = n - 2;
    DynamicLaw law;
    law.Kx = K.head<2>();
    law.Kc = K.tail(nc);
    law.Ac = model.Phi.bottomRightCorner(nc, nc);
    law.Bx = model.Phi.bottomLeftCorner(nc, 2);
    law.Bu = model.Gamma.tail(nc);
    requireLaw(law);
    return law;
}

DynamicLaw delayCompensationLaw(const Eigen::RowVectorXd& Kaug) {
    const Eigen::Index p = Kaug.size() - 2;
    if (p < 1 || p > 4) {
        throw std::invalid_argument("delay compensation: K_aug must have 3 to 6 entries "
                                    "(2 + p, p = 1 ... 4 delayed torques; got " +
                                    std::to_string(Kaug.size()) + ")");
    }
    DynamicLaw law;
    law.Kx = Kaug.head<2>();
    law.Kc = Kaug.tail(p);
    law.Ac = Eigen::MatrixXd::Zero(p, p);
    law.Ac.diagonal(-1).setOnes(); // u(k-i) becomes u(k-i-1)
    law.Bx = Eigen::MatrixXd::Zero(p, 2);
    law.Bu = Eigen::VectorXd::Unit(p, 0); // u(k) becomes u(k-1)
    requireLaw(law);
    return law;
}

DynamicLaw integralLaw(const Eigen::RowVectorXd& Kaug, double period) {
    if (Kaug.size() != 3) {
        throw std::invalid_argument("integral action: K_aug must have 3 entries (K1, K2, Ki; "
                                    "got " +
                                    std::to_string(Kaug.size()) + ")");
    }
    if (!(std::isfinite(period) && period > 0.0)) {
        throw std::invalid_argument("integral action: the period must be positive (got " +
                                    formatNumber(period) + ")");
    }
    DynamicLaw law;
    law.Kx = Kaug.head<2>();
    law.Kc = Kaug.tail(1);
    law.Ac = Eigen::MatrixXd::Ones(1, 1);
    law.Bx = Eigen::MatrixXd::Zero(1, 2);
    law.Bx(0, 0) = period;
    law.Bu = Eigen::VectorXd::Zero(1);
    requireLaw(law);
    return law;
}

} // namespace armtune
