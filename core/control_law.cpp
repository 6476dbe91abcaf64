#include "control_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armtune {

namespace {

/// u^ of the reference loop at X^.
double referenceTorqueAt(const ControlLaw& law, const double* reference) {
    const double u = law.referenceConstant - law.referenceGain(0) * reference[0] -
                     law.referenceGain(1) * reference[1];
    return std::clamp(u, -law.referenceLimit, law.referenceLimit);
}

} // namespace

void ControlLaw::start(LawState& s, double preTorque, const Eigen::Vector2d& x0) const {
    for (double& m : s.memory) {
        m = preTorque;
    }
    s.integral = 0.0;
    s.reference[0] = x0(0);
    s.reference[1] = x0(1);
    s.referenceTorque = kind == LawKind::Integral ? referenceTorqueAt(*this, s.reference) : 0.0;
    s.remaining = minTime ? minTime->plan.samples : 0;
    s.replans = 0;
    if (minTime) { // the design's plan from the initial state, which the controller knows
        s.sequence = minTime->plan.torque;
        s.predicted[0] = x0(0);
        s.predicted[1] = x0(1);
        s.next = 0;
    } else {
        s.sequence.clear();
    }
}

double ControlLaw::minTimeTorque(const Eigen::Vector2d& x, LawState& s) const {
    if (s.remaining > 0) {
        // Where the plan said the arm would be (to 1e-9 rad and rad/s, the plan's own end-point
        // accuracy): its next torque is the re-solved sequence's first, no LP needed.
        if (s.next < s.sequence.size() && std::abs(x(0) - s.predicted[0]) <= 1e-9 &&
            std::abs(x(1) - s.predicted[1]) <= 1e-9) {
            return s.sequence[s.next];
        }
        // Elsewhere, the samples that remain from where the arm is: a disturbance or a model
        // mismatch is corrected, not replayed.
        s.next = 0;
        if (!solveFixedHorizon(minTime->problem, x, s.remaining, s.sequence)) {
            const int tooFew = s.remaining;
            s.remaining = 0; // unreachable from here, or too many plans broken: the LQR
            if (s.replans < kMinTimeReplans) {
                ++s.replans;
                try { // pushed out of reach of the remaining samples: the fewest from here
                    const MinTimeSequence again =
                        solveMinTime(minTime->problem, x, kMinTimeMaxSamples, tooFew + 1);
                    s.sequence = again.torque;
                    s.remaining = again.samples;
                } catch (const std::exception&) {
                }
            }
        }
        if (s.remaining > 0 && !s.sequence.empty()) {
            return s.sequence.front(); // s.next = 0
        }
        s.remaining = 0;
    }
    return minTime->hold.feedForward - minTime->hold.K.dot(x);
}

void ControlLaw::update(LawState& s, const Eigen::Vector2d& x, double raw, double applied) const {
    if (kind == LawKind::MinTime) {
        if (s.remaining > 0) {
            --s.remaining;
            // The linear model's next state under the torque applied (the plan's prediction).
            const MinTimeProblem& p = minTime->problem;
            const Eigen::Vector2d deviation(x(0) - p.model.theta0, x(1));
            const Eigen::Vector2d next =
                p.discrete.G * deviation + p.discrete.H * (applied - p.model.u0);
            s.predicted[0] = next(0) + p.model.theta0;
            s.predicted[1] = next(1);
            ++s.next;
        }
        return;
    }
    if (kind == LawKind::Memory) {
        for (int j = memory - 1; j > 0; --j) {
            s.memory[j] = s.memory[j - 1];
        }
        s.memory[0] = applied;
    } else if (kind == LawKind::Integral) {
        const Eigen::Vector2d deviation(s.reference[0] - theta0, s.reference[1]);
        const Eigen::Vector2d next = G * deviation + H * (s.referenceTorque - u0);
        const double step = period * (x(0) - s.reference[0]);
        s.reference[0] = next(0) + theta0;
        s.reference[1] = next(1);
        s.referenceTorque = referenceTorqueAt(*this, s.reference);
        // Conditional integration: while the command is clipped, the integrator holds when its
        // step would push the law's torque further past the limit (docs/method.md section 11).
        const double push = -integralGain * step;
        const bool clipped = raw != applied;
        if (antiWindup && clipped &&
            ((raw > applied && push > 0.0) || (raw < applied && push < 0.0))) {
            return;
        }
        s.integral += step;
    }
}

ControlLaw controlLaw(const DesignInput& input, const Design& design, Controller controller) {
    const std::string unavailable = controllerUnavailable(design, controller);
    if (!unavailable.empty()) {
        throw std::invalid_argument(unavailable);
    }
    ControlLaw law;
    auto augmented = [&law](const AugmentedDesign& d, LawKind kind) {
        law.kind = kind;
        law.gain = d.stateGain();
        law.constant = d.feedForward;
        law.memory = d.memory;
        for (int j = 0; j < d.memory && j < kMaxLawMemory; ++j) {
            law.memoryGain[j] = d.K(2 + j);
        }
    };
    switch (controller) {
    case Controller::None:
        law.constant = design.holdingTorque;
        break;
    case Controller::Deadbeat: {
        const DeadbeatDesign& d = *design.deadbeat.value;
        law.gain = d.K;
        law.constant = d.feedForward;
        break;
    }
    case Controller::Lqr: {
        const LqrDesign& d = *design.lqr.value;
        law.gain = d.K;
        law.constant = d.feedForward;
        break;
    }
    case Controller::LqrFinite: {
        const FiniteHorizonLqr& d = *design.finiteLqr.value;
        law.gains = d.gains.data();
        law.feedForward = d.feedForward.data();
        law.size = d.gains.size();
        law.after = d.holdingTorque;
        law.table = true;
        law.kind = LawKind::Table;
        break;
    }
    case Controller::DeadbeatDelay:
        augmented(*design.deadbeatDelay.value, LawKind::Memory);
        break;
    case Controller::LqrDelay:
        augmented(*design.lqrDelay.value, LawKind::Memory);
        break;
    case Controller::Lqi: {
        const AugmentedDesign& d = *design.lqi.value;
        law.kind = LawKind::Integral;
        law.gain = d.stateGain();
        law.constant = d.feedForward;
        law.integralGain = d.K(2);
        law.setpoint = input.setpoint;
        law.period = input.period;
        law.antiWindup = input.controllers.antiWindup == AntiWindup::Conditional;
        const LqrDesign& reference = *design.lqr.value; // designLqi needs the LQR
        law.referenceGain = reference.K;
        law.referenceConstant = reference.feedForward;
        law.referenceLimit = input.simulation.limitTorque ? input.simulation.maxTorque : HUGE_VAL;
        law.G = design.discrete.G;
        law.H = design.discrete.H;
        law.theta0 = design.model.theta0;
        law.u0 = design.model.u0;
        break;
    }
    case Controller::Scheduled:
        law.kind = LawKind::Scheduled;
        law.schedule = &*design.scheduled.value;
        break;
    case Controller::MinTime:
        law.kind = LawKind::MinTime;
        law.minTime = &*design.minTime.value;
        break;
    }
    return law;
}

} // namespace armtune
