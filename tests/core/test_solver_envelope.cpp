// Solvers always answer (issue 17): every iterative computation, fed the envelope of extreme
// designs, gives an answer or a message in words within a wall time derived from its budget,
// and nothing that is not finite reaches a value or a report. The designs: the validation
// limits of every numeric field one at a time (core/fields.cpp), then corners drawn from the
// weights at their limits, theta_0 where C1 is positive, zero and negative, the sampling
// period at its limits, singular and within 1e-9 and 1e-6 of singular, delays up to 3 T and
// the torque limit tight, loose and below the holding torque. Every controller is on. The
// solvers and their budgets (README, "Solver budgets"):
// * the DARE (the LQR, the delay-compensated LQR, the LQI, every point of the schedule):
//   doubling, Newton and polishing steps; a failure says what each reached;
// * the minimum-time LP search (Clp, per LP an iteration and a time budget) and the nonlinear
//   refinement (kMinTimeNonlinearIterations); a failure says what was reached;
// * the margins' root refinement and golden-section search (bounded loops);
// * the tuner (NLopt, evaluations and TuneSpec::maxSeconds);
// * the robustness map, the Monte Carlo study and the explorer (finite grids of the above).
// The texts checked: the warnings, the design, margins, robustness, mintime, check, tune,
// explore and codegen reports, in each of their formats.
// The test takes about 2 s in the normal build; under the sanitizers it samples a fourth of
// the designs (test::kSanitized).

#include "bad_words.h"
#include "sanitizer.h"

#include "codegen.h"
#include "deadbeat.h"
#include "evaluation.h"
#include "explorer.h"
#include "fields.h"
#include "lqr.h"
#include "min_time_study.h"
#include "number_format.h"
#include "report.h"
#include "report_min_time.h"
#include "report_requirements.h"
#include "robustness.h"
#include "tuner.h"
#include "validation.h"

#include <QTest>

#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace armtune;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// The wall-time bounds, each from its solver's budget with room for the sanitizer builds
// (20 to 80 times slower than the normal build).
// A minimum-time search solves at most 2 log2(1000) + 1 = 21 LPs (the exponential search and
// the bisection), each within kMinTimeLpSeconds; the rest of a design is bounded loops.
constexpr int kSearchLps = 21;
const double kMinTimeBound = kSearchLps * kMinTimeLpSeconds + 10.0;
/// One evaluation: the design (with one minimum-time search) and 18 short responses.
const double kEvaluationBound = kMinTimeBound + 10.0;
/// The DARE: at most 100 + 200 + 200 + 8 steps on at most 8 x 8 matrices (microseconds each).
constexpr double kDareBound = 2.0;
/// The tuner's time budget in the corners, and the slack of one evaluation past it.
constexpr double kTuneSeconds = 30.0;
constexpr double kEvaluationSlack = 5.0;

/// The design every envelope point starts from: the paper's arm with every controller on, the
/// torque limit on, a fractional delay, a disturbance, two requirements and a short response.
DesignInput base() {
    DesignInput in = presetInput(Preset::Paper);
    in.controllers.compensateDelay = true;
    in.controllers.lqi = true;
    in.controllers.minTime = true;
    in.controllers.scheduled = true;
    in.controllers.schedulePoints = 5;
    in.simulation.limitTorque = true;
    in.simulation.maxTorque = 2.0;
    in.simulation.substeps = 2;
    in.sensor.delay = 0.05;
    in.requirements = {{RequirementKind::Settling, 2.0, false, false, true},
                       {RequirementKind::PhaseMargin, 30.0, false, false, true}};
    return in;
}

/// A short response for the period of `in` (40 samples, the disturbance at the 20th), the
/// delays within 3 T; `keep` is the key of a field under test, left as it was set.
void shorten(DesignInput& in, const std::string& keep = "") {
    const double T = in.period;
    if (keep != "simulation.duration") {
        in.simulation.duration = 40.0 * T;
    }
    in.disturbances = {{20.0 * T, 0.1, DisturbanceUnit::FractionOfSetpoint}};
    if (keep != "sensor.delay") {
        in.sensor.delay = std::min(in.sensor.delay, 3.0 * T);
    }
    if (keep != "robust.delayMax") {
        in.robust.delayMax = std::min(in.robust.delayMax, 3.0 * T);
    }
    clampToLimits(in);
}

struct Point {
    std::string name;
    DesignInput input;
};

/// Every numeric field at the two ends of its range, the others at base(). The duration's end
/// is its sample count (a cost, not a numerical corner): it is taken at 400 samples.
std::vector<Point> fieldLimits() {
    std::vector<Point> points;
    for (const FieldSpec& f : designFields()) {
        if (!f.isNumeric()) {
            continue;
        }
        for (const double v : {f.range.min, f.range.max}) {
            DesignInput in = base();
            f.setSwitch(in, true);
            const bool duration = std::string(f.key) == "simulation.duration";
            f.set(in, duration ? std::min(v, 400.0 * in.period) : v);
            shorten(in, f.key);
            points.push_back({std::string(f.key) + " = " + formatNumber(f.get(in)), in});
        }
    }
    return points;
}

/// The corners: `count` designs whose every dimension is drawn from its extremes (seeded).
std::vector<Point> corners(int count) {
    const FieldRange q = findField("q1")->range, r = findField("r")->range;
    const FieldRange qi = findField("controllers.qi")->range;
    const FieldRange T = findField("period")->range;
    struct Weights {
        double q1, q2, r;
    };
    const std::vector<Weights> weights = {
        {q.max, q.max, r.min}, {1e-6, 1e-6, r.max}, {0.0, 0.0, r.min},    {q.max, 0.0, r.max},
        {0.0, q.max, r.min},   {4.0, 1.0, 1.0},     {q.max, q.max, r.max}};
    const std::vector<double> theta0 = {0.0, 0.5 * kPi, 2.0, kPi, -1.2}; // C1 > 0, 0, < 0
    // The period: the paper's, the limits, singular, and 1e-9 and 1e-6 away (relative).
    const std::vector<double> period = {0.1, T.min, T.max, -1.0, -1.0 - 1e-9, -1.0 - 1e-6};
    const std::vector<double> delay = {0.0, 0.5, 1.0, 2.5, 3.0}; // in T
    const std::vector<double> limit = {1.001, 1e6, 0.5};         // of the holding torque
    std::mt19937_64 rng(17);
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    std::vector<Point> points;
    for (int i = 0; i < count; ++i) {
        DesignInput in = base();
        const Weights w = weights[pick(weights.size())];
        in.q1 = w.q1;
        in.q2 = w.q2;
        in.r = w.r;
        in.controllers.qi = pick(2) == 0 ? qi.min : qi.max;
        in.linearization = Linearization::AtTheta0;
        in.theta0 = theta0[pick(theta0.size())];
        in.setpoint = in.theta0 + 0.3;
        in.arm.damping = pick(2) == 0 ? 0.0 : 1e-3;
        double p = period[pick(period.size())];
        if (p < 0.0) { // the deadbeat's singular period nearest 0.1 s, where there is one
            const LinearModel m = linearize(in.arm, in.theta0);
            const std::vector<double> singular = singularPeriods(m, 0.1, 1);
            p = singular.empty() || singular[0] > T.max ? 0.1 : singular[0] * -p;
        }
        in.period = p;
        in.sensor.delay = delay[pick(delay.size())] * p;
        in.robust.delayMax = in.sensor.delay;
        const double hold = std::abs(gravityTorque(in.arm, in.setpoint));
        in.simulation.maxTorque = std::max(1e-6, hold * limit[pick(limit.size())]);
        in.simulation.initialAngle = in.theta0;
        shorten(in, "sensor.delay");
        std::ostringstream name;
        name << "corner " << i << ": q " << in.q1 << "," << in.q2 << " r " << in.r << " qi "
             << in.controllers.qi << " th0 " << in.theta0 << " T " << in.period << " delay "
             << in.sensor.delay << " umax " << in.simulation.maxTorque;
        points.push_back({name.str(), in});
    }
    return points;
}

/// What the envelope found, for the log and the non-vacuity checks.
struct Counts {
    int designs = 0, refused = 0, designed = 0, controllerErrors = 0, dareErrors = 0;
    int minTimeSolved = 0, minTimeUnreachable = 0, refinedConverged = 0, refinedNot = 0;
    int reports = 0, tuned = 0;
    std::map<std::string, double> slowest;      ///< the longest wall time per solver, s
    std::map<std::string, std::string> example; ///< one message of each kind, for the log
    void time(const std::string& what, double seconds) {
        slowest[what] = std::max(slowest[what], seconds);
    }
};

class Checker {
public:
    explicit Checker(Counts& counts) : m_counts(counts) {}

    std::vector<std::string> failures;

    void fail(const std::string& where, const std::string& what) {
        failures.push_back(where + ": " + what);
    }

    /// A text a user reads: no "nan", "inf" or negative count (test::badWordAt()).
    void text(const std::string& where, const std::string& what, const std::string& t) {
        ++m_counts.reports;
        if (const std::size_t at = test::badWordAt(t); at != std::string::npos) {
            fail(where, what + ": \"..." + t.substr(at < 60 ? 0 : at - 60, 120) + "...\"");
        }
    }

    void finite(const std::string& where, const std::string& what, double x) {
        if (!std::isfinite(x)) {
            fail(where, what + " is not finite");
        }
    }

    void finite(const std::string& where, const std::string& what, const std::optional<double>& x) {
        if (x) {
            finite(where, what, *x);
        }
    }

    /// A controller's design error: in words, and a DARE's says what its iterations reached.
    void designErrorText(const std::string& where, const std::string& error) {
        ++m_counts.controllerErrors;
        text(where, "design error", error);
        const bool dare = error.find("Riccati") != std::string::npos ||
                          error.find("stabilizing solution") != std::string::npos;
        if (dare) {
            ++m_counts.dareErrors;
            m_counts.example.emplace(error.substr(0, 20), error);
            if (error.find(" iteration") == std::string::npos &&
                error.find("could not start") == std::string::npos &&
                error.find("overflowed") == std::string::npos) {
                fail(where, "a DARE error without what its iterations reached: " + error);
            }
        }
    }

    void margins(const std::string& where, const std::optional<LoopMargins>& m) {
        if (!m) {
            return;
        }
        finite(where, "gain margin", m->gainMargin);
        finite(where, "gain margin frequency", m->gainMarginFrequency);
        finite(where, "lower gain margin", m->lowerGainMargin);
        finite(where, "phase margin", m->phaseMargin);
        finite(where, "delay margin", m->delayMargin);
        finite(where, "sensitivity peak", m->sensitivityPeak);
        finite(where, "modulus margin", m->modulusMargin);
        for (const Crossover& c : m->crossovers) {
            finite(where, "crossover", c.frequency);
            finite(where, "crossover phase margin", c.phaseMargin);
        }
    }

    void evaluation(const std::string& where, const Evaluation& e) {
        const Design& d = e.design;
        for (Controller c : kControllers) {
            if (const std::string& why = designError(d, c); !why.empty()) {
                designErrorText(where, why);
            }
        }
        for (const Response& r : e.responses) {
            if (!r.result.ok()) {
                continue;
            }
            const SimulationResult& s = *r.result.value;
            for (const std::vector<double>* v : {&s.time, &s.angle, &s.velocity, &s.torque}) {
                for (double x : *v) {
                    if (!std::isfinite(x)) {
                        fail(where, std::string("a response of ") + toString(r.controller) +
                                        " is not finite");
                        break;
                    }
                }
            }
            if (s.status != SimulationStatus::Completed && s.message.empty()) {
                fail(where, "a response stopped without a message");
            }
        }
        for (const std::string& w : e.warnings()) {
            text(where, "warning", w);
        }
        for (ReportFormat f : {ReportFormat::Json, ReportFormat::Csv, ReportFormat::Markdown}) {
            text(where, std::string("design report ") + enumName(f), designReport(e, f));
            text(where, std::string("margins report ") + enumName(f), marginsReport(e.margins, f));
        }
        const ControllerMargins& m = e.margins;
        for (const auto* loop : {&m.deadbeat, &m.lqr, &m.deadbeatDelay, &m.lqrDelay, &m.lqi,
                                 &m.scheduled, &m.minTime}) {
            margins(where, *loop);
        }
    }

    void minTime(const std::string& where, const DesignInput& in) {
        const auto start = Clock::now();
        const MinTimeStudy s = studyMinTime(in, in.simulation.maxTorque);
        const double seconds = secondsSince(start);
        m_counts.time("mintime", seconds);
        if (seconds > kMinTimeBound) {
            fail(where, "mintime took " + std::to_string(seconds) + " s");
        }
        if (!s.linear) {
            ++m_counts.minTimeUnreachable;
            if (s.error.empty()) {
                fail(where, "mintime: neither a sequence nor a message");
            }
            text(where, "mintime error", s.error);
            return;
        }
        ++m_counts.minTimeSolved;
        for (double u : s.linear->torque) {
            if (!(std::abs(u) <= s.umax * (1.0 + 1e-12))) {
                fail(where, "mintime: a torque beyond the limit or not finite");
                break;
            }
        }
        if (s.nonlinear) {
            const MinTimeNonlinear& n = *s.nonlinear;
            n.converged ? ++m_counts.refinedConverged : ++m_counts.refinedNot;
            if (!n.converged && n.message.empty()) {
                fail(where, "mintime: the refinement failed without a message");
            }
            if (n.converged && !n.finalError.allFinite()) {
                fail(where, "mintime: a converged refinement with an error not finite");
            }
            text(where, "mintime refinement message", n.message);
            if (!n.converged) {
                m_counts.example.emplace("refinement", n.message);
            }
        }
        text(where, "mintime note", s.linear->note);
        text(where, "mintime report json", minTimeReport(s, in, ReportFormat::Json));
        text(where, "mintime report csv", minTimeReport(s, in, ReportFormat::Csv));
    }

    void check(const std::string& where, const DesignInput& in, const Evaluation& e) {
        for (Controller c : {Controller::Deadbeat, Controller::Lqr, Controller::Lqi}) {
            if (!designError(e.design, c).empty()) {
                continue;
            }
            const std::vector<RequirementResult> results =
                checkRequirements(in, e.design, c, Plant::Nonlinear, in.requirements);
            for (const RequirementResult& r : results) {
                finite(where, "requirement violation", r.violation);
            }
            text(where, "check json",
                 checkReport(results, c, Plant::Nonlinear, ReportFormat::Json));
            text(where, "check text",
                 checkReport(results, c, Plant::Nonlinear, ReportFormat::Markdown));
        }
    }

    void codegen(const std::string& where, const DesignInput& in, const Design& d) {
        for (Controller c : kControllers) {
            if (!hasControllerCode(c) || !controllerUnavailable(d, c).empty()) {
                continue;
            }
            const ControllerCode code = generateControllerCode(in, d, c, CodePrecision::Double);
            text(where, "codegen header", code.header);
            text(where, "codegen source", code.source);
            text(where, "codegen vectors", code.vectors);
            text(where, "codegen report",
                 controllerCodeReport(code, "out", c, CodePrecision::Double, false));
            text(where, "codegen report json",
                 controllerCodeReport(code, "out", c, CodePrecision::Double, true));
        }
    }

    void robustness(const std::string& where, const DesignInput& in) {
        const auto start = Clock::now();
        std::vector<RobustnessRow> rows;
        try {
            rows = mismatchMap(in, GridSpec{0.5, 2.0, 2}, GridSpec{0.5, 2.0, 2},
                               SecondAxis::LengthRatio, Plant::Nonlinear, 1);
        } catch (const std::invalid_argument& e) {
            // A ratio that takes the real arm out of its field's range (the model at the
            // field's limit): refused, naming the axis and the field.
            const std::string what = e.what();
            if (what.find("--mass-ratio") == std::string::npos ||
                what.find("must be in") == std::string::npos) {
                fail(where, "robustness refused without naming the axis: " + what);
            }
            text(where, "robustness refusal", what);
        }
        const MonteCarloResult mc = monteCarlo(in, 3, 0.3, 1, Plant::Nonlinear, 1);
        m_counts.time("robustness", secondsSince(start));
        for (ReportFormat f : {ReportFormat::Csv, ReportFormat::Json}) {
            text(where, std::string("robustness map ") + enumName(f),
                 robustnessReport(rows, nullptr, f));
            text(where, std::string("monte carlo ") + enumName(f),
                 robustnessReport(mc.rows, &mc, f));
        }
        text(where, "monte carlo summary", monteCarloSummaryText(mc));
    }

    void explorer(const std::string& where, const DesignInput& in) {
        const FieldRange q = findField("q1")->range, r = findField("r")->range;
        ExploreSpec spec;
        spec.r = {r.min, r.max, 2};
        spec.q1 = {std::max(q.min, 1e-6), q.max, 2};
        spec.period = {in.period, in.period, 1};
        const auto start = Clock::now();
        const std::vector<ExplorePoint> points = explore(in, spec, 1);
        m_counts.time("explore", secondsSince(start));
        text(where, "explore json", exploreReport(points, ReportFormat::Json));
        // The CSV's delay_margin is "inf" where nothing limits the delay (its documented
        // value, which numeric readers parse); every other cell is checked.
        std::istringstream lines(exploreReport(points, ReportFormat::Csv));
        for (std::string line; std::getline(lines, line);) {
            std::string cells;
            std::istringstream row(line);
            int column = 0;
            for (std::string cell; std::getline(row, cell, ','); ++column) {
                cells += column == 6 && cell == "inf" ? "unbounded," : cell + ",";
            }
            text(where, "explore csv", cells);
        }
    }

    void tuner(const std::string& where, const DesignInput& in) {
        TuneSpec spec;
        spec.controller = Controller::Lqr;
        spec.vary = parseTuneVariables("q1,r", in, Controller::Lqr);
        spec.globalEvaluations = 12;
        spec.localEvaluations = 6;
        spec.maxSeconds = kTuneSeconds;
        const auto start = Clock::now();
        const TuneResult result = tune(in, spec);
        const double seconds = secondsSince(start);
        m_counts.time("tune", seconds);
        ++m_counts.tuned;
        if (seconds > spec.maxSeconds + kEvaluationSlack) {
            fail(where, "tune took " + std::to_string(seconds) + " s");
        }
        finite(where, "tune objective", result.objective);
        text(where, "tune message", result.message);
        text(where, "tune json", tuneReport(result, spec, ReportFormat::Json));
        text(where, "tune text", tuneReport(result, spec, ReportFormat::Markdown));
    }

    /// Every solver on one design; the heavier studies on every `studyEvery`-th.
    void design(const Point& p, int index, int studyEvery) {
        ++m_counts.designs;
        const std::vector<ValidationIssue> issues = validate(p.input);
        if (!issues.empty()) {
            ++m_counts.refused;
            for (const ValidationIssue& i : issues) {
                if (i.field.empty() || i.message.empty()) {
                    fail(p.name, "a validation issue without its field or message");
                }
                text(p.name, "validation message", i.message);
            }
            return;
        }
        ++m_counts.designed;
        Evaluation e;
        try {
            const auto start = Clock::now();
            e = evaluate(p.input);
            const double seconds = secondsSince(start);
            m_counts.time("evaluate", seconds);
            if (seconds > kEvaluationBound) {
                fail(p.name, "evaluate took " + std::to_string(seconds) + " s");
            }
            evaluation(p.name, e);
            minTime(p.name, p.input);
            check(p.name, p.input, e);
            codegen(p.name, p.input, e.design);
            if (index % studyEvery == 0) {
                robustness(p.name, p.input);
                explorer(p.name, p.input);
            }
            if (index % (4 * studyEvery) == 0) {
                tuner(p.name, p.input); // an undesignable start is scored, not refused
            }
        } catch (const std::exception& ex) {
            fail(p.name, std::string("threw ") + ex.what());
        }
    }

private:
    Counts& m_counts;
};

} // namespace

class TestSolverEnvelope : public QObject {
    Q_OBJECT
private slots:
    void everySolverAnswers();
    void dareFailuresSayWhatTheyReached();
    void tunerStopsAtItsTimeBudget();
};

void TestSolverEnvelope::everySolverAnswers() {
    std::vector<Point> points = fieldLimits();
    const std::size_t limits = points.size();
    for (Point& p : corners(60)) {
        points.push_back(std::move(p));
    }
    // Under the sanitizers every fourth design (the same rows in both builds otherwise).
    const int step = test::kSanitized ? 4 : 1;
    const int studyEvery = test::kSanitized ? 2 : 3;
    Counts counts;
    Checker checker(counts);
    const auto start = Clock::now();
    for (std::size_t i = 0; i < points.size(); i += step) {
        checker.design(points[i], static_cast<int>(i / step), studyEvery);
    }
    const double seconds = secondsSince(start);
    qInfo("%zu envelope points (%zu field limits, %zu corners), %d run: %d refused by "
          "validation, %d designed; %d controller errors (%d of the DARE); mintime %d solved, %d "
          "unreachable, refinement %d converged, %d not; %d tuned; %d texts scanned; %.2f s",
          points.size(), limits, points.size() - limits, counts.designs, counts.refused,
          counts.designed, counts.controllerErrors, counts.dareErrors, counts.minTimeSolved,
          counts.minTimeUnreachable, counts.refinedConverged, counts.refinedNot, counts.tuned,
          counts.reports, seconds);
    for (const auto& [what, worst] : counts.slowest) {
        qInfo("slowest %s: %.3f s", what.c_str(), worst);
    }
    for (const auto& [kind, message] : counts.example) {
        qInfo("e.g. %s", message.c_str());
    }
    for (std::size_t i = 0; i < checker.failures.size() && i < 30; ++i) {
        qWarning("%s", checker.failures[i].c_str());
    }
    QVERIFY2(checker.failures.empty(),
             (std::to_string(checker.failures.size()) + " failures").c_str());
    // Not vacuous: most points design, and each outcome occurs.
    QVERIFY(counts.designed > counts.designs / 2);
    QVERIFY(counts.dareErrors > 0 && counts.minTimeSolved > 0 && counts.minTimeUnreachable > 0);
    QVERIFY(counts.tuned > 0 && counts.reports > 1000 / step);
}

void TestSolverEnvelope::dareFailuresSayWhatTheyReached() {
    // An unstable mode the input cannot reach: Newton cannot start, doubling stops where it
    // cannot stabilize; the message says both, within the DARE's bound.
    Eigen::MatrixXd A(3, 3), Q = Eigen::MatrixXd::Identity(3, 3);
    A << 2.0, 0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.9;
    const Eigen::VectorXd B = Eigen::Vector3d(0.0, 0.0, 1.0);
    const auto start = Clock::now();
    try {
        solveDare(A, B, Q, 1.0);
        QFAIL("an unstabilizable pair was solved");
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        QVERIFY2(what.find("not stabilizable") != std::string::npos, e.what());
        QVERIFY2(what.find("the doubling algorithm ") != std::string::npos, e.what());
        QVERIFY2(what.find("could not start") != std::string::npos, e.what());
        QVERIFY2(test::badWordAt(what) == std::string::npos, e.what());
    }
    // A mode on the unit circle that Q does not see (q1 = 0, an undamped free mass: a double
    // integrator, C1 = 0): no stabilizing solution, and what the iterations reached.
    Eigen::Matrix2d G;
    G << 1.0, 0.1, 0.0, 1.0;
    try {
        solveDare(G, Eigen::Vector2d(0.005, 0.1), Eigen::Vector2d(0.0, 0.0).asDiagonal(), 1.0);
        QFAIL("a DARE without a stabilizing solution was solved");
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        QVERIFY2(what.find("stabilizing") != std::string::npos, e.what());
        QVERIFY2(what.find("iterations") != std::string::npos, e.what());
        QVERIFY2(test::badWordAt(what) == std::string::npos, e.what());
    }
    QVERIFY(secondsSince(start) < kDareBound);
}

void TestSolverEnvelope::tunerStopsAtItsTimeBudget() {
    // A budget of evaluations far beyond the time budget: the search stops at the time, says
    // so, and keeps the best design found by then.
    DesignInput in = base();
    in.period = 0.01; // 2000 samples of 10 RK4 steps: each evaluation takes milliseconds
    in.sensor.delay = 0.0;
    shorten(in);
    in.simulation.duration = 20.0;
    in.simulation.substeps = 10;
    TuneSpec spec;
    spec.vary = parseTuneVariables("q1,r", in, Controller::Lqr);
    spec.globalEvaluations = 1000000;
    spec.localEvaluations = 1000;
    spec.maxSeconds = test::kSanitized ? 1.0 : 0.2;
    const auto start = Clock::now();
    const TuneResult result = tune(in, spec);
    const double seconds = secondsSince(start);
    qInfo("stopped after %d evaluations in %.3f s: %s", result.evaluations, seconds,
          result.message.c_str());
    QVERIFY2(seconds < spec.maxSeconds + kEvaluationSlack, std::to_string(seconds).c_str());
    QVERIFY(result.evaluations > 1 && result.evaluations < spec.globalEvaluations);
    QVERIFY2(result.message.find("time budget of") != std::string::npos, result.message.c_str());
    QVERIFY(std::isfinite(result.objective));
    const std::string json = tuneReport(result, spec, ReportFormat::Json);
    QVERIFY(json.find("\"message\": \"the tuner stopped at its time budget") != std::string::npos);
    QVERIFY(tuneReport(result, spec, ReportFormat::Markdown).find("Note: the tuner stopped") !=
            std::string::npos);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, [&] {
        TuneSpec none = spec;
        none.maxSeconds = 0.0;
        tune(in, none);
    }());
}

QTEST_APPLESS_MAIN(TestSolverEnvelope)
#include "test_solver_envelope.moc"
