#include "min_time_study.h"

#include "design.h"
#include "number_format.h"
#include "simulation.h"

#include <cmath>
#include <stdexcept>

namespace armtune {

MinTimeProblem minTimeProblem(const DesignInput& input, double umax) {
    // Only the model, its sampling and the holding torque are needed: the design without the
    // controllers beyond the paper (no least-N search, no schedule) and a horizon of 1.
    const Design d = computeDesign(onlyController(input, Controller::None));
    MinTimeProblem p;
    p.model = d.model;
    p.discrete = d.discrete;
    p.setpoint = input.setpoint;
    p.holdingTorque = d.holdingTorque;
    p.umax = umax;
    return p;
}

Eigen::Vector2d minTimeStart(const DesignInput& input) {
    return {input.simulation.initialAngle, input.simulation.initialVelocity};
}

namespace {

MinTimeStudy studyProblem(const DesignInput& input, const MinTimeProblem& p, bool nonlinear) {
    MinTimeStudy s;
    s.umax = p.umax;
    s.holdingTorque = p.holdingTorque;
    s.period = p.discrete.period;
    const Eigen::Vector2d x0 = minTimeStart(input);
    try {
        s.linear = solveMinTime(p, x0);
    } catch (const std::runtime_error& e) {
        s.error = e.what();
        return s;
    }
    if (nonlinear) {
        s.nonlinear =
            refineMinTimeNonlinear(p, input.arm, input.simulation.substeps, x0, *s.linear);
    }
    return s;
}

} // namespace

MinTimeStudy studyMinTime(const DesignInput& input, double umax, bool nonlinear) {
    return studyProblem(input, minTimeProblem(input, umax), nonlinear);
}

std::vector<MinTimeLimitRow> minTimeLimitSweep(const DesignInput& input, const GridSpec& limits,
                                               bool nonlinear) {
    if (limits.count < 1 || limits.count > kMaxMinTimeLimits) {
        throw std::invalid_argument("--umax: COUNT must be in [1, " +
                                    std::to_string(kMaxMinTimeLimits) + "] (got " +
                                    std::to_string(limits.count) + ")");
    }
    if (!(limits.from > 0.0 && limits.to > 0.0 && std::isfinite(limits.from) &&
          std::isfinite(limits.to))) {
        throw std::invalid_argument("--umax: the limits must be positive N m (got " +
                                    formatNumber(limits.from) + ":" + formatNumber(limits.to) +
                                    ")");
    }
    MinTimeProblem p = minTimeProblem(input, limits.from);
    std::vector<MinTimeLimitRow> rows;
    rows.reserve(static_cast<std::size_t>(limits.count));
    for (int i = 0; i < limits.count; ++i) {
        p.umax = limits.at(i);
        const MinTimeStudy s = studyProblem(input, p, nonlinear);
        MinTimeLimitRow r;
        r.umax = p.umax;
        r.reachable = s.linear.has_value();
        if (s.linear) {
            r.samples = s.linear->samples;
            r.time = s.linear->time;
        } else {
            r.message = s.error;
        }
        if (s.nonlinear) {
            r.nonlinearConverged = s.nonlinear->converged;
            if (s.nonlinear->converged) {
                r.nonlinearSamples = s.nonlinear->samples;
                r.nonlinearTime = s.nonlinear->time;
            } else {
                r.message = s.nonlinear->message;
            }
        }
        rows.push_back(std::move(r));
    }
    return rows;
}

} // namespace armtune
