// Reports: the JSON keys the command line documents, the CSV time series, and that a failed
// controller carries its error while the other still appears.

#include "compare.h"

#include "report.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <cmath>
#include <limits>

using namespace armtune;

namespace {
/// The text between `from` and the next `to` in `text` (empty if `from` is missing).
std::string section(const std::string& text, const std::string& from, const std::string& to) {
    const std::size_t a = text.find(from);
    if (a == std::string::npos) {
        return {};
    }
    return text.substr(a, text.find(to, a + from.size()) - a);
}

/// The cells of the Markdown row that starts with `start` ("| deadbeat | nonlinear |").
QStringList markdownCells(const std::string& md, const std::string& start) {
    const std::size_t a = md.find(start);
    if (a == std::string::npos) {
        return {};
    }
    const QString line = QString::fromStdString(md.substr(a, md.find('\n', a) - a));
    QStringList cells = line.split(QStringLiteral(" | "));
    cells.front().remove(0, 2); // "| "
    cells.back().chop(2);       // " |"
    return cells;
}

QJsonObject parseJson(const std::string& text) {
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(text), &err);
    if (err.error != QJsonParseError::NoError) {
        qFatal("invalid JSON: %s", qPrintable(err.errorString()));
    }
    return doc.object();
}
} // namespace

class TestReport : public QObject {
    Q_OBJECT
private slots:
    void designJsonKeys();
    void designJsonWithSingularDeadbeat();
    void designTextFormats();
    void noiseReadsAsZero_data();
    void noiseReadsAsZero();
    void simulationTablesShowRestAsZero();
    void simulationCsv();
    void simulationJsonAndTables();
    void parsesFormat();
    void evaluateReusesDesign();
};

void TestReport::designJsonKeys() {
    const DesignInput in = presetInput(Preset::Paper);
    const QJsonObject j = parseJson(designReport(evaluate(in), ReportFormat::Json));
    const QJsonObject model = j["model"].toObject();
    ARMTUNE_COMPARE_REL(model["C1"].toDouble(), 43.04542466, 1e-9);
    ARMTUNE_COMPARE_REL(model["C2"].toDouble(), 327, 1e-12);
    ARMTUNE_COMPARE_REL(model["G"].toArray()[1].toArray()[0].toDouble(), -4.002303257, 1e-9);
    ARMTUNE_COMPARE_REL(model["H"].toArray()[1].toDouble(), 30.40400171, 1e-9);
    const QJsonObject db = j["deadbeat"].toObject();
    ARMTUNE_COMPARE_REL(db["K"].toArray()[0].toDouble(), 0.1853829893, 1e-9);
    ARMTUNE_COMPARE_REL(db["R"].toDouble(), 0.1646053254, 1e-9);
    QCOMPARE(db["poles"].toArray().size(), 2);
    const QJsonObject lqr = j["lqr"].toObject();
    ARMTUNE_COMPARE_REL(lqr["K"].toArray()[0].toDouble(), -0.07196384809, 1e-9);
    QCOMPARE(lqr["P"].toArray().size(), 2);
    QVERIFY(lqr["residual"].toDouble() < 1e-12);
    ARMTUNE_COMPARE_REL(lqr["poles"].toArray()[0].toArray()[0].toDouble(), 0.8115616905, 1e-9);
    QCOMPARE(j["responses"].toArray().size(), 8);
    QCOMPARE(j["paper"].toArray().size(), 7);
    QCOMPARE(j["input"].toObject()["format"].toString(), QStringLiteral("armtune-design"));
}

void TestReport::designJsonWithSingularDeadbeat() {
    DesignInput in = presetInput(Preset::Paper);
    in.period = 0.4788355371;
    const QJsonObject j = parseJson(designReport(evaluate(in), ReportFormat::Json));
    QVERIFY(j["deadbeat"].toObject()["error"].toString().contains("singular"));
    QVERIFY(!j["deadbeat"].toObject().contains("K"));
    QCOMPARE(j["lqr"].toObject()["K"].toArray().size(), 2);
    // The deadbeat responses say why they are missing; the others have metrics.
    int missing = 0;
    for (const QJsonValue& v : j["responses"].toArray()) {
        missing += v.toObject().contains("error") ? 1 : 0;
    }
    QCOMPARE(missing, 2);
}

void TestReport::designTextFormats() {
    const DesignInput in = presetInput(Preset::Paper);
    const Evaluation d = evaluate(in);
    const std::string md = designReport(d, ReportFormat::Markdown);
    QVERIFY(md.find("| K1 | 0.1853829893 | N m/rad |") != std::string::npos);
    QVERIFY(md.find("erratum: decimal point slipped") != std::string::npos);
    const std::string csv = designReport(d, ReportFormat::Csv);
    QVERIFY(csv.rfind("section,quantity,value,unit\n", 0) == 0);
    QVERIFY(csv.find("lqr,K1,-0.07196384809,N m/rad\n") != std::string::npos);
    const std::string tex = designReport(d, ReportFormat::Latex);
    QVERIFY(tex.find("\\toprule") != std::string::npos);
    QVERIFY(tex.find("\\bottomrule") != std::string::npos);
    QVERIFY(tex.find("theta\\_0") != std::string::npos); // escaped
    QVERIFY(md.find("nan") == std::string::npos && csv.find("nan") == std::string::npos);
}

void TestReport::noiseReadsAsZero_data() {
    // docs/method.md section 4 (the LQR poles of the paper's example) and section 6.4 (values
    // below their accuracy), which holds the T = 0.01 s rows.
    QTest::addColumn<double>("period");
    QTest::addColumn<QString>("lqrPole1");
    QTest::addColumn<QString>("finiteHorizonDistance");
    QTest::newRow("paper example, T = 0.1 s") << 0.1 << "0.8115616905"
                                              << "0";
    QTest::newRow("T = 0.01 s") << 0.01 << "0.9801402565"
                                << "0.03632226029";
}

void TestReport::noiseReadsAsZero() {
    // Issue 11, point 18: the deadbeat's double pole at 0 is computed as 1.7e-8 and -1.8e-8
    // (T = 0.01 s) or 0 +- 1.4e-8i (T = 0.1 s), a steady-state error at rest as a few ulps of
    // 0.5 rad; the text reports show them as 0, and real values as they are.
    QFETCH(double, period);
    QFETCH(QString, lqrPole1);
    QFETCH(QString, finiteHorizonDistance);
    DesignInput in = presetInput(Preset::Paper);
    in.period = period;
    const Evaluation e = evaluate(in);
    const auto& db = *e.design.deadbeat.value;
    QVERIFY(std::abs(db.poles[0]) > 1e-9 && std::abs(db.poles[1]) > 1e-9); // noise, not 0
    const std::string md = designReport(e, ReportFormat::Markdown);
    const std::string csv = designReport(e, ReportFormat::Csv);
    const std::string tex = designReport(e, ReportFormat::Latex);
    const std::string mdDeadbeat = section(md, "\n## deadbeat\n", "\n## ");
    QVERIFY2(mdDeadbeat.find("| pole 1 | 0 (double) |  |\n| pole 2 | 0 (double) |  |\n") !=
                 std::string::npos,
             mdDeadbeat.c_str());
    QVERIFY2(csv.find("deadbeat,pole 1,0 (double),\ndeadbeat,pole 2,0 (double),\n") !=
                 std::string::npos,
             csv.c_str());
    QVERIFY2(tex.find("deadbeat & pole 1 & 0 (double) &  \\\\\n") != std::string::npos,
             tex.c_str());
    // A real pole keeps its ten digits.
    const std::string pole = lqrPole1.toStdString();
    QVERIFY2(csv.find("lqr,pole 1," + pole + ",\n") != std::string::npos, csv.c_str());
    QVERIFY(section(md, "\n## lqr\n", "\n## ").find("| pole 1 | " + pole + " |  |") !=
            std::string::npos);
    // F(0) equals P to the accuracy of P at T = 0.1 s (1.5e-16 computed); at T = 0.01 s the
    // horizon of 100 samples is 1 s, too short to reach the DARE.
    QVERIFY2(md.find("| \\|F(0) - P\\| / \\|P\\| | " + finiteHorizonDistance.toStdString() +
                     " |  |\n") != std::string::npos,
             md.c_str());
    // The deadbeat on the nonlinear arm comes to rest a few ulps from 0.5 rad.
    const ResponseMetrics& m =
        e.responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)].metrics;
    QVERIFY(m.steadyStateError && *m.steadyStateError != 0.0 &&
            std::abs(*m.steadyStateError) < 8 * 0.5 * std::numeric_limits<double>::epsilon());
    const QStringList cells = markdownCells(md, "| deadbeat | nonlinear |");
    QCOMPARE(cells.size(), 9);
    QCOMPARE(cells[5], QStringLiteral("0")); // steady-state error (rad)
    QVERIFY2(csv.find("response deadbeat nonlinear,steady-state error (rad),0,\n") !=
                 std::string::npos,
             csv.c_str());
    // The linear model's deadbeat overshoots by rounding only (2.2e-14 % at T = 0.1 s).
    QCOMPARE(markdownCells(md, "| deadbeat | linear |")[4], QStringLiteral("0"));
    // The LQR's steady-state error is real: 10 digits.
    const ResponseMetrics& l =
        e.responses[Evaluation::index(Controller::Lqr, Plant::Linear)].metrics;
    QCOMPARE(markdownCells(md, "| lqr | linear |")[5],
             QString::number(*l.steadyStateError, 'g', 10));
}

void TestReport::simulationTablesShowRestAsZero() {
    // At rest after 2T the deadbeat's velocity is rounding noise (8.9e-16 rad/s at t = 0.2 s);
    // the Markdown and LaTeX tables show 0, the CSV and JSON keep the doubles.
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Deadbeat);
    QVERIFY(r.velocity[2] != 0.0 && std::abs(r.velocity[2]) < 1e-14);
    const std::string md = simulationReport(r, ReportFormat::Markdown);
    QVERIFY2(md.find("| 0.1 | 0.25 | 4.819343991 | -0.08659635601 |\n| 0.2 | 0.5 | 0 | "
                     "0.07191383079 |\n") != std::string::npos,
             md.c_str());
    const std::string tex = simulationReport(r, ReportFormat::Latex);
    QVERIFY2(tex.find("0.2 & 0.5 & 0 & 0.07191383079 \\\\\n") != std::string::npos, tex.c_str());
    const QStringList csv =
        QString::fromStdString(simulationReport(r, ReportFormat::Csv)).split('\n');
    QCOMPARE(csv[3].split(',')[2].toDouble(), r.velocity[2]);
}

void TestReport::simulationCsv() {
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Deadbeat);
    const QString csv = QString::fromStdString(simulationReport(r, ReportFormat::Csv));
    const QStringList lines = csv.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 92); // header + 91 samples
    QCOMPARE(lines[0], QStringLiteral("t,theta,omega,u"));
    const QStringList second = lines[2].split(',');
    ARMTUNE_COMPARE_ABS(second[0].toDouble(), 0.1, 0.0);
    ARMTUNE_COMPARE_REL(second[1].toDouble(), 0.25, 1e-9);
    ARMTUNE_COMPARE_REL(second[2].toDouble(), 4.819343991, 1e-9);
    // Shortest round-trip: the CSV value is the double.
    QCOMPARE(lines[2].split(',')[3].toDouble(), r.torque[1]);
}

void TestReport::simulationJsonAndTables() {
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Nonlinear, Controller::Lqr);
    const QJsonObject j = parseJson(simulationReport(r, ReportFormat::Json));
    QCOMPARE(j["t"].toArray().size(), 91);
    QCOMPARE(j["plant"].toString(), QStringLiteral("nonlinear"));
    const std::string md = simulationReport(r, ReportFormat::Markdown);
    QVERIFY(md.rfind("| t (s) | theta (rad) |", 0) == 0);
    const std::string tex = simulationReport(r, ReportFormat::Latex);
    QVERIFY(tex.find("\\end{tabular}") != std::string::npos);
}

void TestReport::parsesFormat() {
    QCOMPARE(parseReportFormat("latex"), ReportFormat::Latex);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseReportFormat("xml"));
}

void TestReport::evaluateReusesDesign() {
    // A change of the duration or of a disturbance reuses the design; the result equals a
    // fresh evaluation. A change of a design input does not reuse it.
    const Evaluation first = evaluate(presetInput(Preset::Paper));
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 4.0;
    in.disturbances[0].time = 1.0;
    QVERIFY(sameDesign(first.input, in));
    const Evaluation reused = evaluate(in, &first);
    const Evaluation fresh = evaluate(in);
    QCOMPARE(reused.design.deadbeat.value->K, fresh.design.deadbeat.value->K);
    QCOMPARE(reused.design.lqr.value->P, fresh.design.lqr.value->P);
    QCOMPARE(reused.responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)]
                 .result.value->angle,
             fresh.responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)]
                 .result.value->angle);
    QCOMPARE(
        reused.responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)].metrics.cost,
        fresh.responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)].metrics.cost);
    in.q1 = 5.0;
    QVERIFY(!sameDesign(first.input, in));
    const Evaluation changed = evaluate(in, &first);
    QVERIFY(changed.design.lqr.value->K != first.design.lqr.value->K);
    // An invalid input is refused even when the design could be reused.
    DesignInput bad = presetInput(Preset::Paper);
    bad.simulation.duration = -1.0;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, evaluate(bad, &first));
}

QTEST_APPLESS_MAIN(TestReport)
#include "test_report.moc"
