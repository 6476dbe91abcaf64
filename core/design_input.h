#pragma once

#include "enum_names.h"
#include "requirement.h"

#include <string>
#include <vector>

/// @file
/// The one value that describes a design: arm, operating point, sampling, weights, setpoint,
/// simulation options and disturbances. Undo, settings, design files and tests all handle this
/// struct. SI units throughout (kg, m, s, rad, N m); degrees appear only in user-facing labels.

namespace armtune {

/// Physical data of the one-link arm of eq. (1), with a point mass m_p at the tip:
///   u = (m/3 + m_p) l^2 theta'' + (m/2 + m_p) g l sin(theta) + b theta'.
/// The damping b and the payload m_p are extensions of the paper (which has b = m_p = 0).
struct ArmParameters {
    double mass = 1.0 / 9.81; ///< m in kg, (0, inf); the paper uses m = 1/g so that m g = 1 N.
    double length = 0.3;      ///< l in m, (0, inf).
    double gravity = 9.81;    ///< g in m/s^2, [0, inf).
    double damping = 0.0;     ///< b in N m s/rad, [0, inf); a viscous joint torque b theta'.
    double payload = 0.0;     ///< m_p in kg, [0, inf): a point mass at the tip.
};

/// Where the model is linearized.
enum class Linearization {
    AtSetpoint, ///< theta_0 = theta_r, as in the paper's example (the default).
    AtTheta0,   ///< theta_0 = DesignInput::theta0, a fixed operating point.
};

template <> struct EnumNames<Linearization> {
    static constexpr std::array<const char*, 2> names{"setpoint", "theta0"};
};

/// Which steady-state torque the tracking laws feed forward (docs/method.md section 3).
enum class HoldingTorque {
    LinearModel, ///< u_ss = u_0 + (C1/C2)(theta_r - theta_0): holds theta_r on the linear model.
    RealArm,     ///< u_ss = (1/2) m g l sin(theta_r): holds theta_r on the nonlinear arm.
};

template <> struct EnumNames<HoldingTorque> {
    static constexpr std::array<const char*, 2> names{"linear-model", "real-arm"};
};

/// How the size of a disturbance is given.
enum class DisturbanceUnit {
    FractionOfSetpoint, ///< output jumps: size * theta_r (0.1 = "+10 %", as in the paper).
    Radians,            ///< output jumps: size rad.
    NewtonMetres,       ///< torque disturbances: size N m.
};

template <> struct EnumNames<DisturbanceUnit> {
    static constexpr std::array<const char*, 3> names{"fraction", "rad", "N m"};
};

/// What a disturbance does.
enum class DisturbanceKind {
    OutputJump,  ///< a sudden change of the angle, as in the paper's Fig. 4.
    TorqueStep,  ///< a torque added at the joint from `time` on (beyond the paper).
    TorquePulse, ///< a torque added for `width` seconds from `time` (beyond the paper).
};

template <> struct EnumNames<DisturbanceKind> {
    static constexpr std::array<const char*, 3> names{"output", "torque-step", "torque-pulse"};
};

/// An event during the simulation. Events act on the sampling grid: an output jump at the
/// first sampling instant t_k >= time, before the controller measures; a torque over every
/// sampling interval [t_k, t_k+1) with time <= t_k (< time + width for a pulse). The torque
/// adds to the controller's at the plant; the controller does not know it.
struct Disturbance {
    double time = 0.0; ///< s, >= 0; an event after the simulated duration is not reached.
    double size = 0.1; ///< in `unit`.
    DisturbanceUnit unit = DisturbanceUnit::FractionOfSetpoint;
    DisturbanceKind kind = DisturbanceKind::OutputJump;
    /// s, the length of a torque pulse (> 0). Only a pulse has a width: for the other kinds it
    /// is not written to files, a file that gives one is refused, and == ignores it.
    double width = 0.5;

    bool isTorque() const { return kind != DisturbanceKind::OutputJump; }
    bool hasWidth() const { return kind == DisturbanceKind::TorquePulse; }
    bool operator==(const Disturbance& o) const {
        return time == o.time && size == o.size && unit == o.unit && kind == o.kind &&
               (!hasWidth() || width == o.width);
    }
    bool operator!=(const Disturbance& o) const { return !(*this == o); }
};

/// Simulation options.
struct SimulationOptions {
    double duration = 9.0;     ///< s, simulated time; the number of samples is round(duration/T).
    int substeps = 10;         ///< RK4 steps per sampling period for the nonlinear arm, >= 1.
    bool limitTorque = false;  ///< when true, every applied torque is clipped to |u| <= maxTorque.
    double maxTorque = 1.0;    ///< u_max in N m, (0, inf); used only when limitTorque is set.
    double initialAngle = 0.0; ///< theta(0) in rad; the paper starts at rest at 0.
    double initialVelocity = 0.0; ///< theta'(0) in rad/s.
};

/// The real arm the responses run on, where it differs from the model the controllers are
/// designed on (docs/method.md section 7). Each physical value is used only when its `same`
/// switch is off; with every switch on and no friction the real arm is the model.
struct RealArm {
    bool sameMass = true;     ///< the real arm's m is the model's
    double mass = 1.0 / 9.81; ///< kg, when !sameMass
    bool sameLength = true;
    double length = 0.3; ///< m, when !sameLength
    bool samePayload = true;
    double payload = 0.0; ///< kg, when !samePayload
    bool sameDamping = true;
    double damping = 0.0; ///< N m s/rad, when !sameDamping
    bool sameGravity = true;
    double gravity = 9.81; ///< m/s^2, when !sameGravity
    double friction = 0.0; ///< F in N m, [0, inf): Coulomb friction at the joint (stick-slip)
};

/// What the controller uses for the angular velocity.
enum class VelocitySource {
    State,      ///< the true omega(t_k), as in the paper
    Difference, ///< (theta_m(k) - theta_m(k-1)) / T of the measured angle
};

template <> struct EnumNames<VelocitySource> {
    static constexpr std::array<const char*, 2> names{"state", "difference"};
};

/// The controller's sensor and timing, on both plants (docs/method.md section 7).
struct SensorOptions {
    double delay = 0.0;    ///< s, [0, 3T]: the torque computed at t_k acts from t_k + delay
    int encoderCounts = 0; ///< counts per revolution; 0 = an ideal angle sensor
    double noise = 0.0;    ///< rad, standard deviation of Gaussian noise on the measured angle
    int seed = 1;          ///< of the noise: the same seed gives the same response bit for bit
    VelocitySource velocity = VelocitySource::State;

    /// True when the controller sees the arm's true state at t_k and acts at once.
    bool ideal() const {
        return delay == 0.0 && encoderCounts == 0 && noise == 0.0 &&
               velocity == VelocitySource::State;
    }
};

/// How the LQR with integral action keeps its integrator when the torque saturates.
enum class AntiWindup {
    Conditional, ///< the integrator holds while the torque is clipped and the error would
                 ///< drive it further into the limit (conditional integration)
    Off,         ///< it always integrates (to show what windup does)
};

template <> struct EnumNames<AntiWindup> {
    static constexpr std::array<const char*, 2> names{"conditional", "off"};
};

/// The controllers beyond the paper (docs/method.md section 11). Each is off by default; the
/// paper's laws are always designed.
struct ControllerOptions {
    /// Also design the deadbeat and the LQR on the model augmented with the delayed torques
    /// (state [theta, omega, u(k-1), ..., u(k-p)], p = ceil(delay / T)).
    bool compensateDelay = false;
    bool lqi = false; ///< design the LQR with integral action
    double qi = 1.0;  ///< its weight on the integral of the angle error, 1/(rad s)^2, > 0
    AntiWindup antiWindup = AntiWindup::Conditional;
    bool minTime = false;   ///< the minimum-time law under the torque limit (needs the limit on)
    bool scheduled = false; ///< the LQR with gains scheduled along the move
    int schedulePoints = 9; ///< operating points from theta(0) to theta_r, >= 2
};

/// Everything a design is computed from. The defaults are the paper's worked example. Every
/// scalar field has its entry in the field table (fields.h), which says its range, its key
/// in files, its flag and its label; a new field is declared here and there.
struct DesignInput {
    ArmParameters arm;
    Linearization linearization = Linearization::AtSetpoint;
    double theta0 = 0.0;   ///< operating point in rad, used when linearization == AtTheta0.
    double period = 0.1;   ///< sampling period T in s.
    double setpoint = 0.5; ///< theta_r in rad.
    double q1 = 4.0;       ///< Q = diag(q1, q2), weights on the angle and velocity errors, >= 0.
    double q2 = 1.0;
    double r = 1.0;    ///< R, the torque weight, > 0.
    int horizon = 100; ///< N of the finite-horizon LQR (eq. 26 with F(N) = 0), >= 1.
    HoldingTorque holdingTorque = HoldingTorque::LinearModel;
    SimulationOptions simulation;
    RealArm realArm;
    SensorOptions sensor;
    ControllerOptions controllers;
    /// The paper's Fig. 4: +10 % and +20 % of the setpoint, at 3 s and 6 s.
    std::vector<Disturbance> disturbances{{3.0, 0.1, DisturbanceUnit::FractionOfSetpoint},
                                          {6.0, 0.2, DisturbanceUnit::FractionOfSetpoint}};
    /// What the design must do (docs/method.md section 12), none by default; checked per
    /// controller, robust ones over the box `robust`.
    std::vector<Requirement> requirements;
    RobustBox robust;

    /// The operating point the model is linearized about.
    double operatingPoint() const {
        return linearization == Linearization::AtSetpoint ? setpoint : theta0;
    }
};

/// The arm the responses on the nonlinear plant run on: the model's arm with every value
/// whose `same` switch is off taken from `in.realArm` (friction apart).
inline ArmParameters realArmParameters(const DesignInput& in) {
    const RealArm& r = in.realArm;
    ArmParameters a = in.arm;
    a.mass = r.sameMass ? a.mass : r.mass;
    a.length = r.sameLength ? a.length : r.length;
    a.payload = r.samePayload ? a.payload : r.payload;
    a.damping = r.sameDamping ? a.damping : r.damping;
    a.gravity = r.sameGravity ? a.gravity : r.gravity;
    return a;
}

/// Every field of the table (fields.h) and the disturbances equal (defined in fields.cpp).
bool operator==(const DesignInput& a, const DesignInput& b);
inline bool operator!=(const DesignInput& a, const DesignInput& b) { return !(a == b); }

/// Named starting points.
enum class Preset {
    Paper,          ///< the paper's example, linearized at the setpoint (docs/method.md section 1).
    PaperTheta0Zero ///< the same data linearized at theta_0 = 0 (docs/method.md section 4, case 2).
};

/// The design input of a preset.
DesignInput presetInput(Preset preset);

template <> struct EnumNames<Preset> {
    static constexpr std::array<const char*, 2> names{"paper", "paper-theta0-zero"};
};

/// Parses "paper" or "paper-theta0-zero"; throws std::invalid_argument naming the value.
Preset parsePreset(const std::string& name);

/// The output jump in rad for a given setpoint (OutputJump events).
inline double disturbanceRadians(const Disturbance& d, double setpoint) {
    return d.unit == DisturbanceUnit::FractionOfSetpoint ? d.size * setpoint : d.size;
}

} // namespace armtune
