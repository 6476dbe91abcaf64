#include "simulation_lanes.h"

#include "linear_substeps.h"
#include "number_format.h"
#include "simulation_limits.h"
#include "stick_slip.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace armtune {

void ResultWriter::open(SimulationResult& r, std::size_t maxSamples, std::size_t maxFine,
                        bool measures) {
    res = &r;
    auto size = [](std::vector<double>& v, std::size_t count) {
        if (v.size() < count) {
            v.resize(count);
        }
        return v.data();
    };
    time = size(r.time, maxSamples);
    angle = size(r.angle, maxSamples);
    velocity = size(r.velocity, maxSamples);
    torque = size(r.torque, maxSamples);
    fineTime = size(r.fineTime, maxFine);
    fineAngle = size(r.fineAngle, maxFine);
    fineVelocity = size(r.fineVelocity, maxFine);
    if (measures) {
        measured = size(r.measuredAngle, maxSamples);
    } else {
        r.measuredAngle.clear();
        measured = nullptr;
    }
}

void ResultWriter::close() {
    for (std::vector<double>* v : {&res->time, &res->angle, &res->velocity, &res->torque}) {
        v->resize(samples);
    }
    if (measured) {
        res->measuredAngle.resize(samples);
    }
    for (std::vector<double>* v : {&res->fineTime, &res->fineAngle, &res->fineVelocity}) {
        v->resize(fine);
    }
}

SimulationLanes::SimulationLanes(const SimulationPlan& plan, SimulationScratch& scratch,
                                 const Controller* controllers, SimulationResult* const* results,
                                 std::size_t count)
    : m_plan(plan), m_scratch(scratch), m_controllers(controllers), m_count(count),
      m_running(count) {
    for (std::size_t l = 0; l < count; ++l) {
        SimulationResult& res = *results[l];
        res.plant = plan.plant;
        res.controller = controllers[l];
        res.status = SimulationStatus::Completed;
        res.message.clear();
        res.disturbanceSamples = scratch.disturbances.samples;
        m_writers[l].open(res, plan.samples + 1, plan.finePoints, plan.measures);
    }
    for (std::size_t l = 0; l < count; ++l) {
        m_theta[l] = plan.initialAngle;
        m_omega[l] = plan.initialVelocity;
        m_active[l] = true;
    }
}

// The angle the controller sees at t_k: the encoder's count below the true angle, and noise.
double SimulationLanes::measure(std::size_t l, std::size_t k) {
    double theta = m_theta[l];
    if (m_plan.quantum > 0.0) {
        theta = m_plan.quantum * std::floor(theta / m_plan.quantum);
    }
    if (m_plan.noise) {
        theta += m_plan.noise[k];
    }
    return theta;
}

void SimulationLanes::sample(std::size_t k) {
    const double t = static_cast<double>(k) * m_plan.period;
    const double jump = m_scratch.disturbances.jump[k];
    const std::vector<double>& torque = m_scratch.disturbances.torque;
    const std::size_t m = m_plan.delaySamples;
    for (std::size_t l = 0; l < m_count; ++l) {
        if (!m_active[l]) {
            continue;
        }
        m_theta[l] += jump;
        double u = 0.0, seen = m_theta[l];
        if (!m_plan.measures) {
            u = m_plan.laws[l].torque(k, Eigen::Vector2d(m_theta[l], m_omega[l]));
        } else {
            seen = measure(l, k);
            // The backward difference has no sample before t_0: there it is the initial
            // velocity, which the controller knows.
            const double omega = !m_plan.differenceVelocity || k == 0
                                     ? m_omega[l]
                                     : (seen - m_lastMeasured[l]) / m_plan.period;
            m_lastMeasured[l] = seen;
            u = m_plan.laws[l].torque(k, Eigen::Vector2d(seen, omega));
        }
        if (m_plan.limitTorque) {
            u = std::clamp(u, -m_plan.maxTorque, m_plan.maxTorque);
        }
        m_writers[l].sample(t, m_theta[l], m_omega[l], u, seen);
        // The fine trace has the pre-jump state from the last substep; a repeated time shows a
        // disturbance as a vertical jump.
        if (k == 0 || jump != 0.0) {
            m_writers[l].finePoint(t, m_theta[l], m_omega[l]);
        }
        if (!withinSimulationBounds(m_theta[l], m_omega[l]) || !std::isfinite(u)) {
            stop(l, t);
            continue;
        }
        double acting = u; // the command that acts after the delay's switch
        double before = u;
        if (m > 0 || m_plan.delayFraction > 0.0) {
            double* history = m_commands[l];
            history[k & 7u] = u;
            acting = k >= m ? history[(k - m) & 7u] : m_plan.preTorque;
            before = k >= m + 1 ? history[(k - m - 1) & 7u] : m_plan.preTorque;
        }
        m_applied[l] = torque.empty() ? acting : acting + torque[k]; // what the joint feels
        m_appliedBefore[l] = torque.empty() ? before : before + torque[k];
    }
}

void SimulationLanes::advance(std::size_t k) {
    // The last substep lands exactly on t_{k+1}, so the trace stays sorted.
    const double t = static_cast<double>(k) * m_plan.period;
    const double next = static_cast<double>(k + 1) * m_plan.period;
    if (m_plan.plant == Plant::Nonlinear) {
        advanceNonlinear(t, next);
    } else if (m_plan.delayFraction == 0.0) {
        advanceLinear(t, next);
    } else {
        advanceLinearSplit(t, next);
    }
}

void SimulationLanes::advanceLinear(double t, double next) {
    const auto points = static_cast<std::size_t>(m_plan.substeps);
    const LinearModel& lm = m_plan.model;
    const double* offset = m_scratch.offsets.data() + 1;
    for (std::size_t l = 0; l < m_count; ++l) {
        if (!m_active[l]) {
            continue;
        }
        ResultWriter& w = m_writers[l];
        const double x0 = m_theta[l] - lm.theta0, x1 = m_omega[l];
        const double v = m_applied[l] - lm.u0;
        double* fa = w.fineAngle + w.fine;
        double* fv = w.fineVelocity + w.fine;
        const bool ok = linearSubstepTrace(m_scratch.linear, points, t, x0, x1, v, lm.theta0,
                                           offset, w.fineTime + w.fine, fa, fv);
        w.fineTime[w.fine + points - 1] = next;
        m_theta[l] = fa[points - 1];
        m_omega[l] = fv[points - 1];
        commit(l, points, ok);
    }
}

// The linear plant over a period in which a fractional delay switches the torque: exact from
// t_k to the switch under the torque before, then from the switch under the new one.
void SimulationLanes::advanceLinearSplit(double t, double next) {
    const std::size_t points = m_plan.points, first = m_plan.switchPoint;
    const LinearModel& lm = m_plan.model;
    const double* offset = m_scratch.offsets.data() + 1;
    for (std::size_t l = 0; l < m_count; ++l) {
        if (!m_active[l]) {
            continue;
        }
        ResultWriter& w = m_writers[l];
        double* ft = w.fineTime + w.fine;
        double* fa = w.fineAngle + w.fine;
        double* fv = w.fineVelocity + w.fine;
        bool ok =
            linearSubstepTrace(m_scratch.linearBefore, first, t, m_theta[l] - lm.theta0, m_omega[l],
                               m_appliedBefore[l] - lm.u0, lm.theta0, offset, ft, fa, fv);
        const double x0 = fa[first - 1] - lm.theta0, x1 = fv[first - 1];
        ok = linearSubstepTrace(m_scratch.linearAfter, points - first, t, x0, x1,
                                m_applied[l] - lm.u0, lm.theta0, offset + first, ft + first,
                                fa + first, fv + first) &&
             ok;
        ft[points - 1] = next;
        m_theta[l] = fa[points - 1];
        m_omega[l] = fv[points - 1];
        commit(l, points, ok);
    }
}

// One step of h on every lane with Coulomb friction: the lanes that slip are integrated
// together with the friction torque against their motion, then any lane whose velocity
// reached zero is cut at that instant and sticks or reverses (stick_slip.h).
unsigned SimulationLanes::frictionStep(const double* applied, double h, LaneTrace* out) {
    constexpr std::size_t L = kSimulationLanes;
    const double F = m_plan.friction;
    const ArmCoefficients& c = m_plan.arm;
    double effective[L] = {}, startTheta[L], startOmega[L];
    int slip[L] = {};
    for (std::size_t l = 0; l < L; ++l) {
        startTheta[l] = m_theta[l];
        startOmega[l] = m_omega[l];
        if (l < m_count && m_active[l]) {
            const double w = m_omega[l];
            slip[l] = w > 0.0 ? 1 : w < 0.0 ? -1 : slipFromRest(m_theta[l], applied[l], c, F);
            effective[l] = applied[l] - F * slip[l];
        }
    }
    integrateLanes(m_theta, m_omega, effective, c, h, 1, out);
    unsigned ok = 0;
    for (std::size_t l = 0; l < L; ++l) {
        if (l >= m_count || !m_active[l]) {
            ok |= 1u << l;
            continue;
        }
        if (slip[l] == 0) { // stuck: exactly at rest
            m_theta[l] = startTheta[l];
            m_omega[l] = 0.0;
        } else if (m_omega[l] * slip[l] <= 0.0) { // the velocity reached zero within the step
            m_theta[l] = startTheta[l];
            m_omega[l] = startOmega[l];
            stopOrReverse(m_theta[l], m_omega[l], applied[l], slip[l], c, F, h);
        }
        out[l].angle[0] = m_theta[l];
        out[l].velocity[0] = m_omega[l];
        ok |= withinSimulationBounds(m_theta[l], m_omega[l]) ? 1u << l : 0u;
    }
    return ok;
}

void SimulationLanes::advanceNonlinear(double t, double next) {
    const std::size_t points = m_plan.points;
    // Classical RK4 on all lanes at once; the states after each substep are written straight
    // into the fine traces, lane by lane.
    LaneTrace out[kSimulationLanes];
    double* discard = m_scratch.discard.data();
    for (std::size_t l = 0; l < kSimulationLanes; ++l) {
        const bool writes = l < m_count && m_active[l];
        out[l].angle = writes ? m_writers[l].fineAngle + m_writers[l].fine : discard;
        out[l].velocity = writes ? m_writers[l].fineVelocity + m_writers[l].fine : discard;
    }
    unsigned ok = ~0u;
    for (std::size_t g = 0; g < m_plan.groupCount; ++g) {
        const StepGroup& group = m_plan.groups[g];
        const double* applied = group.before ? m_appliedBefore : m_applied;
        for (int s = 0; s < group.count;) {
            const int steps = m_plan.friction > 0.0 ? 1 : group.count;
            ok &= m_plan.friction > 0.0
                      ? frictionStep(applied, group.h, out)
                      : integrateLanes(m_theta, m_omega, applied, m_plan.arm, group.h, steps, out);
            for (LaneTrace& o : out) {
                o.angle += steps;
                o.velocity += steps;
            }
            s += steps;
        }
    }
    const double* offset = m_scratch.offsets.data();
    for (std::size_t l = 0; l < m_count; ++l) {
        if (!m_active[l]) {
            continue;
        }
        double* ft = m_writers[l].fineTime + m_writers[l].fine;
        for (std::size_t s = 0; s + 1 < points; ++s) {
            ft[s] = t + offset[s + 1];
        }
        ft[points - 1] = next;
        commit(l, points, (ok >> l) & 1u);
    }
}

void SimulationLanes::stop(std::size_t l, double t) {
    SimulationResult& res = *m_writers[l].res;
    res.status = SimulationStatus::Diverged;
    res.message = std::string("simulate: the ") + toString(m_controllers[l]) + " response on the " +
                  toString(m_plan.plant) + " plant diverged at t = " + formatNumber(t, 6) +
                  " s (theta = " + formatNumber(m_theta[l], 6) +
                  " rad, omega = " + formatNumber(m_omega[l], 6) + " rad/s); stopped there";
    m_active[l] = false;
    m_theta[l] = m_omega[l] = m_applied[l] = 0.0;
    --m_running;
}

// Lane l has written `points` fine points past its writer's `fine` (the substeps of one
// sample): keep them, or, when the state left the bounds between samples, keep those before
// and stop the lane there, so that nothing outside the bounds (or infinite) is ever in a trace.
void SimulationLanes::commit(std::size_t l, std::size_t points, bool allInBounds) {
    ResultWriter& w = m_writers[l];
    if (allInBounds) {
        w.fine += points;
        return;
    }
    const double* fa = w.fineAngle + w.fine;
    const double* fv = w.fineVelocity + w.fine;
    std::size_t i = 0;
    while (withinSimulationBounds(fa[i], fv[i])) {
        ++i;
    }
    m_theta[l] = fa[i];
    m_omega[l] = fv[i];
    stop(l, w.fineTime[w.fine + i]);
    w.fine += i;
}

void SimulationLanes::close() {
    for (std::size_t l = 0; l < m_count; ++l) {
        m_writers[l].close();
    }
}

} // namespace armtune
