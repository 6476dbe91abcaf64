#include "gains_model.h"

#include "colors.h"
#include "format.h"

#include "accuracy.h"
#include "number_format.h"

#include <QBrush>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace armtune::ui {

namespace {

// Rows in this order; kRows follows it.
enum Row : int {
    kK1,
    kK2,
    kFeedForward,
    kPole1,
    kPole2,
    kExtraGains,
    kGainMargin,
    kPhaseMargin,
    kDelayMargin,
    kSensitivityPeak,
    kSettling,
    kRise,
    kOvershoot,
    kSteadyStateError,
    kPeakTorque,
    kCost,
    kRecovery,
    kDiagnostic,
};

/// A row's key (GainsModel::row()), its header (short: the table fits a column of 400 px at
/// 1280 x 720, issue 11.15) and the header's tool tip.
struct RowName {
    const char* key;
    const char* label;
    const char* tip;
};

const RowName kRows[] = {
    {"K1", "K1 (N m/rad)", "Gain on the angle in u = u_ff − K1 θ − K2 ω"},
    {"K2", "K2 (N m s/rad)", "Gain on the angular velocity in u = u_ff − K1 θ − K2 ω"},
    {"feed-forward", "Feed-forward\n(N m)", "The constant torque u_ff of the law"},
    {"pole 1", "Pole 1", "First closed-loop pole in the z-plane"},
    {"pole 2", "Pole 2", "Second closed-loop pole in the z-plane"},
    {"extra gains", "Extra gains",
     "An augmented law's gains on its extra states: K_u1 … K_up on the torques still on their "
     "way (N m/N m), Ki on the integral of the angle error (N m/(rad s))"},
    {"gain margin", "Gain margin", "Gain margin of the loop, at the phase crossover frequency"},
    {"phase margin", "Phase margin", "Phase margin of the loop, at the gain crossover frequency"},
    {"delay margin", "Delay margin", "The extra delay the loop tolerates, in samples and ms"},
    {"Ms", "Sensitivity Ms", "The peak of |1 / (1 + L)| over frequency"},
    {"settling", "Settling 2 % (s)",
     "Settling time: from then on the angle stays within 2 % of the step of the setpoint"},
    {"rise", "Rise 10–90 % (s)", "Rise time from 10 % to 90 % of the step"},
    {"overshoot", "Overshoot (%)", "Largest excursion past the setpoint, in % of the step"},
    {"steady-state error", "Steady-state\nerror (rad)",
     "Steady-state error: the final angle minus the setpoint, once the arm is at rest"},
    {"peak |u|", "Peak |u| (N m)", "The largest applied torque |u|"},
    {"cost J", "Cost J, eq. (17)", "The quadratic cost of the response, eq. (17)"},
    {"recovery", "Recovery (s)",
     "For each disturbance: the time until the angle is back within 2 % of the step for "
     "good"},
    {"diagnostic", "Diagnostic",
     "The deadbeat's controllability, the DARE's residual, or why a response failed"},
};
static_assert(std::size(kRows) == GainsModel::kRowCount);

// Columns in this order: the paper's, then those beyond it.
constexpr Controller kColumns[] = {
    Controller::Deadbeat, Controller::Lqr,           Controller::LqrFinite,
    Controller::None,     Controller::DeadbeatDelay, Controller::LqrDelay,
    Controller::Lqi,      Controller::MinTime,       Controller::Scheduled};
static_assert(std::size(kColumns) == GainsModel::kColumnCount);
const char* const kColumnLabels[] = {
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "Time-optimal"),
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "LQR"),
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "LQR, N steps"),
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "Open loop"), // "Uncontrolled": too wide
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "Deadbeat +τ"),
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "LQR +τ"),
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "LQI"),
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "Min. time"),
    QT_TRANSLATE_NOOP("armtune::ui::GainsModel", "Scheduled"),
};

const Row kGainRows[] = {kK1, kK2, kFeedForward, kPole1, kPole2, kExtraGains};
const Row kMarginRows[] = {kGainMargin, kPhaseMargin, kDelayMargin, kSensitivityPeak};
const Row kMetricRows[] = {kSettling,   kRise, kOvershoot, kSteadyStateError,
                           kPeakTorque, kCost, kRecovery};

QString dash() { return QStringLiteral("–"); }

/// Writes the cells of one evaluation.
class CellWriter {
public:
    explicit CellWriter(GainsModel::Cells& cells) : m_cells(cells) {}

    /// The tooltip is the text unless `tip` says more.
    void set(Row row, Controller c, const QString& text, const QString& tip = QString()) {
        GainsCell& cell = m_cells[row * GainsModel::kColumnCount + GainsModel::column(c)];
        cell.text = text;
        // A number's tip starts with all its digits: a narrow column shows fewer.
        bool number = false;
        text.toDouble(&number);
        cell.toolTip = tip.isEmpty()                   ? text
                       : number && !tip.contains(text) ? text + QStringLiteral(" — ") + tip
                                                       : tip;
    }

    void setGainsUnavailable(Controller c) {
        for (Row r : kGainRows) {
            set(r, c, dash());
        }
    }

    void setMarginsUnavailable(Controller c, const QString& tip) {
        for (Row r : kMarginRows) {
            set(r, c, dash(), tip);
        }
    }

private:
    GainsModel::Cells& m_cells;
};

/// The pair of poles to their accuracy (core's formatPolePair: "0 (double)" for the deadbeat's,
/// not the 1.4e-08i of rounding; issue 11.18), with the "−" of the window's other numbers.
std::array<QString, 2> poleTexts(const std::array<std::complex<double>, 2>& poles,
                                 double accuracy) {
    const auto texts = formatPolePair(poles, accuracy);
    std::array<QString, 2> out;
    for (std::size_t i = 0; i < 2; ++i) {
        out[i] =
            QString::fromStdString(texts[i]).replace(QStringLiteral(" - "), QStringLiteral(" − "));
    }
    return out;
}

void writeDeadbeat(CellWriter& w, const Design& d, double poleAccuracy) {
    const Controller c = Controller::Deadbeat;
    if (!d.deadbeat.ok()) {
        w.setGainsUnavailable(c);
        w.set(kDiagnostic, c, GainsModel::tr("not designed"),
              QString::fromStdString(d.deadbeat.error));
        return;
    }
    const DeadbeatDesign& db = *d.deadbeat.value;
    w.set(kK1, c, formatValue(db.K(0)));
    w.set(kK2, c, formatValue(db.K(1)));
    w.set(kFeedForward, c, formatValue(db.feedForward), GainsModel::tr("R = u_ss + K1 θr"));
    const auto poles = poleTexts(db.poles, poleAccuracy);
    w.set(kPole1, c, poles[0]);
    w.set(kPole2, c, poles[1]);
    w.set(kExtraGains, c, dash(), GainsModel::tr("no states beyond θ and ω"));
    w.set(kDiagnostic, c,
          GainsModel::tr("controllability %1").arg(formatValue(db.controllability, 3)),
          GainsModel::tr("|det[H GH]| / (C2² T³): 1 for a free mass, 0 at singular sampling; "
                         "cond([H GH]) = %1")
              .arg(formatValue(db.conditionNumber, 3)));
}

void writeLqr(CellWriter& w, const Design& d, double poleAccuracy) {
    const Controller c = Controller::Lqr;
    if (!d.lqr.ok()) {
        w.setGainsUnavailable(c);
        w.set(kDiagnostic, c, GainsModel::tr("not designed"), QString::fromStdString(d.lqr.error));
        return;
    }
    const LqrDesign& l = *d.lqr.value;
    w.set(kK1, c, formatValue(l.K(0)));
    w.set(kK2, c, formatValue(l.K(1)));
    w.set(kFeedForward, c, formatValue(l.feedForward), GainsModel::tr("u_ff = u_ss + K1 θr"));
    const auto poles = poleTexts(l.poles, poleAccuracy);
    w.set(kPole1, c, poles[0]);
    w.set(kPole2, c, poles[1]);
    w.set(kExtraGains, c, dash(), GainsModel::tr("no states beyond θ and ω"));
    w.set(kDiagnostic, c, GainsModel::tr("DARE residual %1").arg(formatValue(l.residual, 2)),
          GainsModel::tr("Relative residual of the discrete algebraic Riccati equation"));
}

void writeFiniteLqr(CellWriter& w, const Design& d) {
    const Controller c = Controller::LqrFinite;
    if (!d.finiteLqr.ok()) {
        w.setGainsUnavailable(c);
        w.set(kDiagnostic, c, dash());
        return;
    }
    const FiniteHorizonLqr& f = *d.finiteLqr.value;
    w.set(kK1, c, formatValue(f.gains.front()(0)));
    w.set(kK2, c, formatValue(f.gains.front()(1)));
    w.set(kFeedForward, c, formatValue(f.feedForward.front()));
    w.set(kPole1, c, dash(), GainsModel::tr("time-varying"));
    w.set(kPole2, c, dash(), GainsModel::tr("time-varying"));
    w.set(kExtraGains, c, dash(), GainsModel::tr("no states beyond θ and ω"));
    const QString diagnostic =
        d.lqr.ok()
            ? GainsModel::tr("|F(0) − P|/|P| = %1")
                  .arg(formatValue((f.F0 - d.lqr.value->P).norm() / d.lqr.value->P.norm(), 2))
            : GainsModel::tr("N = %1").arg(f.horizon());
    w.set(kDiagnostic, c, diagnostic);
}

void writeUncontrolled(CellWriter& w, const Design& d) {
    const Controller c = Controller::None;
    w.setGainsUnavailable(c);
    w.set(kFeedForward, c, formatValue(d.holdingTorque), GainsModel::tr("step torque u = u_ss"));
    w.set(kDiagnostic, c, GainsModel::tr("open loop"));
}

/// "0.5 ± 0.1i" for a pole to `accuracy`, with the window's "−".
QString poleText(std::complex<double> z, double accuracy) {
    return QString::fromStdString(formatComplexToAccuracy(z, accuracy, 6))
        .replace(QStringLiteral(" - "), QStringLiteral(" − "));
}

/// The accuracy of n closed-loop poles that may coincide: a pole of multiplicity n (the
/// delay-compensated deadbeat's n-fold pole at 0) moves by up to (e |A|)^(1/n) under a rounding
/// e of the closed-loop matrix A, taken as 64 ulps of a matrix of norm 1 (its entries in the
/// z-plane's scale, as for the paper's laws in closedLoopPoleAccuracy()).
double multiplePoleAccuracy(std::size_t n) {
    return std::pow(64.0 * DBL_EPSILON, 1.0 / static_cast<double>(std::max<std::size_t>(n, 1)));
}

/// The closed-loop poles of an augmented law: two as the paper's laws' pair; more (the delayed
/// torques' or the integrator's) as the spectral radius and their count, every pole in the tips.
void writePoles(CellWriter& w, Controller c, const std::vector<std::complex<double>>& poles) {
    const double accuracy = multiplePoleAccuracy(poles.size());
    if (poles.size() == 2) {
        const auto pair = poleTexts({poles[0], poles[1]}, accuracy);
        w.set(kPole1, c, pair[0]);
        w.set(kPole2, c, pair[1]);
        return;
    }
    QStringList all;
    double radius = 0.0;
    for (const std::complex<double>& z : poles) {
        all << poleText(z, accuracy);
        radius = std::max(radius, std::abs(z));
    }
    const QString tip = GainsModel::tr("The %1 closed-loop poles in the z-plane: %2")
                            .arg(poles.size())
                            .arg(all.join(QStringLiteral("; ")));
    w.set(kPole1, c,
          GainsModel::tr("|z| ≤ %1")
              .arg(QString::fromStdString(formatToAccuracy(radius, accuracy, 4))),
          GainsModel::tr("Spectral radius, the largest |z|. %1").arg(tip));
    w.set(kPole2, c, GainsModel::tr("%1 poles").arg(poles.size()), tip);
}

/// The diagnostic cell of a controller whose switch is off, naming the switch.
void writeOff(CellWriter& w, Controller c) {
    w.set(kDiagnostic, c, GainsModel::tr("off"),
          GainsModel::tr("Off: switch it on in the Controllers tab (%1)")
              .arg(QString::fromLatin1(controllerSwitchFlag(c))));
}

/// A law on an augmented state (docs/method.md section 11): the delay-compensated deadbeat and
/// LQR, the LQR with integral action.
void writeAugmented(CellWriter& w, Controller c, const Outcome<AugmentedDesign>& outcome) {
    if (outcome.off) {
        w.setGainsUnavailable(c);
        writeOff(w, c);
        return;
    }
    if (!outcome.ok()) {
        w.setGainsUnavailable(c);
        w.set(kDiagnostic, c, GainsModel::tr("not designed"),
              QString::fromStdString(outcome.error));
        return;
    }
    const AugmentedDesign& a = *outcome.value;
    w.set(kK1, c, formatValue(a.K(0)));
    w.set(kK2, c, formatValue(a.K(1)));
    w.set(kFeedForward, c, formatValue(a.feedForward),
          c == Controller::Lqi
              ? GainsModel::tr("c: the LQR's u_ff, which its reference loop feeds forward")
              : GainsModel::tr("c: holds (θr, 0) with u = u_ss"));
    writePoles(w, c, a.poles);
    QStringList extra;
    for (Eigen::Index i = 2; i < a.K.size(); ++i) {
        extra << formatValue(a.K(i), 6);
    }
    if (extra.isEmpty()) {
        w.set(kExtraGains, c, dash(), GainsModel::tr("no delay: no torque on its way"));
    } else if (c == Controller::Lqi) {
        w.set(kExtraGains, c, GainsModel::tr("Ki %1").arg(extra.join(QStringLiteral(", "))),
              GainsModel::tr("Ki = %1 N m/(rad s), on the integral of θ − θ̂ (θ̂: the LQR's "
                             "response on the model)")
                  .arg(formatValue(a.K(2))));
    } else {
        QStringList named;
        for (Eigen::Index i = 2; i < a.K.size(); ++i) {
            named << GainsModel::tr("K_u%1 = %2").arg(i - 1).arg(formatValue(a.K(i)));
        }
        w.set(kExtraGains, c, GainsModel::tr("Ku %1").arg(extra.join(QStringLiteral(", "))),
              GainsModel::tr("On the torques u(k−1) … u(k−%1) still on their way: %2")
                  .arg(a.memory)
                  .arg(named.join(QStringLiteral(", "))));
    }
    if (c == Controller::DeadbeatDelay) {
        w.set(kDiagnostic, c, GainsModel::tr("at rest in %1 samples").arg(a.reachSamples),
              GainsModel::tr("2 + p samples to (θr, 0) on the delayed linear model (p = %1); "
                             "cond of the controllability matrix %2")
                  .arg(a.memory)
                  .arg(formatValue(a.conditionNumber, 3)));
    } else {
        w.set(kDiagnostic, c, GainsModel::tr("DARE residual %1").arg(formatValue(a.residual, 2)),
              GainsModel::tr("Relative residual of the augmented Riccati equation, after %1 "
                             "iterations")
                  .arg(a.iterations));
    }
}

/// The scheduled LQR: its gains at the setpoint (the schedule's last point) with its poles on
/// the model linearized there; the schedule's points in the tips.
void writeScheduled(CellWriter& w, const Evaluation& e) {
    const Controller c = Controller::Scheduled;
    const Outcome<GainSchedule>& outcome = e.design.scheduled;
    if (outcome.off || !outcome.ok()) {
        w.setGainsUnavailable(c);
        if (outcome.off) {
            writeOff(w, c);
        } else {
            w.set(kDiagnostic, c, GainsModel::tr("not designed"),
                  QString::fromStdString(outcome.error));
        }
        return;
    }
    const GainSchedule& s = *outcome.value;
    QStringList points;
    for (std::size_t i = 0; i < s.angles.size(); ++i) {
        points << GainsModel::tr("θ0 %1 rad: K [%2, %3], u_ff %4")
                      .arg(formatValue(s.angles[i], 4), formatValue(s.gains[i](0), 5),
                           formatValue(s.gains[i](1), 5), formatValue(s.feedForward[i], 5));
    }
    const QString schedule =
        GainsModel::tr("At the setpoint (the last of %1 points); the schedule:\n%2")
            .arg(s.angles.size())
            .arg(points.join(QLatin1Char('\n')));
    const Eigen::RowVector2d& K = s.gains.back();
    w.set(kK1, c, formatValue(K(0)), schedule);
    w.set(kK2, c, formatValue(K(1)), schedule);
    w.set(kFeedForward, c, formatValue(s.feedForward.back()), schedule);
    const LinearModel there = linearize(e.input.arm, e.input.setpoint);
    const DiscreteModel sampled = discretize(there, e.input.period);
    const Eigen::Matrix2d closed = sampled.G - sampled.H * K;
    const Eigen::Vector2cd z = closed.eigenvalues();
    const auto poles = poleTexts({z(0), z(1)}, closedLoopPoleAccuracy(sampled, K, 0.0));
    const QString at = GainsModel::tr("On the model linearized at the setpoint");
    w.set(kPole1, c, poles[0], at);
    w.set(kPole2, c, poles[1], at);
    w.set(kExtraGains, c, dash(), GainsModel::tr("no states beyond θ and ω"));
    w.set(kDiagnostic, c, GainsModel::tr("%1 points").arg(s.angles.size()), schedule);
}

/// The minimum-time law: a torque sequence re-solved every sample, no gain where it acts (its
/// holding LQR's margins are its margins).
void writeMinTime(CellWriter& w, const Design& d) {
    const Controller c = Controller::MinTime;
    w.setGainsUnavailable(c);
    const QString error = QString::fromStdString(designError(d, c));
    if (controllerOff(d, c)) {
        writeOff(w, c);
    } else if (!error.isEmpty()) {
        w.set(kDiagnostic, c, GainsModel::tr("not designed"), error);
    } else {
        w.set(kDiagnostic, c, dash(), GainsModel::tr("a torque sequence, then the LQR holds"));
    }
}

/// "1.387 at 31.42 rad/s".
QString atFrequency(const QString& value, double omega) {
    return GainsModel::tr("%1 at %2 rad/s").arg(value, formatValue(omega, 4));
}

/// The margins of one loop (docs/method.md section 8), "–" where a margin is infinite or
/// does not exist; an unstable loop has none.
void writeLoopMargins(CellWriter& w, Controller c, const LoopMargins& m, double delay) {
    const QString with =
        delay > 0.0
            ? GainsModel::tr(" with the %1 ms computation delay").arg(formatWhole(delay * 1e3, 4))
            : QString();
    if (!m.stable) {
        const QString tip =
            GainsModel::tr("The closed loop%1 is not stable: its margins do not apply").arg(with);
        w.setMarginsUnavailable(c, tip);
        w.set(kGainMargin, c, GainsModel::tr("unstable loop"), tip);
        return;
    }
    const QString lower =
        m.lowerGainMargin
            ? GainsModel::tr("lower gain margin %1")
                  .arg(atFrequency(formatValue(*m.lowerGainMargin, 4), *m.lowerGainMarginFrequency))
            : GainsModel::tr("no lower gain margin (stable down to k → 0)");
    if (m.gainMargin) {
        w.set(kGainMargin, c, atFrequency(formatValue(*m.gainMargin, 4), *m.gainMarginFrequency),
              GainsModel::tr("The loop%1 stays stable for the gain k K, k up to %2; %3")
                  .arg(with, formatValue(*m.gainMargin, 6), lower));
    } else {
        w.set(kGainMargin, c, dash(),
              GainsModel::tr("Stable for every gain k K with k > 1 (up to 10⁶)%1; %2")
                  .arg(with, lower));
    }
    if (m.phaseMargin) {
        QStringList crossovers;
        for (const Crossover& x : m.crossovers) {
            crossovers << GainsModel::tr("%1 at %2 rad/s")
                              .arg(formatDegrees(x.phaseMargin, true), formatValue(x.frequency, 4));
        }
        w.set(kPhaseMargin, c, atFrequency(formatDegrees(*m.phaseMargin), *m.phaseMarginFrequency),
              GainsModel::tr("Phase margin of each gain crossover |L| = 1%1: %2")
                  .arg(with, crossovers.join(QStringLiteral("; "))));
    } else {
        w.set(kPhaseMargin, c, dash(), GainsModel::tr("|L| never crosses 1: no gain crossover"));
    }
    if (m.delayMargin) {
        w.set(kDelayMargin, c,
              GainsModel::tr("%1 samples, %2 ms")
                  .arg(formatWhole(*m.delayMarginSamples), formatWhole(*m.delayMargin * 1e3)),
              GainsModel::tr("The extra delay the loop%1 tolerates before it loses stability")
                  .arg(with));
    } else {
        w.set(kDelayMargin, c, dash(), GainsModel::tr("no gain crossover: no delay margin"));
    }
    w.set(kSensitivityPeak, c, formatValue(m.sensitivityPeak, 4),
          GainsModel::tr("max |1 / (1 + L)| = %1 at %2 rad/s; modulus margin 1/Ms = %3")
              .arg(formatValue(m.sensitivityPeak, 6), formatValue(m.sensitivityPeakFrequency, 4),
                   formatValue(m.modulusMargin, 4)));
}

void writeMargins(CellWriter& w, const Evaluation& e) {
    const double delay = e.input.sensor.delay;
    for (Controller c : kControllers) {
        if (c == Controller::None || c == Controller::LqrFinite) {
            continue;
        }
        if (const std::optional<LoopMargins>& m = e.margins.of(c)) {
            writeLoopMargins(w, c, *m, delay);
        } else {
            const bool designed = !controllerOff(e.design, c) && designError(e.design, c).empty();
            w.setMarginsUnavailable(c, designed ? GainsModel::tr("not computed for this law yet")
                                                : GainsModel::tr("not designed"));
        }
    }
    w.setMarginsUnavailable(Controller::LqrFinite,
                            GainsModel::tr("time-varying gains: no frequency-domain margins"));
    w.setMarginsUnavailable(Controller::None, GainsModel::tr("open loop"));
}

/// The metrics of each response on `plant`; a diverged response overrides the diagnostic.
void writeMetrics(CellWriter& w, const Evaluation& e, Plant plant) {
    const SimulationOptions& sim = e.input.simulation;
    const QString limit = sim.limitTorque
                              ? QStringLiteral(" (u_max %1)").arg(formatValue(sim.maxTorque, 4))
                              : QString();
    for (Controller c : kControllers) {
        const Response& r = e.response(c, plant);
        if (!r.result.ok()) {
            for (Row row : kMetricRows) {
                w.set(row, c, dash());
            }
            continue;
        }
        const ResponseMetrics& m = r.metrics;
        w.set(kSettling, c, formatOptional(m.settlingTime, 4));
        w.set(kRise, c, formatOptional(m.riseTime, 4));
        // Below their accuracy they are rounding, and read 0 (not -2.22e-16; issue 11.18).
        auto toAccuracy = [](const std::optional<double>& x, double accuracy) {
            return x ? QString::fromStdString(formatToAccuracy(*x, accuracy, 3)) : dash();
        };
        w.set(kOvershoot, c, toAccuracy(m.overshoot, m.overshootAccuracy));
        w.set(kSteadyStateError, c, toAccuracy(m.steadyStateError, m.steadyStateErrorAccuracy));
        w.set(kPeakTorque, c, formatValue(m.peakTorque, 5) + limit);
        w.set(kCost, c, formatValue(m.cost, 5));
        QStringList recovery;
        for (const auto& t : m.recoveryTimes) {
            recovery << formatOptional(t, 3);
        }
        w.set(kRecovery, c, recovery.isEmpty() ? dash() : recovery.join(QStringLiteral(" / ")));
        if (r.result.value->status == SimulationStatus::Diverged) {
            w.set(kDiagnostic, c, GainsModel::tr("diverged"),
                  QString::fromStdString(r.result.value->message));
        }
    }
}

/// "settling ≤ 0.8 s", "GM ≥ 2": the window's short form of a requirement (the row headers
/// keep the table within its column), "robust" on a second line.
QString requirementHeader(const Requirement& r) {
    const QString unit = QString::fromUtf8(requirementUnit(r));
    QString text = QString::fromUtf8(requirementShortName(r.kind)) +
                   (isUpperBound(r.kind) ? QStringLiteral(" ≤ ") : QStringLiteral(" ≥ ")) +
                   formatValue(r.bound, 4) +
                   (unit.isEmpty()  ? QString()
                    : unit == "deg" ? QStringLiteral("°")
                                    : " " + unit);
    return r.robust ? text + GainsModel::tr("\nrobust") : text;
}

/// One requirement's row over the controllers' verdicts (Evaluation::requirements).
RequirementRow requirementRow(const Evaluation& e, const Requirement& r, std::size_t index) {
    RequirementRow row;
    row.header = requirementHeader(r);
    row.headerTip = QString::fromUtf8(requirementName(r.kind)) + ": " +
                    QString::fromStdString(requirementExpression(r)) +
                    (r.robust ? GainsModel::tr(": on every arm of the box (Real arm tab), the "
                                               "worst counts")
                              : QString()) +
                    GainsModel::tr("; measured on the nonlinear arm, margins on the model (a "
                                   "robust one's on each arm's loop)");
    for (Controller c : kControllers) {
        const std::vector<RequirementResult>& verdicts = e.requirementsOf(c);
        GainsCell& cell = row.cells[static_cast<std::size_t>(c)];
        if (index >= verdicts.size()) {
            cell.text = dash();
            cell.toolTip = GainsModel::tr("no response");
            continue;
        }
        const RequirementResult& v = verdicts[index];
        const bool infinite = v.measure.value && std::isinf(*v.measure.value);
        const QString value = !v.measure.value ? dash()
                              : infinite       ? QStringLiteral("∞")
                                               : formatValue(*v.measure.value, 4);
        cell.text = (v.pass ? QStringLiteral("✓ ") : QStringLiteral("✗ ")) + value;
        QString tip = (v.pass ? GainsModel::tr("PASS") : GainsModel::tr("FAIL")) + ": " +
                      QString::fromStdString(measureText(v)) + GainsModel::tr(", bound ") +
                      formatValue(r.bound, 6) + " " + QString::fromUtf8(requirementUnit(r));
        if (!v.pass && v.measure.value) {
            tip += GainsModel::tr(", misses by %1 %").arg(formatValue(100.0 * v.violation, 3));
        }
        if (r.robust) {
            tip += GainsModel::tr("; worst of %1 arms at %2")
                       .arg(v.points)
                       .arg(QString::fromStdString(v.where));
        }
        cell.toolTip = tip;
        row.verdicts[static_cast<std::size_t>(c)] = v.pass ? 1 : -1;
    }
    return row;
}

/// Every cell of the columns of `e`, its metrics on `metricsPlant`.
void writeCells(GainsModel::Cells& cells, const Evaluation& e, Plant metricsPlant) {
    CellWriter w(cells);
    writeDeadbeat(w, e.design, e.diagnostics.deadbeat ? e.diagnostics.deadbeat->poleAccuracy : 0.0);
    writeLqr(w, e.design, e.diagnostics.lqr ? e.diagnostics.lqr->poleAccuracy : 0.0);
    writeFiniteLqr(w, e.design);
    writeUncontrolled(w, e.design);
    writeAugmented(w, Controller::DeadbeatDelay, e.design.deadbeatDelay);
    writeAugmented(w, Controller::LqrDelay, e.design.lqrDelay);
    writeAugmented(w, Controller::Lqi, e.design.lqi);
    writeMinTime(w, e.design);
    writeScheduled(w, e);
    writeMargins(w, e);
    writeMetrics(w, e, metricsPlant);
}

} // namespace

GainsModel::GainsModel(QObject* parent) : QAbstractTableModel(parent) {}

void GainsModel::setRequirementRows(const Evaluation& e) {
    std::vector<RequirementRow> rows;
    for (const Requirement& r : e.input.requirements) {
        if (r.enabled) {
            rows.push_back(requirementRow(e, r, rows.size()));
        }
    }
    const int before = static_cast<int>(m_requirements.size());
    const int after = static_cast<int>(rows.size());
    if (after < before) {
        beginRemoveRows(QModelIndex(), kRowCount + after, kRowCount + before - 1);
        m_requirements.resize(rows.size());
        endRemoveRows();
    } else if (after > before) {
        beginInsertRows(QModelIndex(), kRowCount + before, kRowCount + after - 1);
        m_requirements.resize(rows.size());
        endInsertRows();
    }
    for (int i = 0; i < after; ++i) {
        RequirementRow& old = m_requirements[static_cast<std::size_t>(i)];
        RequirementRow& now = rows[static_cast<std::size_t>(i)];
        const bool header = old.header != now.header || old.headerTip != now.headerTip;
        bool cells = old.verdicts != now.verdicts;
        for (std::size_t c = 0; c < now.cells.size(); ++c) {
            cells = cells || old.cells[c].text != now.cells[c].text ||
                    old.cells[c].toolTip != now.cells[c].toolTip;
        }
        old = std::move(now);
        if (header) {
            emit headerDataChanged(Qt::Vertical, kRowCount + i, kRowCount + i);
        }
        if (cells) {
            emit dataChanged(index(kRowCount + i, 0), index(kRowCount + i, kColumnCount - 1));
        }
    }
}

void GainsModel::setEvaluation(const Evaluation& e, Plant metricsPlant) {
    Cells cells;
    writeCells(cells, e, metricsPlant);
    setPinnedPlant(metricsPlant);
    // One dataChanged() a changed cell, as QTableWidget did: a view repaints those cells
    // alone (for a range, Qt 6.4's views repaint the whole viewport).
    static const QList<int> kText = {Qt::DisplayRole};
    static const QList<int> kTip = {Qt::ToolTipRole};
    static const QList<int> kBoth = {Qt::DisplayRole, Qt::ToolTipRole};
    for (int r = 0; r < kRowCount; ++r) {
        for (int c = 0; c < kColumnCount; ++c) {
            GainsCell& old = m_cells[offset(r, c)];
            GainsCell& now = cells[offset(r, c)];
            const bool text = old.text != now.text || old.text.isNull() != now.text.isNull();
            const bool tip = old.toolTip != now.toolTip;
            if (text || tip) {
                old.text.swap(now.text);
                old.toolTip.swap(now.toolTip);
                const QModelIndex i = index(r, c);
                emit dataChanged(i, i, text && tip ? kBoth : text ? kText : kTip);
            }
        }
    }
    setRequirementRows(e);
}

int GainsModel::row(const QString& key) {
    for (int r = 0; r < kRowCount; ++r) {
        if (key == QLatin1String(kRows[r].key)) {
            return r;
        }
    }
    return -1;
}

int GainsModel::column(Controller c) {
    for (int i = 0; i < kColumnCount; ++i) {
        if (kColumns[i] == c) {
            return i;
        }
    }
    return 0;
}

QString GainsModel::text(const QString& rowKey, Controller c) const {
    const int r = row(rowKey);
    return r < 0 ? QString() : cell(r, column(c)).text;
}

int GainsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kRowCount + static_cast<int>(m_requirements.size());
}

int GainsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount * (1 + pinnedCount());
}

QVariant GainsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.model() != this) {
        return QVariant();
    }
    if (index.row() >= kRowCount) { // a requirement's row: the current design's columns only
        if (index.column() >= kColumnCount) {
            return QVariant();
        }
        const RequirementRow& r = m_requirements[static_cast<std::size_t>(index.row() - kRowCount)];
        const auto c = static_cast<std::size_t>(kColumns[index.column()]);
        switch (role) {
        case Qt::DisplayRole:
            return r.cells[c].text;
        case Qt::ToolTipRole:
            return r.cells[c].toolTip;
        case Qt::ForegroundRole:
            return r.verdicts[c] == 0 ? QVariant()
                                      : QBrush(r.verdicts[c] > 0 ? colors::pass() : colors::fail());
        default:
            return QVariant();
        }
    }
    const GainsCell& c = cell(index.row(), index.column());
    if (c.text.isNull()) {
        return QVariant();
    }
    switch (role) {
    case Qt::DisplayRole:
        return c.text;
    case Qt::ToolTipRole:
        return c.toolTip;
    case Qt::BackgroundRole:
        return index.column() >= kColumnCount ? QVariant(QBrush(pinnedCellBackground()))
                                              : QVariant();
    default:
        return QVariant();
    }
}

void GainsModel::multiData(const QModelIndex& index, QModelRoleDataSpan roleDataSpan) const {
    // The delegate asks for seven roles a cell at each paint and each measure: one look-up.
    if (index.isValid() && index.row() >= kRowCount) { // a requirement's row: data()
        for (QModelRoleData& roleData : roleDataSpan) {
            roleData.setData(data(index, roleData.role()));
        }
        return;
    }
    const GainsCell* c =
        index.isValid() && index.model() == this ? &cell(index.row(), index.column()) : nullptr;
    for (QModelRoleData& roleData : roleDataSpan) {
        if (!c || c->text.isNull()) {
            roleData.clearData();
        } else if (roleData.role() == Qt::DisplayRole) {
            roleData.setData(c->text);
        } else if (roleData.role() == Qt::ToolTipRole) {
            roleData.setData(c->toolTip);
        } else if (roleData.role() == Qt::BackgroundRole && index.column() >= kColumnCount) {
            roleData.setData(QBrush(pinnedCellBackground())); // a pinned design's block
        } else {
            roleData.clearData();
        }
    }
}

QVariant GainsModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation == Qt::Vertical) {
        if (section >= 0 && section < kRowCount && role == Qt::DisplayRole) {
            return tr(kRows[section].label);
        }
        if (section >= 0 && section < kRowCount && role == Qt::ToolTipRole) {
            return tr(kRows[section].tip);
        }
        if (section >= kRowCount && section < rowCount()) {
            const RequirementRow& r = m_requirements[static_cast<std::size_t>(section - kRowCount)];
            if (role == Qt::DisplayRole) {
                return r.header;
            }
            if (role == Qt::ToolTipRole) {
                return r.headerTip;
            }
        }
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    if (section < 0 || section >= columnCount()) {
        return QVariant();
    }
    if (section >= kColumnCount) {
        return pinnedHeader(section, role);
    }
    const Controller c = kColumns[section];
    switch (role) {
    case Qt::DisplayRole:
        return tr(kColumnLabels[section]);
    case Qt::ForegroundRole:
        return QBrush(controllerColor(c));
    case Qt::ToolTipRole:
        return controllerName(c);
    default:
        return QVariant();
    }
}

void GainsModel::computeCells(Cells& cells, const Evaluation& e, Plant metricsPlant) {
    writeCells(cells, e, metricsPlant);
}

} // namespace armtune::ui
