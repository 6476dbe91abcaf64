#include "arm_model.h"

#include "number_format.h"
#include <cmath>
#include <stdexcept>

#include <string>

namespace armtune {

namespace {
void require(bool ok, const char* what, double value) {
    if (!ok) {
        throw std::invalid_argument(std::string("linearize: ") + what + " (got " +
                                    formatNumber(value) + ")");
    }
}
} // namespace

LinearModel linearize(const ArmParameters& arm, double theta0) {
    require(std::isfinite(arm.mass) && arm.mass > 0.0, "mass must be positive", arm.mass);
    require(std::isfinite(arm.length) && arm.length > 0.0, "length must be positive", arm.length);
    require(std::isfinite(arm.gravity) && arm.gravity >= 0.0, "gravity must be >= 0", arm.gravity);
    require(std::isfinite(arm.damping) && arm.damping >= 0.0, "damping must be >= 0", arm.damping);
    require(std::isfinite(arm.payload) && arm.payload >= 0.0, "payload must be >= 0", arm.payload);
    require(std::isfinite(theta0), "theta0 must be finite", theta0);

    LinearModel m;
    m.C2 = inverseInertia(arm);
    m.C1 = gravityCoefficient(arm) * std::cos(theta0);
    m.D = m.C2 * arm.damping;
    m.theta0 = theta0;
    m.u0 = gravityTorque(arm, theta0);
    return m;
}

double holdingTorque(const ArmParameters& arm, const LinearModel& model, double setpoint,
                     HoldingTorque kind) {
    if (kind == HoldingTorque::RealArm) {
        return gravityTorque(arm, setpoint);
    }
    return model.u0 + model.C1 / model.C2 * (setpoint - model.theta0);
}

} // namespace armtune
