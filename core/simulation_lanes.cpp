#include "simulation_lanes.h"

#include "linear_substeps.h"
#include "number_format.h"
#include "simulation_limits.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace armtune {

void ResultWriter::open(SimulationResult& r, std::size_t maxSamples, std::size_t maxFine) {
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
}

void ResultWriter::close() {
    for (std::vector<double>* v : {&res->time, &res->angle, &res->velocity, &res->torque}) {
        v->resize(samples);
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
        m_writers[l].open(res, plan.samples + 1, plan.finePoints);
    }
    for (std::size_t l = 0; l < count; ++l) {
        m_theta[l] = plan.initialAngle;
        m_omega[l] = plan.initialVelocity;
        m_active[l] = true;
    }
}

void SimulationLanes::sample(std::size_t k) {
    const double t = static_cast<double>(k) * m_plan.period;
    const double jump = m_scratch.disturbances.jump[k];
    const std::vector<double>& torque = m_scratch.disturbances.torque;
    for (std::size_t l = 0; l < m_count; ++l) {
        if (!m_active[l]) {
            continue;
        }
        m_theta[l] += jump;
        double u = m_plan.laws[l].torque(k, Eigen::Vector2d(m_theta[l], m_omega[l]));
        if (m_plan.limitTorque) {
            u = std::clamp(u, -m_plan.maxTorque, m_plan.maxTorque);
        }
        m_writers[l].sample(t, m_theta[l], m_omega[l], u);
        // The fine trace has the pre-jump state from the last substep; a repeated time shows a
        // disturbance as a vertical jump.
        if (k == 0 || jump != 0.0) {
            m_writers[l].finePoint(t, m_theta[l], m_omega[l]);
        }
        if (!withinSimulationBounds(m_theta[l], m_omega[l]) || !std::isfinite(u)) {
            stop(l, t);
            continue;
        }
        m_applied[l] = torque.empty() ? u : u + torque[k]; // what the joint feels
    }
}

void SimulationLanes::advance(std::size_t k) {
    // The last substep lands exactly on t_{k+1}, so the trace stays sorted.
    const double t = static_cast<double>(k) * m_plan.period;
    const double next = static_cast<double>(k + 1) * m_plan.period;
    if (m_plan.plant == Plant::Linear) {
        advanceLinear(t, next);
    } else {
        advanceNonlinear(t, next);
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

void SimulationLanes::advanceNonlinear(double t, double next) {
    const auto points = static_cast<std::size_t>(m_plan.substeps);
    // Classical RK4 on all lanes at once; the states after each substep are written straight
    // into the fine traces, lane by lane.
    LaneTrace out[kSimulationLanes];
    double* discard = m_scratch.discard.data();
    for (std::size_t l = 0; l < kSimulationLanes; ++l) {
        const bool writes = l < m_count && m_active[l];
        out[l].angle = writes ? m_writers[l].fineAngle + m_writers[l].fine : discard;
        out[l].velocity = writes ? m_writers[l].fineVelocity + m_writers[l].fine : discard;
    }
    const unsigned ok = integrateLanes(m_theta, m_omega, m_applied, m_plan.arm, m_plan.substep,
                                       m_plan.substeps, out);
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
