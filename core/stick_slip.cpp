#include "stick_slip.h"

#include <cmath>

namespace armtune {

int slipFromRest(double theta, double u, const ArmCoefficients& c, double friction) {
    const double net = u - c.a / c.c2 * std::sin(theta); // the torque beyond gravity's
    if (std::abs(net) <= friction) {
        return 0;
    }
    return net > 0.0 ? 1 : -1;
}

void rk4Step(double& theta, double& omega, double effective, const ArmCoefficients& c, double h) {
    auto accel = [&c, effective](double th, double om) {
        return c.c2 * (effective - c.b * om) - c.a * std::sin(th);
    };
    const double k1t = omega, k1w = accel(theta, omega);
    const double k2t = omega + 0.5 * h * k1w, k2w = accel(theta + 0.5 * h * k1t, k2t);
    const double k3t = omega + 0.5 * h * k2w, k3w = accel(theta + 0.5 * h * k2t, k3t);
    const double k4t = omega + h * k3w, k4w = accel(theta + h * k3t, k4t);
    theta += h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
    omega += h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
}

void stopOrReverse(double& theta, double& omega, double u, int slip, const ArmCoefficients& c,
                   double friction, double h) {
    const double startTheta = theta, startOmega = omega;
    const double effective = u - friction * slip;
    // omega(tau) of one RK4 step of length tau is smooth in tau; its sign changes in (0, h].
    double lo = 0.0, hi = h;
    double stopTheta = theta;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) {
            break;
        }
        double th = startTheta, om = startOmega;
        rk4Step(th, om, effective, c, mid);
        if (om * slip > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    double om = startOmega;
    stopTheta = startTheta;
    rk4Step(stopTheta, om, effective, c, hi);
    theta = stopTheta;
    omega = 0.0;
    const double rest = h - hi;
    const int next = slipFromRest(theta, u, c, friction);
    if (next == 0 || rest <= 0.0) {
        return; // sticks (or the step is over)
    }
    rk4Step(theta, omega, u - friction * next, c, rest);
    if (omega * next < 0.0) {
        omega = 0.0; // a second reversal within the remainder of one step: at rest
    }
}

} // namespace armtune
