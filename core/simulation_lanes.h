#pragma once

#include "arm_model.h"
#include "control_law.h"
#include "lane_integrator.h"
#include "simulation.h"

#include <cstddef>

/// @file
/// The responses simulateTogether() steps together, one a lane: their states, where they
/// write, and the steps of a sample (the controller at t_k, then the plant's substeps to
/// t_{k+1}).

namespace armtune {

/// A run of equal integration steps within a sampling period, under one torque: the one
/// commanded for this period, or (before a fractional delay's switch) the one before it.
struct StepGroup {
    double h = 0.0;      ///< step length in s
    int count = 0;       ///< steps
    bool before = false; ///< under the torque before the delay's switch
};

/// What the steps of one simulateTogether() call read, fixed for the call.
struct SimulationPlan {
    Plant plant = Plant::Linear;
    std::size_t samples = 0;          ///< n = round(duration / T), the last sample index
    int substeps = 1;                 ///< RK4 steps (nonlinear) or trace points (linear) a sample
    double period = 0.0;              ///< T in s
    double substep = 0.0;             ///< h = T / substeps in s
    bool limitTorque = false;         ///< clip every torque to |u| <= maxTorque
    double maxTorque = 0.0;           ///< N m
    double initialAngle = 0.0;        ///< rad
    double initialVelocity = 0.0;     ///< rad/s
    std::size_t finePoints = 0;       ///< the most fine-trace points a response can have
    const ControlLaw* laws = nullptr; ///< one a lane
    LinearModel model;                ///< the linear plant (its operating point theta0, u0)
    ArmCoefficients arms[kSimulationLanes]; ///< the nonlinear plant: each lane's real arm
    double friction = 0.0;                  ///< F in N m, on the nonlinear plant
    /// The computation delay: m whole periods and a fraction f in s (0 <= f < T), so that the
    /// torque commanded at t_k acts over [t_{k+m} + f, t_{k+m+1} + f).
    std::size_t delaySamples = 0;
    double delayFraction = 0.0;
    double preTorque = 0.0; ///< the joint's torque before the first command arrives, N m
    /// The steps of one sampling period: groups[0 ... groupCount) with `points` steps in all;
    /// the first `switchPoint` of them end at or before the delay's switch.
    StepGroup groups[4];
    std::size_t groupCount = 0;
    std::size_t points = 0;
    std::size_t switchPoint = 0;
    double quantum = 0.0;            ///< the encoder's count in rad; 0 = an ideal angle
    const double* noise = nullptr;   ///< the angle noise at each sample, or nullptr
    bool differenceVelocity = false; ///< the controller's omega is the measured angle's difference
    bool measures = false;           ///< the sensor is not ideal: record the measured angle
};

/// Where one response writes: its arrays sized for the longest run, filled by index and cut
/// to length by close() (growing a vector writes zeros only into elements it did not have).
struct ResultWriter {
    SimulationResult* res = nullptr;
    double *time = nullptr, *angle = nullptr, *velocity = nullptr, *torque = nullptr;
    double *fineTime = nullptr, *fineAngle = nullptr, *fineVelocity = nullptr;
    double* measured = nullptr;        ///< when the plan measures
    std::size_t samples = 0, fine = 0; ///< how many samples and fine points are written

    /// Makes the arrays of `r` at least maxSamples and maxFine long (keeping their capacity).
    void open(SimulationResult& r, std::size_t maxSamples, std::size_t maxFine, bool measures);
    /// Writes the next sample.
    void sample(double t, double theta, double omega, double u, double thetaMeasured) {
        if (measured) {
            measured[samples] = thetaMeasured;
        }
        time[samples] = t;
        angle[samples] = theta;
        velocity[samples] = omega;
        torque[samples] = u;
        ++samples;
    }
    /// Writes the next point of the fine trace.
    void finePoint(double t, double theta, double omega) {
        fineTime[fine] = t;
        fineAngle[fine] = theta;
        fineVelocity[fine] = omega;
        ++fine;
    }
    /// Cuts the arrays to what was written.
    void close();
};

/// Up to kSimulationLanes responses on one plant, stepped together. A lane that stopped (or
/// is not used) integrates zeros and writes nothing.
class SimulationLanes {
public:
    /// Opens results[l] for controllers[l], l < count <= kSimulationLanes, each lane at the
    /// initial state. `scratch` holds the disturbances of the plan; its substep buffers must
    /// be filled for the plan before the first advance(). All must outlive the lanes.
    SimulationLanes(const SimulationPlan& plan, SimulationScratch& scratch,
                    const Controller* controllers, SimulationResult* const* results,
                    std::size_t count);

    /// How many lanes still run.
    std::size_t running() const { return m_running; }
    /// Sample k, at t_k = k T: each running lane's output jump, torque, sample and bounds.
    void sample(std::size_t k);
    /// The plant's substeps over [t_k, t_{k+1}] into the fine traces; a lane whose state
    /// leaves the bounds stops at the first state outside.
    void advance(std::size_t k);
    /// Cuts every result to what was written.
    void close();

private:
    double measure(std::size_t l, std::size_t k);
    void advanceLinear(double t, double next);
    void advanceNonlinear(double t, double next);
    int slipAtStart(std::size_t l, double u);
    unsigned frictionGroup(const double* applied, double h, int count, LaneTrace* out);
    void stop(std::size_t l, double t);
    void commit(std::size_t l, std::size_t points, bool allInBounds);

    const SimulationPlan& m_plan;
    SimulationScratch& m_scratch;
    const Controller* m_controllers;
    std::size_t m_count;
    std::size_t m_lanes; ///< integrated: one group of lanes when the responses fit in one
    std::size_t m_running;
    ResultWriter m_writers[kSimulationLanes];
    double m_theta[kSimulationLanes] = {};
    double m_omega[kSimulationLanes] = {};
    double m_applied[kSimulationLanes] = {};       ///< the torque the joint feels, N m
    double m_appliedBefore[kSimulationLanes] = {}; ///< ...before the delay's switch
    double m_commands[kSimulationLanes][8] = {};   ///< u(k) by k mod 8, for the delay
    double m_lastMeasured[kSimulationLanes] = {};  ///< theta_m(k - 1)
    LawState m_lawState[kSimulationLanes];         ///< what each lane's law carries
    /// The last stick test of a lane at rest: its angle and torque, and the outcome.
    double m_restTheta[kSimulationLanes] = {};
    double m_restTorque[kSimulationLanes] = {};
    int m_restSlip[kSimulationLanes] = {};
    bool m_active[kSimulationLanes] = {};
};

} // namespace armtune
