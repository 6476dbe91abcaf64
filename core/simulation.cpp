#include "simulation.h"

#include "arm_model.h"
#include "number_format.h"
#include "lane_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armtune {

namespace {

/// The law u(k) = uff(k) - K(k) X(k): a table (the finite horizon's, not copied) or one gain.
struct ControlLaw {
    const Eigen::RowVector2d* gains = nullptr;
    const double* feedForward = nullptr;
    std::size_t size = 0;
    Eigen::RowVector2d gain = Eigen::RowVector2d::Zero(); ///< a constant law's gain
    double constant = 0.0;                                ///< and its feed-forward
    double after = 0.0; ///< torque applied once k passes the table (finite horizon)
    bool table = false;

    double torque(std::size_t k, const Eigen::Vector2d& x) const {
        if (!table) {
            return constant - gain.dot(x);
        }
        if (k >= size) {
            return after;
        }
        return feedForward[k] - gains[k].dot(x);
    }
};

ControlLaw lawFor(const Design& design, Controller controller) {
    const std::string unavailable = controllerUnavailable(design, controller);
    if (!unavailable.empty()) {
        throw std::invalid_argument(unavailable);
    }
    ControlLaw law;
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
        break;
    }
    }
    return law;
}

bool diverged(double theta, double omega) { return !withinLaneBounds(theta, omega); }

/// Output jumps (rad) and disturbance torques (N m) by sample index k = 0 ... n (the sampling
/// grid, see Disturbance). Kept per thread so a recompute allocates nothing.
struct DisturbanceGrid {
    std::vector<double> jump;
    std::vector<double> torque; ///< empty when no torque disturbance acts
};

const DisturbanceGrid& disturbanceGrid(const DesignInput& in, std::size_t n,
                                       std::vector<std::size_t>& samples) {
    thread_local DisturbanceGrid grid;
    const double T = in.period;
    grid.jump.assign(n + 1, 0.0);
    grid.torque.clear();
    samples.clear();
    auto firstSampleAtOrAfter = [T](double t) {
        return static_cast<std::size_t>(std::max(0.0, std::ceil(t / T - 1e-9)));
    };
    for (const Disturbance& d : in.disturbances) {
        const std::size_t k = firstSampleAtOrAfter(d.time);
        samples.push_back(k);
        if (k > n) {
            continue;
        }
        if (!d.isTorque()) {
            grid.jump[k] += disturbanceRadians(d, in.setpoint);
            continue;
        }
        if (grid.torque.empty()) {
            grid.torque.assign(n + 1, 0.0);
        }
        const std::size_t end = d.kind == DisturbanceKind::TorqueStep
                                    ? n + 1
                                    : std::min(n + 1, firstSampleAtOrAfter(d.time + d.width));
        for (std::size_t j = k; j < std::max(end, k + 1); ++j) {
            grid.torque[j] += d.size;
        }
    }
    return grid;
}

/// Where one response writes: its arrays sized for the longest run, filled by index and cut
/// to length at the end (growing a vector writes zeros only into elements it did not have).
struct Writer {
    SimulationResult* res = nullptr;
    double *time = nullptr, *angle = nullptr, *velocity = nullptr, *torque = nullptr;
    double *fineTime = nullptr, *fineAngle = nullptr, *fineVelocity = nullptr;
    std::size_t samples = 0, fine = 0;

    void open(SimulationResult& r, std::size_t maxSamples, std::size_t maxFine) {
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
    void sample(double t, double theta, double omega, double u) {
        time[samples] = t;
        angle[samples] = theta;
        velocity[samples] = omega;
        torque[samples] = u;
        ++samples;
    }
    void finePoint(double t, double theta, double omega) {
        fineTime[fine] = t;
        fineAngle[fine] = theta;
        fineVelocity[fine] = omega;
        ++fine;
    }
    void close() {
        for (std::vector<double>* v : {&res->time, &res->angle, &res->velocity, &res->torque}) {
            v->resize(samples);
        }
        for (std::vector<double>* v : {&res->fineTime, &res->fineAngle, &res->fineVelocity}) {
            v->resize(fine);
        }
    }
};

/// The linear model's rows over one sample: x(t_k + (i + 1) h) = Gi x + Hi v.
struct LinearRows {
    const double *g00, *g01, *h0, *g10, *g11, *h1;
};

// The loops of one sample's substeps, as functions so the compiler may take the restrict
// qualifiers (and vectorize). They return whether every point is withinLaneBounds().
bool linearBlock(std::size_t points, double t, double x0, double x1, double v, double theta0,
                 const double* __restrict offset, const LinearRows& r, double* __restrict ft,
                 double* __restrict fa, double* __restrict fv) {
    const double *__restrict g00 = r.g00, *__restrict g01 = r.g01, *__restrict h0 = r.h0;
    const double *__restrict g10 = r.g10, *__restrict g11 = r.g11, *__restrict h1 = r.h1;
    double outside = 0.0; // a count, so the loop vectorizes
    for (std::size_t i = 0; i < points; ++i) {
        ft[i] = t + offset[i];
        const double angle = g00[i] * x0 + g01[i] * x1 + h0[i] * v + theta0;
        const double velocity = g10[i] * x0 + g11[i] * x1 + h1[i] * v;
        fa[i] = angle;
        fv[i] = velocity;
        outside += withinLaneBounds(angle, velocity) ? 0.0 : 1.0;
    }
    return outside == 0.0;
}

} // namespace

std::string controllerUnavailable(const Design& design, Controller controller) {
    const std::string* error = nullptr;
    switch (controller) {
    case Controller::None:
        return {};
    case Controller::Deadbeat:
        error = &design.deadbeat.error;
        break;
    case Controller::Lqr:
        error = &design.lqr.error;
        break;
    case Controller::LqrFinite:
        error = &design.finiteLqr.error;
        break;
    }
    if (!error || error->empty()) {
        return {};
    }
    return std::string("simulate: controller '") + toString(controller) +
           "' is not available: " + *error;
}

SimulationResult simulate(const DesignInput& in, const Design& design, Plant plant,
                          Controller controller) {
    SimulationResult res;
    simulate(in, design, plant, controller, res);
    return res;
}

void simulate(const DesignInput& in, const Design& design, Plant plant, Controller controller,
              SimulationResult& res) {
    SimulationResult* out[] = {&res};
    simulateTogether(in, design, plant, &controller, out, 1);
}

void simulateTogether(const DesignInput& in, const Design& design, Plant plant,
                      const Controller* controllers, SimulationResult* const* results,
                      std::size_t count) {
    constexpr std::size_t L = kLanes;
    if (count > L) {
        throw std::invalid_argument("simulateTogether: at most " + std::to_string(L) +
                                    " responses at once, not " + std::to_string(count));
    }
    ControlLaw laws[L];
    for (std::size_t l = 0; l < count; ++l) {
        laws[l] = lawFor(design, controllers[l]); // throws before anything is written
    }
    const double T = in.period;
    const auto n = static_cast<std::size_t>(std::llround(in.simulation.duration / T));
    const int substeps = in.simulation.substeps;
    const double h = T / substeps;
    const bool clip = in.simulation.limitTorque;
    const double umax = in.simulation.maxTorque;

    std::vector<std::size_t> disturbanceSamples;
    const DisturbanceGrid& grid = disturbanceGrid(in, n, disturbanceSamples);
    const std::vector<double>& jump = grid.jump;
    const std::vector<double>& torque = grid.torque;

    Writer w[L];
    const std::size_t maxFine = n * static_cast<std::size_t>(substeps) + 1 + in.disturbances.size();
    for (std::size_t l = 0; l < count; ++l) {
        SimulationResult& res = *results[l];
        res.plant = plant;
        res.controller = controllers[l];
        res.status = SimulationStatus::Completed;
        res.message.clear();
        res.disturbanceSamples = disturbanceSamples;
        w[l].open(res, n + 1, maxFine);
    }

    const LinearModel& lm = design.model;
    const Eigen::Matrix2d& G = design.discrete.G;
    const Eigen::Vector2d& H = design.discrete.H;
    // The linear model over [t_k, t_{k+1}]: x(t_k + (i + 1) h) = Gi x(t_k) + Hi v(k) for
    // i = 0 ... substeps - 1, by rows (g00[i] ... h1[i]): powers of the exact ZOH over one
    // substep, and the full-period G, H last so the samples themselves are exact. Independent
    // of each other, so the substeps of a sample are no chain of dependent products.
    thread_local std::vector<double> g00, g01, h0, g10, g11, h1;
    if (plant == Plant::Linear) {
        const auto points = static_cast<std::size_t>(substeps);
        for (std::vector<double>* v : {&g00, &g01, &h0, &g10, &g11, &h1}) {
            v->resize(points);
        }
        const DiscreteModel sub = substeps > 1 ? discretize(lm, h) : DiscreteModel{};
        Eigen::Matrix2d Gi = sub.G;
        Eigen::Vector2d Hi = sub.H;
        for (std::size_t i = 0; i < points; ++i) {
            if (i + 1 == points) {
                Gi = G;
                Hi = H;
            } else if (i > 0) {
                Hi = sub.G * Hi + sub.H;
                Gi = sub.G * Gi;
            }
            g00[i] = Gi(0, 0);
            g01[i] = Gi(0, 1);
            h0[i] = Hi(0);
            g10[i] = Gi(1, 0);
            g11[i] = Gi(1, 1);
            h1[i] = Hi(1);
        }
    }
    const LinearRows rows{g00.data(), g01.data(), h0.data(), g10.data(), g11.data(), h1.data()};
    // eq. (1) as armAcceleration(): theta'' = c2 (u - b omega) - a sin(theta).
    const ArmCoefficients arm{3.0 / (in.arm.mass * in.arm.length * in.arm.length),
                              1.5 * in.arm.gravity / in.arm.length, in.arm.damping};
    // Where the lanes without a response write.
    thread_local std::vector<double> discard;
    if (plant == Plant::Nonlinear) {
        discard.resize(static_cast<std::size_t>(substeps));
    }

    // Lane state; a lane that stopped (or is not used) integrates zeros and writes nothing.
    double theta[L] = {}, omega[L] = {}, applied[L] = {};
    bool active[L] = {};
    std::size_t running = count;
    for (std::size_t l = 0; l < count; ++l) {
        theta[l] = in.simulation.initialAngle;
        omega[l] = in.simulation.initialVelocity;
        active[l] = true;
    }
    // Ends lane l at time t: the state left the bounds (or the torque is not finite).
    auto stop = [&](std::size_t l, double t) {
        SimulationResult& res = *results[l];
        res.status = SimulationStatus::Diverged;
        res.message = std::string("simulate: the ") + toString(controllers[l]) +
                      " response on the " + toString(plant) + " plant diverged at t = " +
                      formatNumber(t, 6) + " s (theta = " + formatNumber(theta[l], 6) +
                      " rad, omega = " + formatNumber(omega[l], 6) + " rad/s); stopped there";
        active[l] = false;
        theta[l] = omega[l] = applied[l] = 0.0;
        --running;
    };
    // Lane l has written `count` fine points past w[l].fine (the substeps of one sample): keep
    // them, or, when the state left the bounds between samples, keep those before and stop
    // the lane there, so nothing outside the bounds (or infinite) is ever in a trace.
    auto commit = [&](std::size_t l, std::size_t points, bool allInBounds) {
        if (allInBounds) {
            w[l].fine += points;
            return;
        }
        const double* fa = w[l].fineAngle + w[l].fine;
        const double* fv = w[l].fineVelocity + w[l].fine;
        std::size_t i = 0;
        while (!diverged(fa[i], fv[i])) {
            ++i;
        }
        theta[l] = fa[i];
        omega[l] = fv[i];
        stop(l, w[l].fineTime[w[l].fine + i]);
        w[l].fine += i;
    };
    // Offsets of the substeps from t_k: s h, s = 0 ... substeps (the last is not used: the
    // sample time is k T itself).
    thread_local std::vector<double> offset;
    offset.resize(static_cast<std::size_t>(substeps) + 1);
    for (std::size_t s = 0; s < offset.size(); ++s) {
        offset[s] = static_cast<double>(s) * h;
    }
    const auto points = static_cast<std::size_t>(substeps);
    for (std::size_t k = 0;; ++k) {
        const double t = static_cast<double>(k) * T;
        for (std::size_t l = 0; l < count; ++l) {
            if (!active[l]) {
                continue;
            }
            theta[l] += jump[k];
            double u = laws[l].torque(k, Eigen::Vector2d(theta[l], omega[l]));
            if (clip) {
                u = std::clamp(u, -umax, umax);
            }
            w[l].sample(t, theta[l], omega[l], u);
            // The fine trace has the pre-jump state from the last substep; a repeated time
            // shows a disturbance as a vertical jump.
            if (k == 0 || jump[k] != 0.0) {
                w[l].finePoint(t, theta[l], omega[l]);
            }
            if (diverged(theta[l], omega[l]) || !std::isfinite(u)) {
                stop(l, t);
                continue;
            }
            applied[l] = torque.empty() ? u : u + torque[k]; // what the joint feels
        }
        if (k == n || running == 0) {
            break;
        }
        // The substeps of [t_k, t_{k+1}]; the last lands exactly on t_{k+1}, so the trace stays
        // sorted.
        const double next = static_cast<double>(k + 1) * T;
        if (plant == Plant::Linear) {
            for (std::size_t l = 0; l < count; ++l) {
                if (!active[l]) {
                    continue;
                }
                const double x0 = theta[l] - lm.theta0, x1 = omega[l];
                const double v = applied[l] - lm.u0;
                double* fa = w[l].fineAngle + w[l].fine;
                double* fv = w[l].fineVelocity + w[l].fine;
                const bool ok = linearBlock(points, t, x0, x1, v, lm.theta0, offset.data() + 1,
                                            rows, w[l].fineTime + w[l].fine, fa, fv);
                w[l].fineTime[w[l].fine + points - 1] = next;
                theta[l] = fa[points - 1];
                omega[l] = fv[points - 1];
                commit(l, points, ok);
            }
            continue;
        }
        // Classical RK4 on all lanes at once; the states after each substep come back in
        // stepTheta/stepOmega, lane by lane.
        LaneTrace out[L];
        for (std::size_t l = 0; l < L; ++l) {
            const bool writes = l < count && active[l];
            out[l].angle = writes ? w[l].fineAngle + w[l].fine : discard.data();
            out[l].velocity = writes ? w[l].fineVelocity + w[l].fine : discard.data();
        }
        const unsigned ok = integrateLanes(theta, omega, applied, arm, h, substeps, out);
        for (std::size_t l = 0; l < count; ++l) {
            if (!active[l]) {
                continue;
            }
            double* ft = w[l].fineTime + w[l].fine;
            for (std::size_t s = 0; s + 1 < points; ++s) {
                ft[s] = t + offset[s + 1];
            }
            ft[points - 1] = next;
            commit(l, points, (ok >> l) & 1u);
        }
    }
    for (std::size_t l = 0; l < count; ++l) {
        w[l].close();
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
