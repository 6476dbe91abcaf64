#include "design.h"

#include "validation.h"

#include <stdexcept>

namespace armtune {

namespace {
template <class T, class F> Outcome<T> attempt(F&& f) {
    Outcome<T> out;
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
    return d;
}

} // namespace armtune
