#include "simulation.h"

#include "arm_model.h"
#include "number_format.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armtune {

namespace {

/// The law u(k) = uff(k) - K(k) X(k); the last entry holds for later k.
struct ControlLaw {
    std::vector<Eigen::RowVector2d> gains;
    std::vector<double> feedForward;
    double after = 0.0; ///< torque applied once k passes the table (finite horizon)
    bool finite = false;

    double torque(std::size_t k, const Eigen::Vector2d& x) const {
        if (k >= gains.size()) {
            if (finite) {
                return after;
            }
            k = gains.size() - 1;
        }
        return feedForward[k] - gains[k].dot(x);
    }
};

template <class T> const T& require(const Outcome<T>& outcome, Controller controller) {
    if (!outcome.ok()) {
        throw std::invalid_argument(std::string("simulate: controller '") + toString(controller) +
                                    "' is not available: " + outcome.error);
    }
    return *outcome.value;
}

ControlLaw lawFor(const Design& design, Controller controller) {
    ControlLaw law;
    switch (controller) {
    case Controller::None:
        law.gains = {Eigen::RowVector2d::Zero()};
        law.feedForward = {design.holdingTorque};
        break;
    case Controller::Deadbeat: {
        const DeadbeatDesign& d = require(design.deadbeat, controller);
        law.gains = {d.K};
        law.feedForward = {d.feedForward};
        break;
    }
    case Controller::Lqr: {
        const LqrDesign& d = require(design.lqr, controller);
        law.gains = {d.K};
        law.feedForward = {d.feedForward};
        break;
    }
    case Controller::LqrFinite: {
        const FiniteHorizonLqr& d = require(design.finiteLqr, controller);
        law.gains = d.gains;
        law.feedForward = d.feedForward;
        law.after = d.holdingTorque;
        law.finite = true;
        break;
    }
    }
    return law;
}

bool diverged(double theta, double omega) {
    return !(std::abs(theta) <= kDivergedAngle && std::abs(omega) <= kDivergedVelocity);
}

} // namespace

SimulationResult simulate(const DesignInput& in, const Design& design, Plant plant,
                          Controller controller) {
    SimulationResult res;
    simulate(in, design, plant, controller, res);
    return res;
}

void simulate(const DesignInput& in, const Design& design, Plant plant, Controller controller,
              SimulationResult& res) {
    const ControlLaw law = lawFor(design, controller);
    const double T = in.period;
    const auto n = static_cast<std::size_t>(std::llround(in.simulation.duration / T));
    const int substeps = in.simulation.substeps;
    const double h = T / substeps;

    // Output jumps and disturbance torques by sample index (the sampling grid, see
    // Disturbance).
    std::vector<double> jump(n + 1, 0.0);
    std::vector<double> torque;
    res.plant = plant;
    res.controller = controller;
    res.status = SimulationStatus::Completed;
    res.message.clear();
    res.disturbanceSamples.clear();
    for (std::vector<double>* v : {&res.time, &res.angle, &res.velocity, &res.torque,
                                   &res.fineTime, &res.fineAngle, &res.fineVelocity}) {
        v->clear(); // keeps the capacity
    }
    auto firstSampleAtOrAfter = [T](double t) {
        return static_cast<std::size_t>(std::max(0.0, std::ceil(t / T - 1e-9)));
    };
    for (const Disturbance& d : in.disturbances) {
        const std::size_t k = firstSampleAtOrAfter(d.time);
        res.disturbanceSamples.push_back(k);
        if (k > n) {
            continue;
        }
        if (!d.isTorque()) {
            jump[k] += disturbanceRadians(d, in.setpoint);
            continue;
        }
        if (torque.empty()) {
            torque.assign(n + 1, 0.0);
        }
        const std::size_t end = d.kind == DisturbanceKind::TorqueStep
                                    ? n + 1
                                    : std::min(n + 1, firstSampleAtOrAfter(d.time + d.width));
        for (std::size_t j = k; j < std::max(end, k + 1); ++j) {
            torque[j] += d.size;
        }
    }

    res.time.reserve(n + 1);
    res.angle.reserve(n + 1);
    res.velocity.reserve(n + 1);
    res.torque.reserve(n + 1);
    {
        const std::size_t fine = n * static_cast<std::size_t>(substeps) + 1 + in.disturbances.size();
        res.fineTime.reserve(fine);
        res.fineAngle.reserve(fine);
        res.fineVelocity.reserve(fine);
    }

    const LinearModel& lm = design.model;
    const Eigen::Matrix2d& G = design.discrete.G;
    const Eigen::Vector2d& H = design.discrete.H;
    // The linear model between samples: exact ZOH over one substep.
    const DiscreteModel sub = plant == Plant::Linear && substeps > 1 ? discretize(lm, h)
                                                                      : DiscreteModel{};
    const bool clip = in.simulation.limitTorque;
    const double umax = in.simulation.maxTorque;

    double theta = in.simulation.initialAngle;
    double omega = in.simulation.initialVelocity;
    for (std::size_t k = 0;; ++k) {
        const double t = static_cast<double>(k) * T;
        theta += jump[k];
        double u = law.torque(k, Eigen::Vector2d(theta, omega));
        if (clip) {
            u = std::clamp(u, -umax, umax);
        }
        res.time.push_back(t);
        res.angle.push_back(theta);
        res.velocity.push_back(omega);
        res.torque.push_back(u);
        // The fine trace has the pre-jump state from the last substep; a repeated time shows
        // a disturbance as a vertical jump.
        if (k == 0 || jump[k] != 0.0) {
            res.fineTime.push_back(t);
            res.fineAngle.push_back(theta);
            res.fineVelocity.push_back(omega);
        }
        if (diverged(theta, omega) || !std::isfinite(u)) {
            res.status = SimulationStatus::Diverged;
            res.message = std::string("simulate: the ") + toString(controller) + " response on the " +
                          toString(plant) + " plant diverged at t = " + formatNumber(t, 6) +
                          " s (theta = " + formatNumber(theta, 6) + " rad, omega = " +
                          formatNumber(omega, 6) + " rad/s); stopped there";
            break;
        }
        if (k == n) {
            break;
        }
        const double applied = torque.empty() ? u : u + torque[k]; // what the joint feels
        if (plant == Plant::Linear) {
            const Eigen::Vector2d x(theta - lm.theta0, omega);
            const double v = applied - lm.u0;
            Eigen::Vector2d between = x;
            for (int s = 1; s < substeps; ++s) {
                between = sub.G * between + sub.H * v;
                res.fineTime.push_back(t + s * h);
                res.fineAngle.push_back(between(0) + lm.theta0);
                res.fineVelocity.push_back(between(1));
            }
            // The samples themselves come from the full-period model, exactly.
            const Eigen::Vector2d next = G * x + H * v;
            theta = next(0) + lm.theta0;
            omega = next(1);
            res.fineTime.push_back(static_cast<double>(k + 1) * T);
            res.fineAngle.push_back(theta);
            res.fineVelocity.push_back(omega);
        } else {
            auto accel = [&](double th, double om) {
                return armAcceleration(in.arm, th, om, applied);
            };
            for (int s = 0; s < substeps; ++s) {
                const double k1t = omega, k1w = accel(theta, omega);
                const double k2t = omega + 0.5 * h * k1w,
                             k2w = accel(theta + 0.5 * h * k1t, omega + 0.5 * h * k1w);
                const double k3t = omega + 0.5 * h * k2w,
                             k3w = accel(theta + 0.5 * h * k2t, omega + 0.5 * h * k2w);
                const double k4t = omega + h * k3w, k4w = accel(theta + h * k3t, omega + h * k3w);
                theta += h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
                omega += h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
                // The last step lands exactly on t_{k+1}, so the trace stays sorted.
                res.fineTime.push_back(s + 1 == substeps ? static_cast<double>(k + 1) * T
                                                         : t + (s + 1) * h);
                res.fineAngle.push_back(theta);
                res.fineVelocity.push_back(omega);
            }
        }
    }
}

const char* toString(Plant plant) { return plant == Plant::Linear ? "linear" : "nonlinear"; }

const char* toString(Controller controller) {
    switch (controller) {
    case Controller::None:
        return "none";
    case Controller::Deadbeat:
        return "deadbeat";
    case Controller::Lqr:
        return "lqr";
    case Controller::LqrFinite:
        return "lqr-finite";
    }
    return "none";
}

Plant parsePlant(const std::string& name) {
    if (name == "linear") {
        return Plant::Linear;
    }
    if (name == "nonlinear") {
        return Plant::Nonlinear;
    }
    throw std::invalid_argument("parsePlant: unknown plant '" + name +
                                "' (valid: linear, nonlinear)");
}

Controller parseController(const std::string& name) {
    for (Controller c :
         {Controller::None, Controller::Deadbeat, Controller::Lqr, Controller::LqrFinite}) {
        if (name == toString(c)) {
            return c;
        }
    }
    throw std::invalid_argument("parseController: unknown controller '" + name +
                                "' (valid: none, deadbeat, lqr, lqr-finite)");
}

} // namespace armtune
