#include "simulation_lanes.h"

#include "linear_substeps.h"
#include "number_format.h"
#include "simulation_limits.h"
#include "stick_slip.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace armtune {

void ResultWriter::open(SimulationResult& r, std::size_t maxSamples, std::size_t maxFine,
                        bool measures) {
    res = &r;
    auto size = [](std::vector<double>& v, std::size_t count) {
        if (v.size() < count) {
            pollSimulationCancel(); // zeroing 10^7 points takes tens of milliseconds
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
      m_lanes(count <= kLaneGroup ? kLaneGroup : kSimulationLanes), m_running(count) {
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
        m_restTheta[l] = std::numeric_limits<double>::quiet_NaN(); // no stick test yet
        plan.laws[l].start(m_lawState[l], plan.preTorque,
                           Eigen::Vector2d(plan.initialAngle, plan.initialVelocity));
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
        const ControlLaw& law = m_plan.laws[l];
        double seen = m_theta[l], omega = m_omega[l];
        if (m_plan.measures) {
            seen = measure(l, k);
            // The backward difference has no sample before t_0: there it is the initial
            // velocity, which the controller knows.
            if (m_plan.differenceVelocity && k != 0) {
                omega = (seen - m_lastMeasured[l]) / m_plan.period;
            }
            m_lastMeasured[l] = seen;
        }
        const Eigen::Vector2d x(seen, omega);
        const bool stateful = law.stateful();
        const double raw = stateful ? law.torque(k, x, m_lawState[l]) : law.torque(k, x);
        double u = raw;
        if (m_plan.limitTorque) {
            u = std::clamp(u, -m_plan.maxTorque, m_plan.maxTorque);
        }
        if (stateful) {
            law.update(m_lawState[l], x, raw, u);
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
    } else {
        advanceLinear(t, next);
    }
}

// The linear plant over one period, exact at every substep. When a fractional delay switches
// the torque inside the period: from t_k to the switch under the torque before, then from the
// switch under the new one.
void SimulationLanes::advanceLinear(double t, double next) {
    const bool split = m_plan.delayFraction != 0.0;
    const std::size_t points = split ? m_plan.points : static_cast<std::size_t>(m_plan.substeps);
    const std::size_t first = split ? m_plan.switchPoint : 0; // >= 1 when split
    const LinearSubsteps& after = split ? m_scratch.linearAfter : m_scratch.linear;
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
        double x0 = m_theta[l] - lm.theta0, x1 = m_omega[l];
        bool ok = true;
        if (first > 0) {
            ok = linearSubstepTrace(m_scratch.linearBefore, first, t, x0, x1,
                                    m_appliedBefore[l] - lm.u0, lm.theta0, offset, ft, fa, fv);
            x0 = fa[first - 1] - lm.theta0;
            x1 = fv[first - 1];
        }
        ok = linearSubstepTrace(after, points - first, t, x0, x1, m_applied[l] - lm.u0, lm.theta0,
                                offset + first, ft + first, fa + first, fv + first) &&
             ok;
        ft[points - 1] = next;
        m_theta[l] = fa[points - 1];
        m_omega[l] = fv[points - 1];
        commit(l, points, ok);
    }
}

// The slip of lane l at the start of a run of steps under `u`: its velocity's sign, or at rest
// the stick test (kept while the lane stays at rest under the same torque).
int SimulationLanes::slipAtStart(std::size_t l, double u) {
    const double w = m_omega[l];
    if (w != 0.0) {
        return w > 0.0 ? 1 : -1;
    }
    if (m_theta[l] != m_restTheta[l] || u != m_restTorque[l]) {
        m_restTheta[l] = m_theta[l];
        m_restTorque[l] = u;
        m_restSlip[l] = slipFromRest(m_theta[l], u, m_plan.arms[l], m_plan.friction);
    }
    return m_restSlip[l];
}

// `count` steps of h on every lane with Coulomb friction, under torques that stay constant
// over them: the lanes are integrated together with the friction torque against their motion
// at the start; a lane whose velocity reaches zero is taken from the step where it does by
// stepFriction() (stick_slip.h), and a stuck lane stays exactly at rest throughout.
unsigned SimulationLanes::frictionGroup(const double* applied, double h, int count,
                                        LaneTrace* out) {
    const std::size_t L = m_lanes;
    const double F = m_plan.friction;
    double effective[kSimulationLanes] = {}, startTheta[kSimulationLanes],
           startOmega[kSimulationLanes];
    int slip[kSimulationLanes] = {};
    for (std::size_t l = 0; l < L; ++l) {
        startTheta[l] = m_theta[l];
        startOmega[l] = m_omega[l];
        if (l < m_count && m_active[l]) {
            slip[l] = slipAtStart(l, applied[l]);
            effective[l] = applied[l] - F * slip[l];
        }
    }
    unsigned ok = integrateLanes(m_theta, m_omega, effective, m_plan.arms, h, count, out, L);
    const auto n = static_cast<std::size_t>(count);
    for (std::size_t l = 0; l < m_count; ++l) {
        if (!m_active[l]) {
            continue;
        }
        double* angle = out[l].angle;
        double* velocity = out[l].velocity;
        std::size_t from = n; // the first step that needs the stick-slip treatment
        if (slip[l] == 0) {
            from = 0;
        } else {
            for (std::size_t s = 0; s < n; ++s) {
                if (velocity[s] * slip[l] <= 0.0) {
                    from = s;
                    break;
                }
            }
        }
        if (from == n) {
            continue; // slipped throughout: the lanes' result stands
        }
        double theta = from == 0 ? startTheta[l] : angle[from - 1];
        double omega = from == 0 ? startOmega[l] : velocity[from - 1];
        bool inBounds = true;
        bool stuck = slip[l] == 0;
        for (std::size_t s = from; s < n; ++s) {
            if (!stuck) {
                stepFriction(theta, omega, applied[l], m_plan.arms[l], F, h);
                // Stopped and held: at rest for the rest of the run (the torque is constant).
                stuck = omega == 0.0 && slipFromRest(theta, applied[l], m_plan.arms[l], F) == 0;
                inBounds = inBounds && withinSimulationBounds(theta, omega);
            }
            angle[s] = theta;
            velocity[s] = omega;
        }
        for (std::size_t s = 0; s < from && inBounds; ++s) {
            inBounds = withinSimulationBounds(angle[s], velocity[s]);
        }
        m_theta[l] = theta;
        m_omega[l] = omega;
        ok = inBounds ? ok | (1u << l) : ok & ~(1u << l);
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
        ok &= m_plan.friction > 0.0 ? frictionGroup(applied, group.h, group.count, out)
                                    : integrateLanes(m_theta, m_omega, applied, m_plan.arms,
                                                     group.h, group.count, out, m_lanes);
        for (LaneTrace& o : out) {
            o.angle += group.count;
            o.velocity += group.count;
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
    // In the window's words (issues 11.19, 19.20), as its other warnings start ("LQR: ..."):
    // "LQR, finite horizon, on the nonlinear arm: the response diverged at t = 1.2 s ...".
    res.message = std::string(controllerWords(m_controllers[l])) + ", on the " +
                  plantWords(m_plan.plant) +
                  ": the response diverged at t = " + formatNumber(t, 6) +
                  " s (theta = " + formatNumber(m_theta[l], 6) +
                  " rad, omega = " + formatNumber(m_omega[l], 6) + " rad/s); stopped there";
    m_active[l] = false;
    m_theta[l] = m_omega[l] = m_applied[l] = m_appliedBefore[l] = 0.0; // integrates zeros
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
