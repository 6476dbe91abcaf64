#include "stick_slip.h"

#include <cmath>
#include <limits>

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
    // g(tau) = slip * omega after one RK4 step of length tau is smooth in tau, > 0 just after
    // 0 and <= 0 at h: its root by the Illinois variant of regula falsi (superlinear; a few
    // steps), bisecting when the start is at rest (g(0) = 0 is no bracket) or when the
    // interpolated point stalls at an end.
    auto g = [&](double tau) {
        double th = startTheta, om = startOmega;
        rk4Step(th, om, effective, c, tau);
        return om * slip;
    };
    double lo = 0.0, hi = h, glo = startOmega * slip, ghi = g(h);
    int side = 0;
    for (int i = 0; i < 100 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * h; ++i) {
        double mid = glo > 0.0 && ghi < 0.0 ? (lo * ghi - hi * glo) / (ghi - glo) : 0.5 * (lo + hi);
        if (!(mid > lo && mid < hi)) {
            mid = 0.5 * (lo + hi);
        }
        const double gm = g(mid);
        if (gm > 0.0) {
            lo = mid;
            glo = gm;
            if (side == -1) {
                ghi *= 0.5; // the same end twice: halve the other's weight (Illinois)
            }
            side = -1;
        } else {
            hi = mid;
            ghi = gm;
            if (gm == 0.0) {
                break;
            }
            if (side == 1) {
                glo *= 0.5;
            }
            side = 1;
        }
    }
    double om = startOmega;
    theta = startTheta;
    rk4Step(theta, om, effective, c, hi);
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

void stepFriction(double& theta, double& omega, double u, const ArmCoefficients& c, double friction,
                  double h) {
    const int slip = omega > 0.0 ? 1 : omega < 0.0 ? -1 : slipFromRest(theta, u, c, friction);
    if (slip == 0) {
        return; // stuck: exactly at rest
    }
    const double startTheta = theta, startOmega = omega;
    rk4Step(theta, omega, u - friction * slip, c, h);
    if (omega * slip <= 0.0) {
        theta = startTheta;
        omega = startOmega;
        stopOrReverse(theta, omega, u, slip, c, friction, h);
    }
}

} // namespace armtune
