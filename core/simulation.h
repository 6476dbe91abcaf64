#pragma once

#include "design.h"
#include "design_input.h"
#include "disturbance_grid.h"
#include "linear_substeps.h"
#include "simulation_limits.h"

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

/// @file
/// Closed-loop (and open-loop) responses under zero-order hold: the controller measures
/// X(k) = (theta, omega) at t_k = k T and holds u(k) until t_{k+1}.

namespace armtune {

/// What the controller acts on.
enum class Plant {
    Linear,    ///< the sampled linear model X(k+1) = G X(k) + H v(k) (exact at the samples).
    Nonlinear, ///< eq. (1) integrated by RK4 with SimulationOptions::substeps steps a sample.
};

template <> struct EnumNames<Plant> {
    static constexpr std::array<const char*, 2> names{"linear", "nonlinear"};
};

/// Which law computes u(k).
enum class Controller {
    None,      ///< a step torque u = u_ss: the paper's "uncontrolled" arm (Fig. 3-a, 4-a).
    Deadbeat,  ///< u = R - K X (eq. 14), Fig. 3-b, 4-b.
    Lqr,       ///< steady-state LQR u = u_ff - K X, Fig. 3-c, 4-c.
    LqrFinite, ///< finite-horizon LQR u = u_ff(k) - K(k) X for k < N, u = u_ss after.
    // Beyond the paper (docs/method.md section 11), each designed when its switch is on:
    DeadbeatDelay, ///< the deadbeat on the delay-augmented model (compensateDelay)
    LqrDelay,      ///< the LQR on the delay-augmented model (compensateDelay)
    Lqi,           ///< the LQR with integral action (lqi)
    MinTime,       ///< the minimum-time law under the torque limit, then the LQR (minTime)
    Scheduled,     ///< the LQR scheduled along the move (scheduled)
};

template <> struct EnumNames<Controller> {
    static constexpr std::array<const char*, 9> names{"none",       "deadbeat",       "lqr",
                                                      "lqr-finite", "deadbeat-delay", "lqr-delay",
                                                      "lqi",        "min-time",       "scheduled"};
};

/// How a simulation ended.
enum class SimulationStatus {
    Completed,
    Diverged, ///< the state left |theta| <= kDivergedAngle or |omega| <= kDivergedVelocity
              ///< (checked at every substep), or the torque was not finite.
};

/// One response. Arrays at the samples hold k = 0 ... n (n = round(duration / T)); torque(k) is
/// the (possibly clipped) torque held over [t_k, t_{k+1}); the last one is what the law would
/// apply next. angle(k) is measured after any disturbance applied at t_k.
struct SimulationResult {
    Plant plant = Plant::Linear;
    Controller controller = Controller::None;
    std::vector<double> time;     ///< t_k in s
    std::vector<double> angle;    ///< theta(t_k) in rad
    std::vector<double> velocity; ///< omega(t_k) in rad/s
    /// u(k) in N m, commanded at t_k; it acts over [t_k, t_{k+1}), or from t_k + delay with a
    /// computation delay (SensorOptions::delay). Torque disturbances are not included.
    std::vector<double> torque;
    /// theta_m(k), the angle the controller measured at t_k (encoder, noise); empty when the
    /// sensor and timing are ideal (SensorOptions::ideal()), where it is angle itself.
    std::vector<double> measuredAngle;
    /// The motion between samples, at every substep (SimulationOptions::substeps a sample):
    /// the RK4 steps of the nonlinear arm, the exact ZOH solution of the linear model. A time
    /// repeats where an output jump happens (before and after).
    std::vector<double> fineTime, fineAngle, fineVelocity;
    /// Sample index at which each DesignInput::disturbances entry was applied (same order).
    std::vector<std::size_t> disturbanceSamples;
    SimulationStatus status = SimulationStatus::Completed;
    std::string message; ///< why it stopped, when status != Completed
};

/// The buffers a simulation fills anew at every call and keeps for the next: with the same
/// scratch (and results) a recompute of the same size allocates nothing. Owned by the caller;
/// a call writes it throughout, so one scratch serves one thread at a time.
struct SimulationScratch {
    DisturbanceGrid disturbances; ///< the disturbances by sample
    LinearSubsteps linear;        ///< the linear plant between samples
    /// With a fractional delay: the linear plant from t_k to the points up to the switch, and
    /// from the switch to the points after it.
    LinearSubsteps linearBefore, linearAfter;
    /// The times of the points of a period from t_k: s h, s = 0 ... substeps, and the delay's
    /// switch among them when it falls between two.
    std::vector<double> offsets;
    std::vector<double> noise;   ///< the angle noise at each sample
    std::vector<double> discard; ///< where the nonlinear lanes without a response write
};

/// The samples after t = 0 of a response of `input`: round(duration / T).
inline std::size_t responseSamples(const DesignInput& input) {
    return static_cast<std::size_t>(std::llround(input.simulation.duration / input.period));
}

/// The simulated span n T in s, where n = responseSamples(input): what a complete response
/// covers (one that diverged stops earlier).
inline double simulatedSpan(const DesignInput& input) {
    return static_cast<double>(responseSamples(input)) * input.period;
}

/// Raised by a simulation that was asked to stop (SimulationCancelScope).
class SimulationCancelled : public std::runtime_error {
public:
    SimulationCancelled() : std::runtime_error("the computation was stopped") {}
};

/// How often a simulation looks whether it must stop, in samples (at the paper's N = 90,
/// once; at the limit of 10^6 samples, every 2 to 4 ms).
inline constexpr std::size_t kCancelPollSamples = 4096;

/// Stopping the simulations of one thread (the window's evaluation when the window closes,
/// issue 17): while a scope lives, every simulation on its thread looks at `stop` every
/// kCancelPollSamples samples and throws SimulationCancelled once it is raised, leaving its
/// results half-written (whoever stops a computation drops its whole result). Scopes nest;
/// without one nothing is polled.
class SimulationCancelScope {
public:
    explicit SimulationCancelScope(const std::atomic<bool>* stop);
    ~SimulationCancelScope();
    SimulationCancelScope(const SimulationCancelScope&) = delete;
    SimulationCancelScope& operator=(const SimulationCancelScope&) = delete;

private:
    const std::atomic<bool>* m_outer;
};

/// Throws SimulationCancelled when this thread's SimulationCancelScope has its flag raised
/// (the simulations call it every kCancelPollSamples samples and between the allocations of
/// their arrays, which at 10^6 samples take most of a second).
void pollSimulationCancel();

/// Simulates `controller` on `plant` for `input` with the controllers of `design`
/// (computeDesign(input)). Throws std::invalid_argument when the chosen controller could not be
/// designed (its message is included). A diverging response stops early with status Diverged.
SimulationResult simulate(const DesignInput& input, const Design& design, Plant plant,
                          Controller controller);

/// The same, into `result`, whose arrays keep their capacity: a recompute of the same size
/// with the same `scratch` allocates nothing (and touches no fresh memory pages).
void simulate(const DesignInput& input, const Design& design, Plant plant, Controller controller,
              SimulationResult& result, SimulationScratch& scratch);

/// Up to kSimulationLanes controllers on one plant, integrated together (the nonlinear arm's
/// sines are taken for all of them at once, see integrateLanes()): results[i] receives
/// controllers[i], equal bit for bit to simulate() of that controller alone. Throws like
/// simulate() (before writing anything) when a controller is not available.
void simulateTogether(const DesignInput& input, const Design& design, Plant plant,
                      const Controller* controllers, SimulationResult* const* results,
                      std::size_t count, SimulationScratch& scratch);

/// simulateTogether() on the nonlinear plant with each response on its own real arm:
/// results[i] receives controllers[i] on the real arm arms[i], equal bit for bit to
/// simulateTogether() of `input` with that real arm (realArmParameters(input) == arms[i]).
/// Friction, the sensor and the timing are `input`'s for every response.
void simulateOnArms(const DesignInput& input, const Design& design, const Controller* controllers,
                    const ArmParameters* arms, SimulationResult* const* results, std::size_t count,
                    SimulationScratch& scratch);

/// `controller` of up to kSimulationLanes designs of one model (the same arm, operating point,
/// period and holding torque: designs that differ in their weights only), integrated together:
/// results[i] receives designs[i]'s response, equal bit for bit to simulate() with designs[i]
/// and an input that differs from `input` in those weights only. Throws std::invalid_argument
/// when the designs' sampled models differ, or like simulate().
void simulateDesigns(const DesignInput& input, const Design* const* designs, Plant plant,
                     Controller controller, SimulationResult* const* results, std::size_t count,
                     SimulationScratch& scratch);

/// Why `controller` cannot be simulated with `design` ("LQR is not available: " and its
/// design's error, or "... is off (turn it on with --lqi)"), or "" when it can.
std::string controllerUnavailable(const Design& design, Controller controller);
/// Why `controller` could not be designed in `design` (its Outcome's error), "" when it was,
/// needs no design (None) or is off.
const std::string& designError(const Design& design, Controller controller);
/// True when `controller` is beyond the paper and its switch is off in the design's input.
bool controllerOff(const Design& design, Controller controller);
/// The command-line switch that turns `controller` on ("--lqi"), "" for the paper's.
const char* controllerSwitchFlag(Controller controller);
/// `input` to design and study `controller` alone, as the tuner, the explorer and the
/// minimum-time study do many times: of the controllers beyond the paper only its own switch
/// on (none for the paper's), and a horizon of 1 unless it is the finite-horizon LQR's.
DesignInput onlyController(const DesignInput& input, Controller controller);

const char* toString(Plant plant);           ///< "linear", "nonlinear"
const char* toString(Controller controller); ///< "none", "deadbeat", "lqr", "lqr-finite"
/// The controller as the window names it, for messages: "Uncontrolled", "Time-optimal
/// (deadbeat)", "LQR", "LQR, finite horizon" (issue 19.20).
const char* controllerWords(Controller controller);
/// The plant in words: "linear model", "nonlinear arm".
const char* plantWords(Plant plant);
/// Parse the names above; throw std::invalid_argument naming the value and the valid names.
Plant parsePlant(const std::string& name);
Controller parseController(const std::string& name);

} // namespace armtune
