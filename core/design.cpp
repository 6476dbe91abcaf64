#include "design.h"

#include "validation.h"

#include <stdexcept>

namespace armtune {

namespace {
template <class T, class F> Outcome<T> attempt(F&& f, bool on = true) {
    Outcome<T> out;
    if (!on) {
        out.off = true;
        return out;
    }
    try {
        out.value = f();
    } catch (const std::exception& e) {
        out.error = e.what();
    }
    return out;
}
} // namespace

Design computeDesign(const DesignInput& in) {
    requireValid(in, "computeDesign");
    return computeValidDesign(in);
}

Design computeValidDesign(const DesignInput& in) {
    Design d;
    d.operatingPoint = in.operatingPoint();
    d.model = linearize(in.arm, d.operatingPoint);
    d.discrete = discretize(d.model, in.period);
    d.holdingTorque = holdingTorque(in.arm, d.model, in.setpoint, in.holdingTorque);
    d.deadbeat = attempt<DeadbeatDesign>(
        [&] { return designDeadbeat(d.model, d.discrete, in.setpoint, d.holdingTorque); });
    d.lqr = attempt<LqrDesign>(
        [&] { return designLqr(d.discrete, in.q1, in.q2, in.r, in.setpoint, d.holdingTorque); });
    d.finiteLqr = attempt<FiniteHorizonLqr>([&] {
        return designFiniteHorizonLqr(d.discrete, in.q1, in.q2, in.r, in.horizon, in.setpoint,
                                      d.holdingTorque);
    });
    const ControllerOptions& c = in.controllers;
    const double delay = in.sensor.delay;
    d.deadbeatDelay = attempt<AugmentedDesign>(
        [&] {
            if (!d.deadbeat.ok()) { // singular sampling: the augmented model is not controllable
                throw std::runtime_error(d.deadbeat.error);
            }
            return designDelayDeadbeat(d.model, d.discrete, delay, in.setpoint, d.holdingTorque);
        },
        c.compensateDelay);
    d.lqrDelay = attempt<AugmentedDesign>(
        [&] {
            return designDelayLqr(d.model, d.discrete, delay, in.q1, in.q2, in.r, in.setpoint,
                                  d.holdingTorque);
        },
        c.compensateDelay);
    d.lqi = attempt<AugmentedDesign>(
        [&] {
            if (!d.lqr.ok()) { // the LQR is the integral law's reference loop
                throw std::runtime_error(d.lqr.error);
            }
            AugmentedDesign lqi =
                designLqi(d.discrete, in.q1, in.q2, c.qi, in.r, in.setpoint, d.holdingTorque);
            lqi.feedForward = d.lqr.value->feedForward; // its reference loop's constant
            return lqi;
        },
        c.lqi);
    d.scheduled = attempt<GainSchedule>([&] { return designSchedule(in); }, c.scheduled);
    d.minTime = attempt<MinTimeDesign>(
        [&] {
            if (!in.simulation.limitTorque) {
                throw std::runtime_error("the minimum-time law needs the torque limit: give "
                                         "--umax NM (in the window: Limit the torque)");
            }
            if (!d.lqr.ok()) { // the LQR holds the setpoint once it is reached
                throw std::runtime_error(d.lqr.error);
            }
            MinTimeDesign m;
            m.problem = {d.model, d.discrete, in.setpoint, d.holdingTorque,
                         in.simulation.maxTorque};
            m.plan = solveMinTime(m.problem, Eigen::Vector2d(in.simulation.initialAngle,
                                                             in.simulation.initialVelocity));
            m.hold = *d.lqr.value;
            return m;
        },
        c.minTime);
    return d;
}

} // namespace armtune
