// The numerical envelope (issue 6): designs drawn over the whole range the controls and files
// allow, and its corners. Every design either has the properties it promises or a clear
// error, and nothing that is not finite reaches a result or a report:
// * deadbeat: finite gains, and the two-step residual ||(G - HK)^2|| / (|G| + |HK|)^2 in the
//   scaled state below 100 eps cond([H GH]) (the bound README.md states), both poles within
//   their accuracy of 0 (docs/method.md section 6.4: the reports' "0 (double)"), or an error
//   naming the singular sampling;
// * LQR: relative DARE residual below 1e-12, P symmetric positive semi-definite, the closed
//   loop strictly inside the unit circle, finite diagnostics, or an error;
// * finite horizon: finite gains and F(0), or an error;
// * the responses: every stored value finite, each either completed or stopped with a message;
// * every text a user reads (issue 11, point 24): the warnings, the design report in every
//   format (JSON, CSV, Markdown, LaTeX, the C header) and the margins report (CSV, Markdown)
//   hold no "nan" or "inf" as a word and no negative count ("-35 of 16 digits"). A value that
//   is not finite is null in JSON and said in words elsewhere ("too large to estimate", "no
//   correct digits").

#include "bad_words.h"
#include "compare.h"
#include "sanitizer.h"

#include "evaluation.h"
#include "report.h"
#include "validation.h"

#include <Eigen/Eigenvalues>

#include <QTest>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <regex>
#include <vector>

using namespace armtune;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kHeaderScanHorizon = 1000;

/// log-uniform in [lo, hi].
double logUniform(std::mt19937_64& rng, double lo, double hi) {
    std::uniform_real_distribution<double> u(std::log(lo), std::log(hi));
    return std::exp(u(rng));
}

/// The envelope: the corners of mass, length, T, the weights and theta_0, then random designs
/// over all of it (fixed seed, so a failure names a reproducible row). theta_0 = pi/2 is the
/// free mass (C1 = 0 to rounding): with cheap weights on a heavy arm its LQR loop is a near
/// double pole at 1, where the DARE's condition is too large to estimate.
std::vector<DesignInput> envelope() {
    std::vector<DesignInput> designs;
    DesignInput base = presetInput(Preset::Paper);
    base.linearization = Linearization::AtTheta0;
    base.disturbances = {{0.0, 0.1, DisturbanceUnit::FractionOfSetpoint}};
    for (double m : {1e-3, 1e3}) {
        for (double l : {1e-2, 10.0}) {
            for (double T : {1e-4, 2.0}) {
                for (double q : {1e-6, 1e6}) {
                    for (double r : {1e-6, 1e6}) {
                        for (double th : {0.0, 0.5 * kPi, 1.7, kPi}) {
                            DesignInput in = base;
                            in.arm.mass = m;
                            in.arm.length = l;
                            in.period = T;
                            in.q1 = in.q2 = q;
                            in.r = r;
                            in.theta0 = th;
                            in.setpoint = th;
                            designs.push_back(in);
                        }
                    }
                }
            }
        }
    }
    std::mt19937_64 rng(20261212);
    std::uniform_real_distribution<double> angle(-kPi, kPi), unit(0.0, 1.0);
    for (int i = 0; i < 1500; ++i) {
        DesignInput in = base;
        const bool kept = !test::kSanitized || i % 5 == 0; // every fifth under the sanitizers
        in.arm.mass = logUniform(rng, 1e-3, 1e3);
        in.arm.length = logUniform(rng, 1e-2, 10.0);
        in.arm.gravity = unit(rng) < 0.1 ? 0.0 : 9.81;
        in.arm.damping = unit(rng) < 0.3 ? 0.0 : logUniform(rng, 1e-6, 1e3);
        in.period = logUniform(rng, 1e-4, 2.0);
        in.q1 = unit(rng) < 0.05 ? 0.0 : logUniform(rng, 1e-6, 1e6);
        in.q2 = unit(rng) < 0.05 ? 0.0 : logUniform(rng, 1e-6, 1e6);
        in.r = logUniform(rng, 1e-6, 1e6);
        in.theta0 = angle(rng);
        in.setpoint = unit(rng) < 0.5 ? in.theta0 : angle(rng);
        in.horizon = static_cast<int>(std::round(logUniform(rng, 1.0, 1e5)));
        if (kept) { // drawn either way: the rows are the same designs in both builds
            designs.push_back(in);
        }
    }
    for (DesignInput& in : designs) {
        // Short responses: the properties, not the run time, are under test.
        in.simulation.substeps = 2;
        in.simulation.duration = 60.0 * in.period;
        in.disturbances[0].time = 20.0 * in.period;
    }
    return designs;
}

bool finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

bool finite(const std::array<std::complex<double>, 2>& p) {
    return std::isfinite(p[0].real()) && std::isfinite(p[0].imag()) && std::isfinite(p[1].real()) &&
           std::isfinite(p[1].imag());
}

std::string describeRow(std::size_t i, const DesignInput& in) {
    return "row " + std::to_string(i) + ": m " + std::to_string(in.arm.mass) + " l " +
           std::to_string(in.arm.length) + " b " + std::to_string(in.arm.damping) + " T " +
           std::to_string(in.period) + " q " + std::to_string(in.q1) + "," + std::to_string(in.q2) +
           " R " + std::to_string(in.r) + " th0 " + std::to_string(in.theta0) + " N " +
           std::to_string(in.horizon);
}

/// An error message with its numbers taken out, cut short: its kind, to count.
std::string kindOf(const std::string& message) {
    const std::string plain = std::regex_replace(message, std::regex("[-+0-9.e]{2,}|[0-9]"), "#");
    return plain.substr(0, 90);
}

/// What the envelope found: the designs that kept their promises, the responses stopped,
/// the clear errors by kind, and the deadbeat's worst two-step residual / (eps cond), the
/// bound's constant in use.
struct Counts {
    int deadbeatOk = 0, lqrOk = 0, finiteOk = 0, diverged = 0;
    double worstTwoStep = 0.0;
    double worstDeadbeatPole = 0.0; ///< max |pole| / its accuracy
    std::map<std::string, int> errorKinds;
};

// Every broken promise is collected in `failures` (and the first ones printed), not just the
// first.
#define CHECK(condition, message)                                                                  \
    do {                                                                                           \
        if (!(condition)) {                                                                        \
            failures.push_back(std::string(message) + " [" #condition "]");                        \
        }                                                                                          \
    } while (false)

/// The deadbeat design of `e`: its gains, conditioning and the two-step residual bound. A
/// missing conditioning is a fatal failure (QTest::currentTestFailed() after the call).
void checkDeadbeat(const Evaluation& e, const std::string& row, std::vector<std::string>& failures,
                   Counts& counts) {
    const Design& d = e.design;
    if (d.deadbeat.ok()) {
        ++counts.deadbeatOk;
        const DeadbeatDesign& db = *d.deadbeat.value;
        CHECK(finite(db.K) && std::isfinite(db.feedForward) && finite(db.poles), row.c_str());
        QVERIFY2(e.diagnostics.deadbeat, row.c_str()); // fatal: dereferenced next
        const DeadbeatConditioning& c = *e.diagnostics.deadbeat;
        CHECK(std::isfinite(c.condition) && std::isfinite(c.twoStepResidual), row.c_str());
        const double bound = 100.0 * kEps * c.condition;
        CHECK(c.twoStepResidual <= bound,
              (row + ": two-step residual " + std::to_string(c.twoStepResidual) +
               " above 100 eps cond = " + std::to_string(bound))
                  .c_str());
        counts.worstTwoStep =
            std::max(counts.worstTwoStep, c.twoStepResidual / (kEps * c.condition));
        // Both poles are 0 to their accuracy (the reports' "0 (double)", docs/method.md 6.4).
        CHECK(std::isfinite(c.poleAccuracy) && std::abs(db.poles[0]) <= c.poleAccuracy &&
                  std::abs(db.poles[1]) <= c.poleAccuracy,
              (row + ": deadbeat poles " + std::to_string(std::abs(db.poles[0])) + ", " +
               std::to_string(std::abs(db.poles[1])) + " beyond their accuracy " +
               std::to_string(c.poleAccuracy))
                  .c_str());
        counts.worstDeadbeatPole =
            std::max(counts.worstDeadbeatPole,
                     std::max(std::abs(db.poles[0]), std::abs(db.poles[1])) / c.poleAccuracy);
    } else {
        CHECK(!d.deadbeat.error.empty(), row.c_str());
        ++counts.errorKinds[kindOf(d.deadbeat.error)];
    }
}

/// The LQR design of `e`: DARE residual, P symmetric PSD, a stable loop, finite diagnostics. A
/// missing conditioning is a fatal failure (QTest::currentTestFailed() after the call).
void checkLqr(const Evaluation& e, const std::string& row, std::vector<std::string>& failures,
              Counts& counts) {
    const Design& d = e.design;
    if (d.lqr.ok()) {
        ++counts.lqrOk;
        const LqrDesign& l = *d.lqr.value;
        CHECK(finite(l.K) && finite(l.P) && std::isfinite(l.feedForward) && finite(l.poles),
              row.c_str());
        CHECK(l.residual <= 1e-12, (row + ": DARE residual " + std::to_string(l.residual)).c_str());
        CHECK(l.P(0, 1) == l.P(1, 0), row.c_str());
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(l.P, Eigen::EigenvaluesOnly);
        CHECK(eig.eigenvalues()(0) >= -1e-12 * std::abs(eig.eigenvalues()(1)), row.c_str());
        CHECK(std::max(std::abs(l.poles[0]), std::abs(l.poles[1])) < 1.0, row.c_str());
        QVERIFY2(e.diagnostics.lqr, row.c_str()); // fatal: dereferenced next
        const LqrConditioning& c = *e.diagnostics.lqr;
        // The condition is +infinity where the Stein operator is singular to working precision
        // (docs/method.md section 6.4); never NaN.
        CHECK(c.condition > 0.0 && c.errorEstimate > 0.0 && c.stabilityMargin > 0.0, row.c_str());
    } else {
        CHECK(!d.lqr.error.empty(), row.c_str());
        ++counts.errorKinds[kindOf(d.lqr.error)];
    }
}

/// The finite-horizon LQR of `e`: finite gains and F(0), or an error.
void checkFiniteHorizon(const Evaluation& e, const std::string& row,
                        std::vector<std::string>& failures, Counts& counts) {
    const Design& d = e.design;
    if (d.finiteLqr.ok()) {
        ++counts.finiteOk;
        const FiniteHorizonLqr& f = *d.finiteLqr.value;
        CHECK(finite(f.F0), row.c_str());
        for (const Eigen::RowVector2d& K : f.gains) {
            CHECK(finite(K), row.c_str());
        }
    } else {
        CHECK(!d.finiteLqr.error.empty(), row.c_str());
        ++counts.errorKinds[kindOf(d.finiteLqr.error)];
    }
}

/// The responses of `e`: every stored value finite, each completed or stopped with a message.
void checkResponses(const Evaluation& e, const std::string& row, std::vector<std::string>& failures,
                    Counts& counts) {
    for (const Response& r : e.responses) {
        if (!r.result.ok()) {
            CHECK(!r.result.error.empty(), row.c_str());
            continue;
        }
        const SimulationResult& s = *r.result.value;
        for (const std::vector<double>* v : {&s.time, &s.angle, &s.velocity, &s.torque, &s.fineTime,
                                             &s.fineAngle, &s.fineVelocity}) {
            for (double x : *v) {
                CHECK(std::isfinite(x), row.c_str());
            }
        }
        if (s.status != SimulationStatus::Completed) {
            ++counts.diverged;
            CHECK(s.message.find("diverged at t = ") != std::string::npos, row.c_str());
        }
    }
}

/// Every text of `e` a user reads: the warnings, the design report in each format and the
/// margins report; none may have a bad word (test::badWordAt()).
void checkTexts(const Evaluation& e, const std::string& row, std::vector<std::string>& failures) {
    std::vector<std::pair<std::string, std::string>> texts;
    for (const std::string& w : e.warnings()) {
        texts.emplace_back("warning", w);
    }
    for (ReportFormat f : {ReportFormat::Json, ReportFormat::Csv, ReportFormat::Markdown,
                           ReportFormat::Latex, ReportFormat::Header}) {
        // The header's finite-horizon arrays (the gains checked finite above) hold every K(k):
        // 2 MB at N = 10^5, 80 % of the whole test's time. Its other lines do not depend on N,
        // so the header is scanned where N <= 1000: the 128 corners (N = 100, every extreme
        // of the other fields) and about 1000 of the drawn designs.
        if (f == ReportFormat::Header && e.input.horizon > kHeaderScanHorizon) {
            continue;
        }
        texts.emplace_back(std::string("design report ") + enumName(f), designReport(e, f));
    }
    for (ReportFormat f : {ReportFormat::Csv, ReportFormat::Markdown}) {
        texts.emplace_back(std::string("margins report ") + enumName(f),
                           marginsReport(e.margins, f));
    }
    for (const auto& [what, text] : texts) {
        if (const std::size_t at = test::badWordAt(text); at != std::string::npos) {
            failures.push_back(row + ": " + what + ": \"..." +
                               text.substr(at < 60 ? 0 : at - 60, 100) + "...\"");
        }
    }
}

/// Design i of the envelope: valid, evaluated without throwing, and every promise of its
/// designs, responses and reports. A fatal failure is QTest::currentTestFailed() after the call.
void checkDesign(std::size_t i, const DesignInput& in, std::vector<std::string>& failures,
                 Counts& counts) {
    const std::string row = describeRow(i, in);
    CHECK(validate(in).empty(), row.c_str());
    Evaluation e;
    try {
        e = evaluate(in);
    } catch (const std::exception& ex) {
        failures.push_back(row + ": threw " + ex.what());
        return;
    }
    const Design& d = e.design;
    CHECK(finite(d.discrete.G) && finite(d.discrete.H), row.c_str());
    checkDeadbeat(e, row, failures, counts);
    if (QTest::currentTestFailed()) {
        return;
    }
    checkLqr(e, row, failures, counts);
    if (QTest::currentTestFailed()) {
        return;
    }
    checkFiniteHorizon(e, row, failures, counts);
    checkResponses(e, row, failures, counts);
    checkTexts(e, row, failures);
}

#undef CHECK

} // namespace

class TestEnvelope : public QObject {
    Q_OBJECT
private slots:
    void everyDesignKeepsItsPromises();
};

void TestEnvelope::everyDesignKeepsItsPromises() {
    const std::vector<DesignInput> designs = envelope();
    Counts counts;
    std::vector<std::string> failures;
    for (std::size_t i = 0; i < designs.size(); ++i) {
        checkDesign(i, designs[i], failures, counts);
        if (QTest::currentTestFailed()) {
            return; // a failed QVERIFY2 in the checks ends the test
        }
    }
    const auto& [deadbeatOk, lqrOk, finiteOk, diverged, worstTwoStep, worstDeadbeatPole,
                 errorKinds] = counts;
    qInfo("%zu designs: deadbeat %d, LQR %d, finite horizon %d; %d responses stopped; "
          "worst deadbeat two-step residual %.3g eps cond; worst deadbeat pole %.3g of its "
          "accuracy",
          designs.size(), deadbeatOk, lqrOk, finiteOk, diverged, worstTwoStep, worstDeadbeatPole);
    for (const auto& [kind, count] : errorKinds) {
        qInfo("%d x %s", count, kind.c_str());
    }
    for (std::size_t i = 0; i < failures.size() && i < 25; ++i) {
        qWarning("%s", failures[i].c_str());
    }
    const auto headersScanned = std::count_if(designs.begin(), designs.end(), [](const auto& in) {
        return in.horizon <= kHeaderScanHorizon;
    });
    qInfo("C headers scanned for %td designs (N <= %d)", headersScanned, kHeaderScanHorizon);
    QVERIFY2(failures.empty(), (std::to_string(failures.size()) + " broken promises").c_str());
    // Most of the envelope is designable: these are not vacuous.
    // Of 1628 designs (428 under the sanitizers: the 128 corners and every fifth random one).
    const int most = test::kSanitized ? 380 : 1000, scanned = test::kSanitized ? 250 : 1000;
    QVERIFY(deadbeatOk > most && lqrOk > most && finiteOk > most && diverged > 0);
    QVERIFY(headersScanned > scanned);
}

QTEST_APPLESS_MAIN(TestEnvelope)
#include "test_envelope.moc"
