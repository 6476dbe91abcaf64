#include "fields.h"

#include "arm_model.h"
#include "number_format.h"
#include "validation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <deque>
#include <iterator>

namespace armtune {

/// The hard limits of core: design files and the command line are checked against them; the
/// GUI's sliders span `typical`, and its spin boxes the whole range.
namespace {

constexpr FieldRange kMass{1e-3, 1e3, "kg"};
constexpr FieldRange kLength{1e-2, 10.0, "m"};
constexpr FieldRange kGravity{0.0, 100.0, "m/s^2"};
constexpr FieldRange kDamping{0.0, 1e3, "N m s/rad"};
constexpr FieldRange kPayload{0.0, 1e3, "kg"};
constexpr FieldRange kAngle{-kPi, kPi, "rad"};
constexpr FieldRange kPeriod{1e-4, 2.0, "s"};
constexpr FieldRange kStateWeight{0.0, 1e6, ""};
constexpr FieldRange kTorqueWeight{1e-6, 1e6, ""};
constexpr FieldRange kHorizon{1.0, 1e5, "samples"};
constexpr FieldRange kDuration{1e-4, 1e4, "s"};
constexpr FieldRange kSubsteps{1.0, 1000.0, ""};
constexpr FieldRange kMaxTorque{1e-9, 1e6, "N m"};
constexpr FieldRange kInitialVelocity{-1e3, 1e3, "rad/s"};
constexpr FieldRange kFriction{0.0, 1e3, "N m"};
constexpr FieldRange kDelay{0.0, 6.0, "s"}; // 3 T at the longest period
constexpr FieldRange kEncoderCounts{0.0, 1e9, "counts/rev"};
constexpr FieldRange kNoise{0.0, 1.0, "rad"};
constexpr FieldRange kSeed{0.0, 2147483647.0, ""};
constexpr FieldRange kIntegralWeight{1e-9, 1e9, "1/(rad s)^2"};
constexpr FieldRange kSchedulePoints{2.0, 200.0, "points"};
constexpr FieldRange kSpread{0.0, 0.9, ""};
using limits::kMaxIntegrationSteps;
using limits::kMaxSamples;

// Groups of the parameter panel, in their on-screen order.
constexpr const char* kArm = "Arm";
constexpr const char* kOperating = "Setpoint, sampling";
constexpr const char* kWeights = "LQR weights";
constexpr const char* kSimulation = "Simulation";
constexpr const char* kRealArm = "Real arm";
constexpr const char* kSensor = "Sensor and timing";
constexpr const char* kDelayCompensation = "Delay compensation";
constexpr const char* kIntegral = "Integral action";
constexpr const char* kMinTime = "Minimum time";
constexpr const char* kScheduling = "Gain scheduling";
constexpr const char* kRobustBox = "Robust requirements: the box";

/// The duration covers at least one and at most kMaxSamples sampling periods.
CrossLimit durationLimit(const DesignInput& in) {
    CrossLimit l{{in.period, kMaxSamples * in.period, "s"}, {}};
    if (!kPeriod.contains(in.period) || !kDuration.contains(in.simulation.duration)) {
        return l; // the ranges of period and duration are reported on their own
    }
    const double samples = std::round(in.simulation.duration / in.period);
    if (samples < 1.0) {
        l.message = "must be at least one sampling period (" + formatNumber(in.period) +
                    " s; got " + formatNumber(in.simulation.duration) + " s)";
    } else if (samples > kMaxSamples) {
        l.message = "gives " + formatNumber(samples) + " samples; at most " +
                    formatNumber(kMaxSamples) + " are allowed (duration / period)";
    }
    return l;
}

/// samples x substeps stays within kMaxIntegrationSteps.
CrossLimit substepsLimit(const DesignInput& in) {
    const double samples = kPeriod.contains(in.period) && in.period > 0
                               ? std::max(1.0, std::round(in.simulation.duration / in.period))
                               : 1.0;
    CrossLimit l{{1.0, std::max(1.0, std::floor(kMaxIntegrationSteps / samples)), ""}, {}};
    if (!durationLimit(in).message.empty() || !kDuration.contains(in.simulation.duration) ||
        !kPeriod.contains(in.period) || !kSubsteps.contains(in.simulation.substeps)) {
        return l;
    }
    if (samples * in.simulation.substeps > kMaxIntegrationSteps) {
        l.message = "gives " + formatNumber(samples * in.simulation.substeps) +
                    " integration steps; at most " + formatNumber(kMaxIntegrationSteps) +
                    " are allowed (samples x substeps)";
    }
    return l;
}

/// A delay `delay` of `in` is at most three sampling periods.
CrossLimit withinThreeSamples(const DesignInput& in, double delay) {
    CrossLimit l{{0.0, 3.0 * in.period, "s"}, {}};
    if (!kPeriod.contains(in.period) || !kDelay.contains(delay)) {
        return l;
    }
    if (delay > 3.0 * in.period) {
        l.message = "must be at most 3 sampling periods (" + formatNumber(3.0 * in.period) +
                    " s; got " + formatNumber(delay) + " s)";
    }
    return l;
}

/// The computation delay, and the robust box's largest one.
CrossLimit delayLimit(const DesignInput& in) { return withinThreeSamples(in, in.sensor.delay); }
CrossLimit delayMaxLimit(const DesignInput& in) {
    return withinThreeSamples(in, in.robust.delayMax);
}

/// A symbol as (ASCII, UTF-8).
struct Symbol {
    const char* text;
    const char* ui;
};

FieldSpec real(const char* key, const char* flag, const char* metavar, const char* name,
               Symbol symbol, FieldRange range, FieldRange typical, FieldScale scale,
               const char* group, const char* help) {
    FieldSpec f;
    f.key = key;
    f.flag = flag;
    f.metavar = metavar;
    f.name = name;
    f.symbol = symbol.text;
    f.uiSymbol = symbol.ui;
    f.range = range;
    f.typical = typical;
    f.scale = scale;
    f.group = group;
    f.help = help;
    return f;
}

FieldSpec integer(FieldSpec f) {
    f.type = FieldType::Integer;
    return f;
}

FieldSpec angle(FieldSpec f) {
    f.display = FieldDisplay::Angle;
    return f;
}

FieldSpec affects(FieldEffect effect, FieldSpec f) {
    f.effect = effect;
    f.inCaption = effect != FieldEffect::Simulation;
    return f;
}

template <class E>
FieldSpec choice(const char* key, const char* flag, const char* name, const char* group,
                 const char* help, std::vector<const char*> labels) {
    FieldSpec f;
    f.key = key;
    f.flag = flag;
    f.name = name;
    f.type = FieldType::Choice;
    f.group = group;
    f.help = help;
    f.optionLabels = std::move(labels);
    f.optionNames.assign(EnumNames<E>::names.begin(), EnumNames<E>::names.end());
    return f;
}

// The pair of accessors of a member: the member is named once.
#define ARMTUNE_ACCESS(member)                                                                     \
    [](const DesignInput& in) { return static_cast<double>(in.member); },                          \
        [](DesignInput& in, double v) { in.member = static_cast<decltype(in.member)>(v); }

FieldSpec boolean(FieldSpec f) {
    f.type = FieldType::Boolean;
    return f;
}

/// The list being built: add() sets the accessors and returns the entry for its extras (a
/// deque: an entry kept to be finished later stays where it is while more are added).
class FieldList {
public:
    FieldSpec* add(FieldSpec s, double (*get)(const DesignInput&),
                   void (*set)(DesignInput&, double)) {
        s.get = get;
        s.set = set;
        m_fields.push_back(std::move(s));
        return &m_fields.back();
    }
    std::vector<FieldSpec> take() const { return {m_fields.begin(), m_fields.end()}; }

private:
    std::deque<FieldSpec> m_fields;
};

using S = FieldScale;
using E = FieldEffect;

void addArmFields(FieldList& f) {
    f.add(real("arm.mass", "--mass", "KG", "Mass", {"m", "m"}, kMass, {0.01, 10.0, "kg"},
               S::Logarithmic, kArm,
               "Mass of the uniform rod. The paper uses m = 1/g (m g = 1 N)."),
          ARMTUNE_ACCESS(arm.mass));
    f.add(real("arm.length", "--length", "M", "Length", {"l", "l"}, kLength, {0.05, 3.0, "m"},
               S::Logarithmic, kArm, "Length of the rod, pivoting at one end."),
          ARMTUNE_ACCESS(arm.length));
    f.add(real("arm.gravity", "--gravity", "M/S^2", "Gravity", {"g", "g"}, kGravity,
               {0.0, 20.0, "m/s^2"}, S::Linear, kArm,
               "Gravitational acceleration; 0 makes the arm a free inertia (C1 = 0)."),
          ARMTUNE_ACCESS(arm.gravity));
    f.add(real("arm.damping", "--damping", "NMS/RAD", "Damping", {"b", "b"}, kDamping,
               {0.0, 0.2, "N m s/rad"}, S::Linear, kArm,
               "Viscous joint damping, a torque b θ'. The paper's model has none."),
          ARMTUNE_ACCESS(arm.damping));
    f.add(real("arm.payload", "--payload", "KG", "Payload", {"m_p", "m_p"}, kPayload,
               {0.0, 1.0, "kg"}, S::Linear, kArm,
               "A point mass at the tip of the rod (a load in the gripper). 0 in the paper."),
          ARMTUNE_ACCESS(arm.payload));
}

void addOperatingPointFields(FieldList& f) {
    f.add(angle(real("setpoint", "--setpoint", "RAD", "Setpoint", {"theta_r", "θr"}, kAngle, kAngle,
                     S::Linear, kOperating, "Target angle, from the downward vertical.")),
          ARMTUNE_ACCESS(setpoint));
    FieldSpec* lin = f.add(
        affects(E::OperatingPoint,
                choice<Linearization>("linearization", "", "Linearization", kOperating,
                                      "Where the model is linearized.",
                                      {"linearized at the setpoint", "linearized at theta_0"})),
        ARMTUNE_ACCESS(linearization));
    lin->checkLabel = "Linearize at the setpoint (θ0 = θr)";
    lin->help = "As in the paper's example: the model is linearized about the target.";
    FieldSpec* theta0 = f.add(
        affects(E::OperatingPoint,
                angle(real("theta0", "--theta0", "RAD|setpoint", "Operating point",
                           {"theta_0", "θ0"}, kAngle, kAngle, S::Linear, kOperating,
                           "Angle the model is linearized about (when not at the setpoint)."))),
        ARMTUNE_ACCESS(theta0));
    theta0->switchKey = "linearization";
    theta0->switchOn = static_cast<double>(Linearization::AtTheta0);
    theta0->offWord = "setpoint";
    f.add(real("period", "--period", "S", "Sampling period", {"T", "T"}, kPeriod, {0.001, 1.0, "s"},
               S::Logarithmic, kOperating,
               "Zero-order-hold sampling period of the digital controller."),
          ARMTUNE_ACCESS(period));
    f.add(choice<HoldingTorque>(
              "holdingTorque", "--holding", "Holding torque", kOperating,
              "Feed-forward torque. Linear model: u0 + (C1/C2)(θr − θ0), as in the paper. Real "
              "arm: (1/2) m g l sin θr, which makes the nonlinear arm settle on target when "
              "linearized elsewhere.",
              {"Holding torque of the linear model", "Holding torque of the real arm"}),
          ARMTUNE_ACCESS(holdingTorque));
}

void addWeightFields(FieldList& f) {
    f.add(real("q1", "--q1", "X", "Angle weight", {"q1", "q1"}, kStateWeight, {1e-6, 1e6, ""},
               S::Logarithmic, kWeights, "LQR weight on the angle error, Q = diag(q1, q2)."),
          ARMTUNE_ACCESS(q1));
    f.add(real("q2", "--q2", "X", "Velocity weight", {"q2", "q2"}, kStateWeight, {1e-6, 1e6, ""},
               S::Logarithmic, kWeights, "LQR weight on the velocity error, Q = diag(q1, q2)."),
          ARMTUNE_ACCESS(q2));
    f.add(real("r", "--r", "X", "Torque weight", {"R", "R"}, kTorqueWeight, {1e-6, 1e6, ""},
               S::Logarithmic, kWeights,
               "LQR weight on the torque deviation from the holding torque."),
          ARMTUNE_ACCESS(r));
    f.add(integer(real("horizon", "--horizon", "N", "LQR horizon", {"N", "N"}, kHorizon,
                       {1.0, 500.0, "samples"}, S::Linear, kWeights,
                       "Steps of the finite-horizon LQR (eq. 26 from F(N) = 0).")),
          ARMTUNE_ACCESS(horizon));
}

void addSimulationFields(FieldList& f) {
    FieldSpec* duration =
        f.add(affects(E::Simulation,
                      real("simulation.duration", "--duration", "S", "Duration", {"", ""},
                           kDuration, {0.5, 60.0, "s"}, S::Linear, kSimulation, "Simulated time.")),
              ARMTUNE_ACCESS(simulation.duration));
    duration->crossLimit = durationLimit;
    FieldSpec* substeps = f.add(
        affects(E::Simulation,
                integer(real("simulation.substeps", "--substeps", "N", "RK4 substeps", {"", ""},
                             kSubsteps, {1.0, 100.0, "per sample"}, S::Linear, kSimulation,
                             "Integration steps per sampling period for the nonlinear arm."))),
        ARMTUNE_ACCESS(simulation.substeps));
    substeps->crossLimit = substepsLimit;
    substeps->range.unit = "";
    FieldSpec* limit =
        f.add(boolean(affects(E::Simulation,
                              real("simulation.limitTorque", "", "", "Limit the torque", {"", ""},
                                   {0.0, 1.0, ""}, {0.0, 1.0, ""}, S::Linear, kSimulation,
                                   "Clip every applied torque to |u| ≤ u_max (off by default)."))),
              ARMTUNE_ACCESS(simulation.limitTorque));
    limit->checkLabel = "Limit the torque";
    FieldSpec* umax = f.add(
        affects(E::Simulation,
                real("simulation.maxTorque", "--umax", "NM|off", "Torque limit", {"u_max", "u_max"},
                     kMaxTorque, {1e-3, 10.0, "N m"}, S::Logarithmic, kSimulation,
                     "Every applied torque is clipped to |u| ≤ u_max when the limit is on.")),
        ARMTUNE_ACCESS(simulation.maxTorque));
    umax->switchKey = "simulation.limitTorque";
    umax->inCaption = true;
    umax->offWord = "off";
    f.add(affects(E::Simulation,
                  angle(real("simulation.initialAngle", "--initial-angle", "RAD", "Initial angle",
                             {"theta(0)", "θ(0)"}, kAngle, kAngle, S::Linear, kSimulation,
                             "The arm starts at rest at this angle."))),
          ARMTUNE_ACCESS(simulation.initialAngle));
    f.add(affects(E::Simulation,
                  real("simulation.initialVelocity", "--initial-velocity", "RAD/S",
                       "Initial velocity", {"omega(0)", "ω(0)"}, kInitialVelocity,
                       {-10.0, 10.0, "rad/s"}, S::Linear, "", "Angular velocity at t = 0.")),
          ARMTUNE_ACCESS(simulation.initialVelocity));
}

/// One value of the real arm, with its "same as the model" switch before it.
void addRealValue(FieldList& f, FieldSpec value, const char* sameKey, const char* sameName,
                  const char* follows, double (*getSame)(const DesignInput&),
                  void (*setSame)(DesignInput&, double), double (*get)(const DesignInput&),
                  void (*set)(DesignInput&, double)) {
    FieldSpec same =
        boolean(affects(E::Simulation, real(sameKey, "", "", sameName, {"", ""}, {0.0, 1.0, ""},
                                            {0.0, 1.0, ""}, S::Linear, kRealArm, "")));
    same.checkLabel = "same as the model";
    same.help = "Off: the real arm's value differs from the model the controllers are "
                "designed on.";
    same.page = FieldSpec::Page::RealArm;
    f.add(same, getSame, setSame);
    value = affects(E::Simulation, value);
    value.group = kRealArm;
    value.switchKey = sameKey;
    value.switchOn = 0.0;
    value.offWord = "same";
    value.follows = follows;
    value.inCaption = true;
    value.page = FieldSpec::Page::RealArm;
    f.add(value, get, set);
}

void addRealArmFields(FieldList& f) {
    addRealValue(f,
                 real("realArm.mass", "--true-mass", "KG|same", "Real mass", {"m_true", "m_true"},
                      kMass, {0.01, 10.0, "kg"}, S::Logarithmic, kRealArm,
                      "Mass of the real rod, when it is not the model's."),
                 "realArm.sameMass", "Real mass same as the model", "arm.mass",
                 ARMTUNE_ACCESS(realArm.sameMass), ARMTUNE_ACCESS(realArm.mass));
    addRealValue(f,
                 real("realArm.length", "--true-length", "M|same", "Real length",
                      {"l_true", "l_true"}, kLength, {0.05, 3.0, "m"}, S::Logarithmic, kRealArm,
                      "Length of the real rod, when it is not the model's."),
                 "realArm.sameLength", "Real length same as the model", "arm.length",
                 ARMTUNE_ACCESS(realArm.sameLength), ARMTUNE_ACCESS(realArm.length));
    addRealValue(f,
                 real("realArm.payload", "--true-payload", "KG|same", "Real payload",
                      {"m_p_true", "m_p_true"}, kPayload, {0.0, 1.0, "kg"}, S::Linear, kRealArm,
                      "The point mass the real arm carries at its tip."),
                 "realArm.samePayload", "Real payload same as the model", "arm.payload",
                 ARMTUNE_ACCESS(realArm.samePayload), ARMTUNE_ACCESS(realArm.payload));
    addRealValue(f,
                 real("realArm.damping", "--true-damping", "NMS/RAD|same", "Real damping",
                      {"b_true", "b_true"}, kDamping, {0.0, 0.2, "N m s/rad"}, S::Linear, kRealArm,
                      "Viscous damping of the real joint."),
                 "realArm.sameDamping", "Real damping same as the model", "arm.damping",
                 ARMTUNE_ACCESS(realArm.sameDamping), ARMTUNE_ACCESS(realArm.damping));
    addRealValue(f,
                 real("realArm.gravity", "--true-gravity", "M/S^2|same", "Real gravity",
                      {"g_true", "g_true"}, kGravity, {0.0, 20.0, "m/s^2"}, S::Linear, kRealArm,
                      "Gravitational acceleration where the real arm works."),
                 "realArm.sameGravity", "Real gravity same as the model", "arm.gravity",
                 ARMTUNE_ACCESS(realArm.sameGravity), ARMTUNE_ACCESS(realArm.gravity));
    FieldSpec* friction =
        f.add(affects(E::Simulation,
                      real("realArm.friction", "--friction", "NM", "Friction torque", {"F", "F"},
                           kFriction, {0.0, 0.1, "N m"}, S::Linear, kRealArm,
                           "Dry friction torque of the real joint: it sticks while the net "
                           "torque is within ±F (nonlinear arm only).")),
              ARMTUNE_ACCESS(realArm.friction));
    friction->inCaption = friction->quietAtDefault = true;
    friction->page = FieldSpec::Page::RealArm;
}

void addSensorFields(FieldList& f) {
    std::vector<FieldSpec*> added;
    FieldSpec* delay =
        f.add(affects(E::Simulation, real("sensor.delay", "--delay", "S", "Computation delay",
                                          {"tau", "τ"}, kDelay, {0.0, 0.3, "s"}, S::Linear, kSensor,
                                          "From sampling to the torque update, at most 3 T: "
                                          "the torque computed at t_k acts from t_k + τ.")),
              ARMTUNE_ACCESS(sensor.delay));
    delay->crossLimit = delayLimit;
    added.push_back(delay);
    added.push_back(
        f.add(affects(E::Simulation,
                      integer(real("sensor.encoderCounts", "--encoder-counts", "N",
                                   "Encoder counts", {"N_enc", "N_enc"}, kEncoderCounts,
                                   {16.0, 1e6, "counts/rev"}, S::Logarithmic, kSensor,
                                   "Counts per revolution of the angle encoder; 0 = ideal sensor. "
                                   "The controller sees the angle rounded down to a count."))),
              ARMTUNE_ACCESS(sensor.encoderCounts)));
    added.push_back(f.add(
        affects(E::Simulation, real("sensor.noise", "--noise", "RAD", "Angle noise", {"sigma", "σ"},
                                    kNoise, {0.0, 0.01, "rad"}, S::Linear, kSensor,
                                    "Standard deviation of Gaussian noise on the measured "
                                    "angle, a new draw each sample.")),
        ARMTUNE_ACCESS(sensor.noise)));
    added.push_back(
        f.add(affects(E::Simulation,
                      integer(real("sensor.seed", "--seed", "N", "Noise seed", {"", ""}, kSeed,
                                   {0.0, 1000.0, ""}, S::Linear, kSensor,
                                   "Seed of the noise: the same seed gives the same response."))),
              ARMTUNE_ACCESS(sensor.seed)));
    added.push_back(
        f.add(affects(E::Simulation,
                      choice<VelocitySource>(
                          "sensor.velocity", "--velocity", "Velocity", kSensor,
                          "What the controller uses for ω: the true velocity, or the backward "
                          "difference of the measured angle over one period.",
                          {"true velocity", "difference of the measured angle"})),
              ARMTUNE_ACCESS(sensor.velocity)));
    for (FieldSpec* s : added) {
        s->inCaption = s->quietAtDefault = true;
        s->page = FieldSpec::Page::RealArm;
    }
}

/// A switch of the Controllers page: a bare flag on the command line (--lqi).
FieldSpec controllerSwitch(const char* key, const char* flag, const char* name, const char* group,
                           const char* help) {
    FieldSpec f = boolean(real(key, flag, "", name, {"", ""}, {0.0, 1.0, ""}, {0.0, 1.0, ""},
                               S::Linear, group, help));
    f.checkLabel = name;
    f.page = FieldSpec::Page::Controllers;
    f.inCaption = f.quietAtDefault = true;
    return f;
}

/// A value of the Controllers page, in use while its switch is on.
FieldSpec* controllerValue(FieldList& f, FieldSpec value, const char* switchKey,
                           double (*get)(const DesignInput&), void (*set)(DesignInput&, double)) {
    value.switchKey = switchKey;
    value.page = FieldSpec::Page::Controllers;
    return f.add(value, get, set);
}

void addControllerFields(FieldList& f) {
    f.add(controllerSwitch("controllers.compensateDelay", "--compensate-delay",
                           "Compensate the delay", kDelayCompensation,
                           "Also design the deadbeat and the LQR on the model augmented with the "
                           "torques still on their way (p = ⌈τ/T⌉ samples), shown beside the "
                           "paper's laws under the same delay."),
          ARMTUNE_ACCESS(controllers.compensateDelay));
    f.add(controllerSwitch("controllers.lqi", "--lqi", "LQR with integral action", kIntegral,
                           "An integrator of the angle error as a third state, designed by the "
                           "DARE: no steady error under a constant torque or a wrong mass."),
          ARMTUNE_ACCESS(controllers.lqi));
    FieldSpec* qi = controllerValue(
        f,
        real("controllers.qi", "--qi", "X", "Integral weight", {"q_i", "qi"}, kIntegralWeight,
             {1e-2, 1e3, "1/(rad s)^2"}, S::Logarithmic, kIntegral,
             "LQI weight on the integral of the angle error, Q = diag(q1, q2, qi)."),
        "controllers.lqi", ARMTUNE_ACCESS(controllers.qi));
    qi->inCaption = true;
    FieldSpec* windup = controllerValue(
        f,
        choice<AntiWindup>("controllers.antiWindup", "--anti-windup", "Anti-windup", kIntegral,
                           "Conditional integration: while the torque is clipped, the integrator "
                           "holds when the error would drive it further into the limit.",
                           {"conditional integration", "off (the integrator winds up)"}),
        "controllers.lqi", ARMTUNE_ACCESS(controllers.antiWindup));
    windup->inCaption = windup->quietAtDefault = true;
    f.add(controllerSwitch("controllers.minTime", "--min-time", "Minimum-time law", kMinTime,
                           "The fewest samples to the setpoint at rest with |u| ≤ u_max (a "
                           "linear program re-solved every sample), then the LQR holds; needs "
                           "the torque limit."),
          ARMTUNE_ACCESS(controllers.minTime));
    f.add(controllerSwitch("controllers.scheduled", "--scheduled", "Scheduled LQR", kScheduling,
                           "The LQR designed at operating points from θ(0) to θr and "
                           "interpolated at the measured angle: for large moves."),
          ARMTUNE_ACCESS(controllers.scheduled));
    FieldSpec* points = controllerValue(
        f,
        integer(real("controllers.schedulePoints", "--schedule-points", "N", "Schedule points",
                     {"n", "n"}, kSchedulePoints, {2.0, 25.0, "points"}, S::Linear, kScheduling,
                     "Operating points of the schedule, equally spaced from θ(0) to θr.")),
        "controllers.scheduled", ARMTUNE_ACCESS(controllers.schedulePoints));
    points->inCaption = true;
}

/// The mismatch box of the robust requirements (docs/method.md section 12.2): read by no
/// design or response, only by the requirements marked robust.
void addRobustBoxFields(FieldList& f) {
    // Each is on the real-arm page, out of the caption, and changes only the evaluation.
    auto box = [&f](FieldSpec spec, double (*get)(const DesignInput&),
                    void (*set)(DesignInput&, double)) {
        FieldSpec* added = f.add(affects(E::Simulation, std::move(spec)), get, set);
        added->inCaption = false;
        added->page = FieldSpec::Page::RealArm;
        return added;
    };
    box(real("robust.massSpread", "--mass-spread", "F", "Mass spread", {"", ""}, kSpread,
             {0.0, 0.5, ""}, S::Linear, kRobustBox,
             "Robust requirements hold for every real mass within ± this fraction of the "
             "model's (0.2: ±20 %)."),
        ARMTUNE_ACCESS(robust.massSpread));
    box(real("robust.lengthSpread", "--length-spread", "F", "Length spread", {"", ""}, kSpread,
             {0.0, 0.5, ""}, S::Linear, kRobustBox,
             "Robust requirements hold for every real length within ± this fraction of the "
             "model's."),
        ARMTUNE_ACCESS(robust.lengthSpread));
    box(real("robust.payloadMax", "--payload-max", "KG", "Payload up to", {"", ""}, kPayload,
             {0.0, 0.1, "kg"}, S::Linear, kRobustBox,
             "Robust requirements hold for every payload added at the tip from 0 to this mass."),
        ARMTUNE_ACCESS(robust.payloadMax));
    box(real("robust.delayMax", "--delay-max", "S", "Delay up to", {"", ""}, kDelay,
             {0.0, 0.3, "s"}, S::Linear, kRobustBox,
             "Robust requirements hold for every computation delay from the design's to this "
             "one (at most 3 T)."),
        ARMTUNE_ACCESS(robust.delayMax))
        ->crossLimit = delayMaxLimit;
}

/// The fields behind their group's "More" in the window (issue 11.17): the paper's example
/// leaves them at their defaults, and most designs do.
constexpr const char* kMoreFields[] = {"arm.gravity",
                                       "arm.damping",
                                       "arm.payload",
                                       "linearization",
                                       "theta0",
                                       "holdingTorque",
                                       "horizon",
                                       "simulation.duration",
                                       "simulation.substeps",
                                       "realArm.damping",
                                       "realArm.gravity",
                                       "sensor.seed",
                                       "sensor.velocity"};

std::vector<FieldSpec> makeFields() {
    FieldList f;
    addArmFields(f);
    addOperatingPointFields(f);
    addWeightFields(f);
    addSimulationFields(f);
    addRealArmFields(f);
    addSensorFields(f);
    addControllerFields(f);
    addRobustBoxFields(f);
    std::vector<FieldSpec> fields = f.take();
    for (FieldSpec& field : fields) {
        field.more =
            std::any_of(std::begin(kMoreFields), std::end(kMoreFields),
                        [&field](const char* key) { return std::strcmp(key, field.key) == 0; });
    }
    return fields;
}

#undef ARMTUNE_ACCESS

} // namespace

std::string FieldSpec::textLabel() const {
    std::string text = symbol[0] ? std::string(name) + " " + symbol : std::string(name);
    if (text.size() > 1 && !std::isupper(static_cast<unsigned char>(text[1])) &&
        !std::isdigit(static_cast<unsigned char>(text[1]))) {
        text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
    }
    return text;
}

bool FieldSpec::appliesTo(const DesignInput& in) const {
    return !hasSwitch() || findField(switchKey)->get(in) == switchOn;
}

void FieldSpec::setSwitch(DesignInput& in, bool on) const {
    if (!hasSwitch()) {
        return;
    }
    const FieldSpec* sw = findField(switchKey);
    if (on && follows[0] != '\0' && sw->get(in) != switchOn) {
        set(in, findField(follows)->get(in));
    }
    sw->set(in, on ? switchOn : 1.0 - switchOn); // two-valued
}

const std::vector<FieldSpec>& designFields() {
    static const std::vector<FieldSpec> fields = makeFields();
    return fields;
}

const FieldSpec* findField(const std::string& key) {
    for (const FieldSpec& f : designFields()) {
        if (key == f.key) {
            return &f;
        }
    }
    return nullptr;
}

const FieldSpec* findFieldByFlag(const std::string& flag) {
    for (const FieldSpec& f : designFields()) {
        if (f.flag[0] != '\0' && flag == f.flag) {
            return &f;
        }
    }
    return nullptr;
}

double defaultValue(const FieldSpec& field) { return field.get(DesignInput{}); }

std::string fieldText(const FieldSpec& field, const DesignInput& in, int digits) {
    const double v = field.get(in);
    switch (field.type) {
    case FieldType::Real:
        return formatNumber(v, digits);
    case FieldType::Integer:
        return std::to_string(static_cast<long long>(v));
    case FieldType::Boolean:
        return v != 0.0 ? "true" : "false";
    case FieldType::Choice:
        break;
    }
    const auto i = static_cast<std::size_t>(v);
    return i < field.optionNames.size() ? field.optionNames[i] : "?";
}

namespace {

/// `text` with every field's ASCII symbol, as a whole word, written as its window symbol
/// ("linearized at theta_0" -> "linearized at θ0").
std::string withWindowSymbols(std::string text) {
    auto wordChar = [&text](std::size_t i) {
        const auto c = static_cast<unsigned char>(text[i]);
        return std::isalnum(c) || c == '_';
    };
    for (const FieldSpec& f : designFields()) {
        const std::string ascii = f.symbol, ui = f.uiSymbol;
        if (ascii.empty() || ui.empty() || ascii == ui) {
            continue;
        }
        for (auto at = text.find(ascii); at != std::string::npos; at = text.find(ascii, at + 1)) {
            const std::size_t end = at + ascii.size();
            if ((at == 0 || !wordChar(at - 1)) && (end == text.size() || !wordChar(end))) {
                text.replace(at, ascii.size(), ui);
            }
        }
    }
    return text;
}

} // namespace

std::string designCaption(const DesignInput& in, CaptionSymbols symbols) {
    const bool window = symbols == CaptionSymbols::Window;
    std::string text;
    for (const FieldSpec& f : designFields()) {
        if (!f.inCaption || !f.appliesTo(in) ||
            (f.quietAtDefault && f.get(in) == defaultValue(f))) {
            continue;
        }
        std::string item;
        if (f.type == FieldType::Choice) {
            item = f.optionLabels.at(static_cast<std::size_t>(f.get(in)));
            item[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(item[0])));
            item = window ? withWindowSymbols(item) : item;
        } else if (f.type == FieldType::Boolean) { // a switch beyond the paper, when on
            item = f.textLabel(); // "compensate the delay", "LQR with integral action"
        } else {
            item = std::string(window && f.uiSymbol[0] ? f.uiSymbol : f.symbol) + " = " +
                   fieldText(f, in) + (f.range.unit[0] ? std::string(" ") + f.range.unit : "");
        }
        text += (text.empty() ? "" : ", ") + item;
    }
    return text;
}

void clampToLimits(DesignInput& in) {
    for (const FieldSpec& f : designFields()) {
        if (!f.crossLimit) {
            continue;
        }
        const FieldRange r = f.crossLimit(in).range;
        double lo = std::max(r.min, f.range.min), hi = std::min(r.max, f.range.max);
        if (f.type == FieldType::Integer) {
            lo = std::ceil(lo);
            hi = std::floor(hi);
        }
        const double v = f.get(in);
        if (lo <= hi && (v < lo || v > hi)) {
            f.set(in, std::clamp(v, lo, hi));
        }
    }
}

bool sameFields(const DesignInput& a, const DesignInput& b, FieldEffect effect) {
    if (effect == FieldEffect::OperatingPoint) {
        return a.operatingPoint() == b.operatingPoint();
    }
    for (const FieldSpec& f : designFields()) {
        if (f.effect == effect && f.get(a) != f.get(b)) {
            return false;
        }
    }
    return true;
}

bool operator==(const DesignInput& a, const DesignInput& b) {
    for (const FieldSpec& f : designFields()) {
        if (f.get(a) != f.get(b)) {
            return false;
        }
    }
    return a.disturbances == b.disturbances && a.requirements == b.requirements;
}

} // namespace armtune
