#include "parameter_panel.h"

#include "validation.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGroupBox>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>

namespace armtune::ui {

namespace {
constexpr double kPi = 3.141592653589793;

ParameterSpec spec(const char* name, const char* label, const char* unit, double sliderMin,
                   double sliderMax, const FieldRange& range, SliderScale scale,
                   const char* help, DisplayUnit display = DisplayUnit::Native,
                   bool integer = false) {
    ParameterSpec s;
    s.name = QString::fromLatin1(name);
    s.label = QString::fromUtf8(label);
    s.unit = QString::fromUtf8(unit);
    s.sliderMin = sliderMin;
    s.sliderMax = sliderMax;
    s.min = range.min;
    s.max = range.max;
    s.scale = scale;
    s.display = display;
    s.integer = integer;
    s.help = QString::fromUtf8(help);
    return s;
}
} // namespace

std::vector<ParameterSpec> parameterSpecs() {
    using S = SliderScale;
    using namespace limits;
    return {
        spec("arm.mass", "Mass m", "kg", 0.01, 10.0, kMass, S::Logarithmic,
             "Mass of the uniform rod. The paper uses m = 1/g (m g = 1 N)."),
        spec("arm.length", "Length l", "m", 0.05, 3.0, kLength, S::Logarithmic,
             "Length of the rod, pivoting at one end."),
        spec("arm.gravity", "Gravity g", "m/s²", 0.0, 20.0, kGravity, S::Linear,
             "Gravitational acceleration; 0 makes the arm a free inertia (C1 = 0)."),
        spec("arm.damping", "Damping b", "N m s/rad", 0.0, 0.2, kDamping, S::Linear,
             "Viscous joint damping, a torque b θ'. The paper's model has none."),
        spec("setpoint", "Setpoint θr", "rad", -kPi, kPi, kAngle, S::Linear,
             "Target angle, from the downward vertical.", DisplayUnit::Degrees),
        spec("theta0", "Operating point θ0", "rad", -kPi, kPi, kAngle, S::Linear,
             "Angle the model is linearized about (when not at the setpoint).",
             DisplayUnit::Degrees),
        spec("period", "Sampling period T", "s", 0.001, 1.0, kPeriod, S::Logarithmic,
             "Zero-order-hold sampling period of the digital controller."),
        spec("q1", "Angle weight q1", "", 1e-6, 1e6, kStateWeight, S::Logarithmic,
             "LQR weight on the angle error, Q = diag(q1, q2)."),
        spec("q2", "Velocity weight q2", "", 1e-6, 1e6, kStateWeight, S::Logarithmic,
             "LQR weight on the velocity error, Q = diag(q1, q2)."),
        spec("r", "Torque weight R", "", 1e-6, 1e6, kTorqueWeight, S::Logarithmic,
             "LQR weight on the torque deviation from the holding torque."),
        spec("horizon", "LQR horizon N", "samples", 1, 500, kHorizon, S::Linear,
             "Steps of the finite-horizon LQR (eq. 26 from F(N) = 0).", DisplayUnit::Native,
             true),
        spec("simulation.duration", "Duration", "s", 0.5, 60.0, kDuration, S::Linear,
             "Simulated time."),
        spec("simulation.substeps", "RK4 substeps", "per sample", 1, 100, kSubsteps, S::Linear,
             "Integration steps per sampling period for the nonlinear arm.",
             DisplayUnit::Native, true),
        spec("simulation.maxTorque", "Torque limit u_max", "N m", 1e-3, 10.0, kMaxTorque,
             S::Logarithmic, "Every applied torque is clipped to |u| ≤ u_max when the limit is on."),
        spec("simulation.initialAngle", "Initial angle θ(0)", "rad", -kPi, kPi, kAngle,
             S::Linear, "The arm starts at rest at this angle.", DisplayUnit::Degrees),
    };
}

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
    auto* inner = new QWidget;
    auto* column = new QVBoxLayout(inner);
    auto group = [column](const QString& title) {
        auto* box = new QGroupBox(title);
        auto* layout = new QVBoxLayout(box);
        layout->setSpacing(2);
        column->addWidget(box);
        return layout;
    };
    QVBoxLayout* arm = group(tr("Arm"));
    QVBoxLayout* op = group(tr("Operating point and sampling"));
    QVBoxLayout* weights = group(tr("LQR weights"));
    QVBoxLayout* sim = group(tr("Simulation"));
    column->addStretch(1);

    for (const ParameterSpec& s : parameterSpecs()) {
        auto* c = new ParameterControl(s);
        m_controls.insert(s.name, c);
        QVBoxLayout* target = s.name.startsWith("arm.")                       ? arm
                              : (s.name == "setpoint" || s.name == "theta0" ||
                                 s.name == "period")                          ? op
                              : (s.name == "q1" || s.name == "q2" || s.name == "r" ||
                                 s.name == "horizon")                         ? weights
                                                                              : sim;
        if (s.name == "theta0") {
            m_atSetpoint = new QCheckBox(tr("Linearize at the setpoint (θ0 = θr)"));
            m_atSetpoint->setObjectName("linearizeAtSetpoint");
            m_atSetpoint->setToolTip(
                tr("As in the paper's example: the model is linearized about the target."));
            target->addWidget(m_atSetpoint);
        }
        if (s.name == "simulation.maxTorque") {
            m_limitTorque = new QCheckBox(tr("Limit the torque"));
            m_limitTorque->setObjectName("limitTorque");
            m_limitTorque->setToolTip(tr("Clip every applied torque to |u| ≤ u_max (off by default)."));
            target->addWidget(m_limitTorque);
        }
        target->addWidget(c);
        connect(c, &ParameterControl::valueChanged, this,
                [this, name = s.name](double v) { apply(name, v); });
        connect(c, &ParameterControl::editFinished, this, &ParameterPanel::editFinished);
    }
    m_holding = new QComboBox;
    m_holding->setObjectName("holdingTorque");
    m_holding->addItem(tr("Holding torque of the linear model"));
    m_holding->addItem(tr("Holding torque of the real arm"));
    m_holding->setToolTip(tr("Feed-forward torque. Linear model: u0 + (C1/C2)(θr − θ0), as in the "
                             "paper. Real arm: (1/2) m g l sin θr, which makes the nonlinear arm "
                             "settle on target when linearized elsewhere."));
    op->addWidget(m_holding);

    connect(m_atSetpoint, &QCheckBox::toggled, this, [this](bool on) {
        m_input.linearization = on ? Linearization::AtSetpoint : Linearization::AtTheta0;
        refreshEnabled();
        emit edited(m_input, QStringLiteral("linearization"), false);
    });
    connect(m_limitTorque, &QCheckBox::toggled, this, [this](bool on) {
        m_input.simulation.limitTorque = on;
        refreshEnabled();
        emit edited(m_input, QStringLiteral("simulation.limitTorque"), false);
    });
    connect(m_holding, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_input.holdingTorque = i == 0 ? HoldingTorque::LinearModel : HoldingTorque::RealArm;
        emit edited(m_input, QStringLiteral("holdingTorque"), false);
    });

    auto* scroll = new QScrollArea;
    scroll->setWidget(inner);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);
    setInput(m_input);
}

void ParameterPanel::apply(const QString& field, double v) {
    DesignInput& in = m_input;
    if (field == "arm.mass") in.arm.mass = v;
    else if (field == "arm.length") in.arm.length = v;
    else if (field == "arm.gravity") in.arm.gravity = v;
    else if (field == "arm.damping") in.arm.damping = v;
    else if (field == "setpoint") in.setpoint = v;
    else if (field == "theta0") in.theta0 = v;
    else if (field == "period") in.period = v;
    else if (field == "q1") in.q1 = v;
    else if (field == "q2") in.q2 = v;
    else if (field == "r") in.r = v;
    else if (field == "horizon") in.horizon = static_cast<int>(v);
    else if (field == "simulation.duration") in.simulation.duration = v;
    else if (field == "simulation.substeps") in.simulation.substeps = static_cast<int>(v);
    else if (field == "simulation.maxTorque") in.simulation.maxTorque = v;
    else if (field == "simulation.initialAngle") in.simulation.initialAngle = v;
    if (field == "period" || field == "simulation.duration") {
        refreshLimits();
    }
    const ParameterControl* c = m_controls.value(field);
    emit edited(m_input, field, c && c->isSliderDown());
}

void ParameterPanel::setInput(const DesignInput& in) {
    m_input = in;
    auto set = [this](const char* name, double v) { m_controls.value(name)->setValueSilently(v); };
    set("arm.mass", in.arm.mass);
    set("arm.length", in.arm.length);
    set("arm.gravity", in.arm.gravity);
    set("arm.damping", in.arm.damping);
    set("setpoint", in.setpoint);
    set("theta0", in.theta0);
    set("period", in.period);
    set("q1", in.q1);
    set("q2", in.q2);
    set("r", in.r);
    set("horizon", in.horizon);
    set("simulation.duration", in.simulation.duration);
    set("simulation.substeps", in.simulation.substeps);
    set("simulation.maxTorque", in.simulation.maxTorque);
    set("simulation.initialAngle", in.simulation.initialAngle);
    {
        const QSignalBlocker b1(m_atSetpoint), b2(m_limitTorque), b3(m_holding);
        m_atSetpoint->setChecked(in.linearization == Linearization::AtSetpoint);
        m_limitTorque->setChecked(in.simulation.limitTorque);
        m_holding->setCurrentIndex(in.holdingTorque == HoldingTorque::LinearModel ? 0 : 1);
    }
    refreshEnabled();
    refreshLimits();
}

void ParameterPanel::refreshLimits() {
    ParameterControl* duration = m_controls.value("simulation.duration");
    ParameterControl* substeps = m_controls.value("simulation.substeps");
    const double T = m_input.period;
    // At least one sample, at most kMaxSamples.
    if (duration->setRange(T, limits::kMaxSamples * T)) {
        m_input.simulation.duration = duration->value();
    }
    const double samples = std::max(1.0, std::round(m_input.simulation.duration / T));
    if (substeps->setRange(1.0, std::max(1.0, std::floor(limits::kMaxIntegrationSteps / samples)))) {
        m_input.simulation.substeps = static_cast<int>(substeps->value());
    }
}

void ParameterPanel::refreshEnabled() {
    m_controls.value("theta0")->setEnabled(m_input.linearization == Linearization::AtTheta0);
    m_controls.value("simulation.maxTorque")->setEnabled(m_input.simulation.limitTorque);
}

} // namespace armtune::ui
