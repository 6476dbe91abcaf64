// The paper's worked example and the theta_0 = 0 reading against the ten-digit values of
// docs/method.md section 4 (relative 1e-9), and against the numbers printed in
// the paper (absolute 1e-5; 5e-3 for the printed x2(T) = 4.82), as docs/method.md's tolerances
// say. The values are copied here so that a fresh clone tests the same.

#include "compare.h"

#include "deadbeat.h"
#include "design.h"
#include "paper_reference.h"
#include "simulation.h"

#include <QTest>

#include <Eigen/Eigenvalues>

using namespace armtune;

namespace {

/// The quantity of docs/method.md section 4 that a row names.
double quantity(const DesignInput& in, const Design& d, const QString& name) {
    const DeadbeatDesign& db = *d.deadbeat.value;
    const LqrDesign& lqr = *d.lqr.value;
    if (name == "C1")
        return d.model.C1;
    if (name == "C2")
        return d.model.C2;
    if (name == "G11")
        return d.discrete.G(0, 0);
    if (name == "G22")
        return d.discrete.G(1, 1);
    if (name == "G12")
        return d.discrete.G(0, 1);
    if (name == "G21")
        return d.discrete.G(1, 0);
    if (name == "H1")
        return d.discrete.H(0);
    if (name == "H2")
        return d.discrete.H(1);
    if (name == "deadbeat K1")
        return db.K(0);
    if (name == "deadbeat K2")
        return db.K(1);
    if (name == "u_ss")
        return d.holdingTorque;
    if (name == "deadbeat R")
        return db.feedForward;
    if (name == "LQR K1")
        return lqr.K(0);
    if (name == "LQR K2")
        return lqr.K(1);
    if (name == "LQR law constant")
        return lqr.feedForward;
    if (name == "LQR eigenvalue 1")
        return std::max(lqr.poles[0].real(), lqr.poles[1].real());
    if (name == "LQR eigenvalue 2")
        return std::min(lqr.poles[0].real(), lqr.poles[1].real());
    if (name == "first singular T")
        return singularPeriods(d.model, 0.0, 1).front();
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Deadbeat);
    if (name == "x1(T)")
        return r.angle[1];
    if (name == "x2(T)")
        return r.velocity[1];
    if (name == "x1(2T)")
        return r.angle[2];
    if (name == "x2(2T)")
        return r.velocity[2];
    qFatal("unknown quantity %s", qPrintable(name));
}

} // namespace

class TestReference : public QObject {
    Q_OBJECT
private slots:
    void referenceValues_data();
    void referenceValues();
    void printedValues_data();
    void printedValues();
    void paperComparisonRows();
};

void TestReference::referenceValues_data() {
    QTest::addColumn<int>("preset");
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("expected");
    QTest::addColumn<double>("absoluteFloor"); // for quantities whose value is 0

    const int paper = static_cast<int>(Preset::Paper);
    const int zero = static_cast<int>(Preset::PaperTheta0Zero);
    // docs/method.md section 4, "Paper's example".
    const struct {
        int preset;
        const char* name;
        double value;
    } rows[] = {
        {paper, "C1", 43.04542466},
        {paper, "C2", 327},
        {paper, "G11", 0.7923833999},
        {paper, "G22", 0.7923833999},
        {paper, "G12", 0.09297859850},
        {paper, "G21", -4.002303257},
        {paper, "H1", 1.577185700},
        {paper, "H2", 30.40400171},
        {paper, "deadbeat K1", 0.1853829893},
        {paper, "deadbeat K2", 0.04250701642},
        {paper, "u_ss", 0.07191383079},
        {paper, "deadbeat R", 0.1646053254},
        {paper, "x1(T)", 0.25},
        {paper, "x2(T)", 4.819343991},
        {paper, "x1(2T)", 0.5},
        {paper, "x2(2T)", 0.0},
        {paper, "LQR K1", -0.07196384809},
        {paper, "LQR K2", 0.02912818067},
        {paper, "LQR law constant", 0.03593190675},
        {paper, "LQR eigenvalue 1", 0.8115616905},
        {paper, "LQR eigenvalue 2", 0.001092206296},
        {paper, "first singular T", 0.4788355371},
        // docs/method.md section 4, "Second regression case, linearized at theta_0 = 0".
        {zero, "C1", 49.05},
        {zero, "G11", 0.7646121195},
        {zero, "G22", 0.7646121195},
        {zero, "G12", 0.09202316630},
        {zero, "G21", -4.513736307},
        {zero, "H1", 1.569252537},
        {zero, "H2", 30.09157538},
        {zero, "deadbeat K1", 0.1686230312},
        {zero, "deadbeat K2", 0.04202545409},
        {zero, "u_ss", 0.075},
        {zero, "deadbeat R", 0.1593115156},
        {zero, "x1(T)", 0.25},
        {zero, "x2(T)", 4.793934480},
        {zero, "LQR K1", -0.08969977534},
        {zero, "LQR K2", 0.02852407840},
        {zero, "first singular T", 0.4485701465},
    };
    for (const auto& row : rows) {
        const QString label = QStringLiteral("%1: %2")
                                  .arg(row.preset == paper ? "paper" : "theta0=0")
                                  .arg(QString::fromLatin1(row.name));
        // x2(2T) is 0: compare it absolutely at the scale of x2(T) times 1e-9.
        const double floor = row.value == 0.0 ? 4.82e-9 : 0.0;
        QTest::newRow(qPrintable(label))
            << row.preset << QString::fromLatin1(row.name) << row.value << floor;
    }
}

void TestReference::referenceValues() {
    QFETCH(int, preset);
    QFETCH(QString, name);
    QFETCH(double, expected);
    QFETCH(double, absoluteFloor);
    const DesignInput in = presetInput(static_cast<Preset>(preset));
    const Design d = computeDesign(in);
    QVERIFY2(d.deadbeat.ok(), d.deadbeat.error.c_str());
    QVERIFY2(d.lqr.ok(), d.lqr.error.c_str());
    const double actual = quantity(in, d, name);
    if (absoluteFloor > 0.0) {
        ARMTUNE_COMPARE_ABS(actual, expected, absoluteFloor);
    } else {
        // docs/method.md's values have ten significant digits: relative 1e-9 holds.
        ARMTUNE_COMPARE_REL(actual, expected, 1e-9);
    }
}

void TestReference::printedValues_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("printed");
    QTest::addColumn<double>("tolerance");
    // The paper's printed example (docs/method.md section 4, "Tolerances that hold"); the LQR K1
    // against the corrected -0.07196 (docs/method.md section 2: the paper prints -0.71963).
    QTest::newRow("printed deadbeat R = 0.164604") << "deadbeat R" << 0.164604 << 1e-5;
    QTest::newRow("printed deadbeat K1 = 0.18538") << "deadbeat K1" << 0.18538 << 1e-5;
    QTest::newRow("printed deadbeat K2 = 0.04251") << "deadbeat K2" << 0.04251 << 1e-5;
    QTest::newRow("printed LQR K2 = 0.02912") << "LQR K2" << 0.02912 << 1e-5;
    QTest::newRow("corrected LQR K1 = -0.07196") << "LQR K1" << -0.07196 << 1e-5;
    QTest::newRow("printed x1(T) = 0.25") << "x1(T)" << 0.25 << 1e-5;
    QTest::newRow("printed x2(T) = 4.82") << "x2(T)" << 4.82 << 5e-3;
    QTest::newRow("printed x1(2T) = 0.5") << "x1(2T)" << 0.5 << 1e-5;
    QTest::newRow("printed x2(2T) = 0") << "x2(2T)" << 0.0 << 1e-5;
}

void TestReference::printedValues() {
    QFETCH(QString, name);
    QFETCH(double, printed);
    QFETCH(double, tolerance);
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    ARMTUNE_COMPARE_ABS(quantity(in, d, name), printed, tolerance);
}

void TestReference::paperComparisonRows() {
    // The comparison shown to users flags exactly the errata of docs/method.md section 2 and
    // carries the computed values.
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const std::vector<PaperComparison> rows = comparePaper(in, d);
    QCOMPARE(rows.size(), std::size_t(7));
    int errata = 0;
    for (const PaperComparison& row : rows) {
        errata += row.erratum ? 1 : 0;
        if (row.quantity == "LQR K1") {
            QVERIFY(row.erratum);
            ARMTUNE_COMPARE_REL(row.computed, -0.07196384809, 1e-9);
            ARMTUNE_COMPARE_ABS(row.printed, -0.71963, 0.0);
        }
    }
    QCOMPARE(errata, 2);
    // The printed -0.71963 really destabilizes the loop: pole modulus 2.28 (docs/method.md section
    // 2).
    Eigen::RowVector2d wrong(-0.71963, 0.02912);
    const Eigen::Matrix2d closed = d.discrete.G - d.discrete.H * wrong;
    const Eigen::EigenSolver<Eigen::Matrix2d> eig(closed, false);
    ARMTUNE_COMPARE_ABS(eig.eigenvalues().cwiseAbs().maxCoeff(), 2.28, 5e-3);
    // Not the paper's data: no comparison.
    DesignInput other = in;
    other.period = 0.05;
    QVERIFY(comparePaper(other, computeDesign(other)).empty());
}

QTEST_APPLESS_MAIN(TestReference)
#include "test_reference.moc"
