// Reports: the JSON keys the command line documents, the CSV time series, and that a failed
// controller carries its error while the other still appears.

#include "compare.h"
#include "every_field.h"

#include "design_file.h"
#include "fields.h"
#include "number_format.h"
#include "report.h"
#include "report_detail.h"
#include "requirement.h"

#include <nlohmann/json.hpp>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

using namespace armtune;
using armtune::test::everythingSet;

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

/// The design file held by the "input" rows of a design CSV (or of the "# " comment lines of
/// a simulation CSV): each row's value at its path, a number where the row has a unit.
DesignInput inputFromCsv(const std::string& csv, const std::string& prefix) {
    nlohmann::json j;
    std::size_t from = 0;
    while (from < csv.size()) {
        const std::size_t end = csv.find('\n', from);
        std::string line = csv.substr(from, end - from);
        from = end + 1;
        if (line.rfind(prefix + "input,", 0) != 0) {
            continue;
        }
        line.erase(0, prefix.size() + 6);
        QStringList cells = QString::fromStdString(line).split(',');
        if (cells.size() != 3) {
            qFatal("not one value a cell: %s", line.c_str());
        }
        std::string pointer = "/" + cells[0].replace('.', '/').toStdString();
        const std::string value = cells[1].toStdString(), unit = cells[2].toStdString();
        if (value == "[]") {
            j[nlohmann::json::json_pointer(pointer)] = nlohmann::json::array();
        } else if (!unit.empty()) {
            j[nlohmann::json::json_pointer(pointer)] =
                value.find_first_of(".eE") == std::string::npos ? nlohmann::json(std::stoll(value))
                                                                : nlohmann::json(std::stod(value));
        } else if (value == "true" || value == "false") {
            j[nlohmann::json::json_pointer(pointer)] = value == "true";
        } else {
            j[nlohmann::json::json_pointer(pointer)] = value;
        }
    }
    return designFromJson(j.dump());
}

/// Every design field of `in` and every disturbance is in the Markdown (`md`) and LaTeX
/// (`tex`) tables, as its row for people: the value to 10 digits.
void checkInputsForPeople(const DesignInput& in, const std::string& md, const std::string& tex) {
    for (const report_detail::Row& r : report_detail::inputRows(in)) {
        const std::string mdRow = report_detail::markdownRow({r.quantity, r.value, r.unit});
        QVERIFY2(md.find(mdRow) != std::string::npos, mdRow.c_str());
        const std::string texCells = " & " + report_detail::texValue(r.value) + " & " +
                                     report_detail::texUnit(r.unit) + " \\\\\n";
        const std::string quantity =
            r.texQuantity.empty() ? report_detail::latexEscape(r.quantity) : r.texQuantity;
        QVERIFY2(tex.find("\n" + quantity + texCells) != std::string::npos,
                 (quantity + texCells).c_str());
    }
    // ...which name each field and event.
    for (const FieldSpec& f : designFields()) {
        const std::string value = fieldText(f, in);
        QVERIFY2(md.find("| " + value + " |") != std::string::npos, f.key);
    }
    for (std::size_t i = 0; i < in.disturbances.size(); ++i) {
        const std::string event = "| event " + std::to_string(i + 1);
        QVERIFY(md.find(event + " time | " + report_detail::num(in.disturbances[i].time) +
                        " | s |") != std::string::npos);
        QVERIFY(md.find(event + " size") != std::string::npos);
        QVERIFY(md.find(" | " + report_detail::num(in.disturbances[i].size) + " |") !=
                std::string::npos);
    }
}

/// The overfull boxes of a pdflatex log over 1 pt, one line each.
QStringList overfullBoxes(const QString& log) {
    QStringList out;
    static const QRegularExpression re(
        QStringLiteral("Overfull \\\\[hv]box \\(([0-9.]+)pt too (wide|high)\\)[^\n]*"));
    for (auto it = re.globalMatch(log); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        if (m.captured(1).toDouble() > 1.0) {
            out << m.captured(0);
        }
    }
    return out;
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
    void oneNamePerConcept();
    void designReportHasTheMinimumTimePlan();
    void designCsvKeepsEveryDigit();
    void everyReportHoldsEveryInput_data();
    void everyReportHoldsEveryInput();
    void latexIsTypeset();
    void latexCompiles_data();
    void latexCompiles();
    void designJsonWithSingularDeadbeat();
    void designTextFormats();
    void noiseReadsAsZero_data();
    void noiseReadsAsZero();
    void simulationTablesShowRestAsZero();
    void simulationCsv();
    void simulationJsonAndTables();
    void parsesFormat();
    void checkScripts();
    void evaluateReusesDesign();
    void commandLineIsExact();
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
    ARMTUNE_COMPARE_REL(db["feedForward"].toDouble(), 0.1646053254, 1e-9);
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

void TestReport::designReportHasTheMinimumTimePlan() {
    // The plan the minimum-time law starts from (docs/method.md section 10), in the JSON and
    // in the table formats, the same numbers as Design::minTime; absent while it is off.
    DesignInput in = presetInput(Preset::Paper);
    QVERIFY(!parseJson(designReport(evaluate(in), ReportFormat::Json)).contains("minTime"));
    in.controllers.minTime = true;
    in.simulation.limitTorque = true;
    in.simulation.maxTorque = 0.15;
    const Evaluation e = evaluate(in);
    QVERIFY2(e.design.minTime.ok(), e.design.minTime.error.c_str());
    const MinTimeSequence& plan = e.design.minTime.value->plan;
    QVERIFY(plan.samples > 2);
    const QJsonObject m = parseJson(designReport(e, ReportFormat::Json))["minTime"].toObject();
    QCOMPARE(m["samples"].toInt(), plan.samples);
    QCOMPARE(m["time"].toDouble(), plan.time);
    QCOMPARE(m["umax"].toDouble(), 0.15);
    const QJsonArray torque = m["torque"].toArray();
    QCOMPARE(torque.size(), plan.samples);
    for (int k = 0; k < plan.samples; ++k) {
        QCOMPARE(torque[k].toDouble(), plan.torque[k]);
        QVERIFY(std::abs(torque[k].toDouble()) <= 0.15);
    }
    ARMTUNE_COMPARE_ABS(m["final"].toArray()[0].toDouble(), in.setpoint, 1e-9);
    const std::string csv = designReport(e, ReportFormat::Csv);
    QVERIFY(csv.find("\nminTime,samples," + std::to_string(plan.samples) + ",samples\n") !=
            std::string::npos);
    const std::string last = "\nminTime,torque." + std::to_string(plan.samples - 1) + ",";
    QVERIFY(csv.find(last) != std::string::npos);
    QVERIFY(csv.find("\nminTime,torque." + std::to_string(plan.samples) + ",") ==
            std::string::npos);
    const std::string markdown = designReport(e, ReportFormat::Markdown);
    QVERIFY(markdown.find("| samples to the setpoint N | " + std::to_string(plan.samples)) !=
            std::string::npos);
    // Unreachable under the limit: the error instead.
    in.simulation.maxTorque = 0.05;
    const QJsonObject bad =
        parseJson(designReport(evaluate(in), ReportFormat::Json))["minTime"].toObject();
    QVERIFY(bad["error"].toString().contains(QStringLiteral("--umax")));
}

void TestReport::oneNamePerConcept() {
    // Issue 19.9: a key names one quantity, the same one wherever it appears.
    DesignInput in = presetInput(Preset::Paper); // linearized at the setpoint, theta0 = 0
    const QJsonObject j = parseJson(designReport(evaluate(in), ReportFormat::Json));
    const QJsonObject model = j["model"].toObject();
    QCOMPARE(j["input"].toObject()["theta0"].toDouble(), 0.0);
    QCOMPARE(model["operatingPoint"].toDouble(), 0.5); // not "theta0"
    QVERIFY(!model.contains("theta0"));
    QVERIFY(j["input"].toObject()["holdingTorque"].isString());
    ARMTUNE_COMPARE_REL(model["steadyStateTorque"].toDouble(), 0.07191383079, 1e-9);
    QVERIFY(!model.contains("holdingTorque"));
    // The feed-forward of both laws is feedForward.
    const QJsonObject db = j["deadbeat"].toObject(), lqr = j["lqr"].toObject();
    QVERIFY(!db.contains("R"));
    ARMTUNE_COMPARE_REL(db["feedForward"].toDouble(), 0.1646053254, 1e-9);
    ARMTUNE_COMPARE_REL(lqr["feedForward"].toDouble(), 0.03593190675, 1e-9);
    // Two condition numbers of [H GH], in the state's units and scaled: two names.
    ARMTUNE_COMPARE_REL(db["conditionHGH"].toDouble(), 13.05729678, 1e-9);
    const QJsonObject cond = j["conditioning"].toObject();
    ARMTUNE_COMPARE_REL(cond["deadbeat"].toObject()["conditionHGHScaled"].toDouble(), 2.946293077,
                        1e-9);
    QVERIFY(!db.contains("conditionNumber") && !cond["deadbeat"].toObject().contains("condition"));
    QVERIFY(!cond["lqr"].toObject().contains("condition"));
    ARMTUNE_COMPARE_REL(cond["lqr"].toObject()["dareCondition"].toDouble(), 12.41741186, 1e-9);
    // The paper's rows carry their unit beside the numbers.
    QCOMPARE(j["paper"].toArray()[4].toObject()["quantity"].toString(), QStringLiteral("x2(T)"));
    QCOMPARE(j["paper"].toArray()[4].toObject()["unit"].toString(), QStringLiteral("rad/s"));
}

void TestReport::designCsvKeepsEveryDigit() {
    // Issue 19.10: round-trip numbers, one value a cell, empty cells where none, units in the
    // unit column.
    const Evaluation e = evaluate(presetInput(Preset::Paper));
    const std::string csv = designReport(e, ReportFormat::Csv);
    QVERIFY(csv.find("\ninput,arm.mass,0.10193679918450561,kg\n") != std::string::npos ||
            csv.find("\ninput,arm.mass," + formatExact(1.0 / 9.81) + ",kg\n") != std::string::npos);
    QVERIFY(csv.find("\nlqr,K.0," + formatExact(e.design.lqr.value->K(0)) + ",N m/rad\n") !=
            std::string::npos);
    QVERIFY(formatExact(e.design.lqr.value->K(0)).size() > 14); // more than 10 digits
    // The deadbeat's recovery times, each in its own row; a missing value is an empty cell.
    QVERIFY(csv.find("\nresponses.2.recoveryTimes.0,") == std::string::npos);
    const std::string deadbeatRecovery =
        formatExact(*e.responses[Evaluation::index(Controller::Deadbeat, Plant::Linear)]
                         .metrics.recoveryTimes[0]);
    QVERIFY(deadbeatRecovery.size() > 10); // 0.20000000000000018
    QVERIFY2(csv.find("\nresponses,2.recoveryTimes.0," + deadbeatRecovery +
                      ",s\nresponses,2.recoveryTimes.1,") != std::string::npos,
             csv.c_str());
    QVERIFY(csv.find("\nresponses,0.settlingTime,,s\n") != std::string::npos); // none settles
    QVERIFY(csv.find("\nmargins,lqr.crossovers.1.frequency,") != std::string::npos);
    QVERIFY(csv.find("\nmodel,singularPeriods.1,") != std::string::npos);
    const QStringList lines = QString::fromStdString(csv).split('\n', Qt::SkipEmptyParts);
    for (const QString& line : lines) {
        if (line.startsWith(QLatin1String("warnings,")) || line.contains('"')) {
            continue; // a sentence, quoted
        }
        const QStringList cells = line.split(',');
        QVERIFY2(cells.size() == 4, qPrintable(line));
        QVERIFY2(cells[2] != "-" && !cells[2].contains(" / ") && !cells[2].contains("diag(") &&
                     !cells[2].endsWith('i') && !cells[1].contains('('),
                 qPrintable(line));
        bool isNumber = false;
        cells[2].toDouble(&isNumber);
        QVERIFY2(!isNumber || !cells[3].isEmpty(), qPrintable(line)); // a number has a unit
    }
    // The margins CSV: a column pair per crossover.
    const std::string margins = marginsReport(e.margins, ReportFormat::Csv);
    QVERIFY2(margins.find(",modulus_margin,crossover_1_frequency,crossover_1_phase_margin,"
                          "crossover_2_frequency,crossover_2_phase_margin\n") != std::string::npos,
             margins.c_str());
    QVERIFY(margins.find(formatExact(e.margins.lqr->crossovers[1].phaseMargin) + "\n") !=
            std::string::npos);
}

void TestReport::everyReportHoldsEveryInput_data() {
    QTest::addColumn<bool>("switchesOn");
    QTest::addColumn<bool>("events");
    QTest::newRow("every field set, every switch on") << true << true;
    QTest::newRow("switches off: theta0, u_max and the real arm not used") << false << true;
    QTest::newRow("no disturbances") << true << false;
}

void TestReport::everyReportHoldsEveryInput() {
    // Issue 19.11: every report holds every input, and the machine formats give it back.
    QFETCH(bool, switchesOn);
    QFETCH(bool, events);
    DesignInput in = everythingSet();
    for (const FieldSpec& f : designFields()) {
        if (f.type != FieldType::Boolean && f.type != FieldType::Choice) {
            QVERIFY2(f.get(in) != defaultValue(f), f.key); // each value tells
        }
        if (!switchesOn && f.hasSwitch()) {
            findField(f.switchKey)->set(in, 1.0 - f.switchOn);
            QVERIFY(!f.appliesTo(in));
        }
    }
    if (!events) {
        in.disturbances.clear();
    }
    const Evaluation e = evaluate(in);
    const std::string csv = designReport(e, ReportFormat::Csv);
    QVERIFY(inputFromCsv(csv, "") == in);
    const QJsonObject j = parseJson(designReport(e, ReportFormat::Json));
    QVERIFY(designFromJson(QJsonDocument(j["input"].toObject()).toJson().toStdString()) == in);
    checkInputsForPeople(in, designReport(e, ReportFormat::Markdown),
                         designReport(e, ReportFormat::Latex));

    const SimulationResult r = simulate(in, e.design, Plant::Nonlinear, Controller::Lqr);
    const std::string simCsv = simulationReport(r, in, ReportFormat::Csv);
    QVERIFY(inputFromCsv(simCsv, "# ") == in);
    QVERIFY(simCsv.find("# simulation,plant,nonlinear,\n# simulation,controller,lqr,\n") !=
            std::string::npos);
    const QJsonObject sj = parseJson(simulationReport(r, in, ReportFormat::Json));
    QVERIFY(designFromJson(QJsonDocument(sj["input"].toObject()).toJson().toStdString()) == in);
    checkInputsForPeople(in, simulationReport(r, in, ReportFormat::Markdown),
                         simulationReport(r, in, ReportFormat::Latex));
}

void TestReport::latexIsTypeset() {
    // Issue 19.7: symbols and units in math mode, true minus signs, the paper's comparison.
    const Evaluation e = evaluate(presetInput(Preset::Paper));
    const std::string tex = designReport(e, ReportFormat::Latex);
    QVERIFY2(tex.find("\\^{}") == std::string::npos, tex.c_str());
    QVERIFY(tex.find("theta\\_") == std::string::npos && tex.find("booktabs") == std::string::npos);
    QVERIFY(tex.find("gravity $g$ & $9.81$ & $\\mathrm{m/s^{2}}$ \\\\\n") != std::string::npos);
    QVERIFY(tex.find("setpoint $\\theta_{r}$ & $0.5$ & $\\mathrm{rad}$ \\\\\n") !=
            std::string::npos);
    QVERIFY(tex.find("\n$K_{1}$ & $-0.07196384809$ & $\\mathrm{N\\,m/rad}$ \\\\\n") !=
            std::string::npos);
    QVERIFY(tex.find("$6.033115008\\times 10^{-17}$") != std::string::npos ||
            tex.find("\\times 10^{-") != std::string::npos);
    // No number in text mode: every value, and every number after a space in a sentence, is
    // inside $...$ (a label may say "event 1").
    static const QRegularExpression textNumber(QStringLiteral("^-?[0-9]| -[0-9]"));
    for (const QString& line : QString::fromStdString(tex).split('\n')) {
        const QStringList cells = line.split(QStringLiteral(" & "));
        for (qsizetype i = 1; i < cells.size(); ++i) {
            QVERIFY2(!textNumber.match(cells[i]).hasMatch(), qPrintable(line));
        }
        QVERIFY2(!line.contains(QRegularExpression(QStringLiteral(" -[0-9]"))), qPrintable(line));
    }
    // Values: numbers in math mode with a true minus and powers of ten, the rest escaped.
    using report_detail::texValue;
    QCOMPARE(texValue("1e-06"), std::string("$10^{-6}$"));
    QCOMPARE(texValue("-1.5e-05"), std::string("$-1.5\\times 10^{-5}$"));
    QCOMPARE(texValue("0.8 - 1.4e+20i"),
             std::string("$0.8$ $-$ $1.4\\times 10^{20}\\,\\mathrm{i}$"));
    QCOMPARE(texValue("-"), std::string("--"));
    QCOMPARE(texValue("|z| < 1_a^b"),
             std::string("\\textbar{}z\\textbar{} \\textless{} $1$\\_a\\textasciicircum{}b"));
    QCOMPARE(report_detail::texSymbol("m_p_true"), std::string("m_{p,\\mathrm{true}}"));
    QCOMPARE(report_detail::texSymbol("theta(0)"), std::string("\\theta(0)"));
    QCOMPARE(report_detail::texUnit("1/(kg m^2)"), std::string("$\\mathrm{1/(kg\\,m^{2})}$"));
    QVERIFY(tex.find("The paper's printed values") != std::string::npos);
    QVERIFY(tex.find("LQR $K_{1}$ & $\\mathrm{N\\,m/rad}$ & $-0.71963$ & $-0.07196384809$ "
                     "\\\\*\n\\multicolumn{4}{@{}p{0.9\\linewidth}@{}}{\\quad\\small "
                     "erratum: decimal point slipped: the gain is $-0.07196$;") !=
            std::string::npos);
}

void TestReport::latexCompiles_data() {
    QTest::addColumn<QString>("tex");
    DesignInput singular = presetInput(Preset::Paper);
    singular.period = 0.4788355371; // the deadbeat fails, warnings
    const DesignInput everything = everythingSet();
    for (const auto& [name, in] :
         {std::pair{"paper", presetInput(Preset::Paper)},
          std::pair{"theta0 = 0", presetInput(Preset::PaperTheta0Zero)},
          std::pair{"singular sampling", singular}, std::pair{"every field set", everything}}) {
        const Evaluation e = evaluate(in);
        QTest::newRow((std::string("design, ") + name).c_str())
            << QString::fromStdString(designReport(e, ReportFormat::Latex));
        const SimulationResult r = simulate(in, e.design, Plant::Nonlinear, Controller::Lqr);
        QTest::newRow((std::string("simulate, ") + name).c_str())
            << QString::fromStdString(simulationReport(r, in, ReportFormat::Latex));
    }
}

void TestReport::latexCompiles() {
    // Issue 19.7: each LaTeX output compiles in a plain article with no box overfull by more
    // than 1 pt (README.md, "File formats": it needs longtable).
    const QString pdflatex = QStandardPaths::findExecutable(QStringLiteral("pdflatex"));
    if (pdflatex.isEmpty()) {
        QSKIP("pdflatex is not installed (apt-get install texlive-latex-base)");
    }
    QFETCH(QString, tex);
    QTemporaryDir dir;
    QFile report(dir.filePath("report.tex")), doc(dir.filePath("doc.tex"));
    QVERIFY(report.open(QIODevice::WriteOnly) && doc.open(QIODevice::WriteOnly));
    report.write(tex.toUtf8());
    report.close();
    doc.write("\\documentclass{article}\n\\usepackage{longtable}\n\\begin{document}\n"
              "\\input{report}\n\\end{document}\n");
    doc.close();
    QProcess p;
    p.setWorkingDirectory(dir.path());
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(pdflatex, {"-halt-on-error", "-interaction=nonstopmode", "doc.tex"});
    QVERIFY(p.waitForFinished(120000));
    const QString out = QString::fromUtf8(p.readAll());
    QVERIFY2(p.exitCode() == 0, qPrintable(out.right(3000)));
    QFile log(dir.filePath("doc.log"));
    QVERIFY(log.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(log.readAll());
    const QStringList overfull = overfullBoxes(text);
    QVERIFY2(overfull.isEmpty(), qPrintable(overfull.join('\n')));
    QVERIFY2(!text.contains("Missing character"), qPrintable(text.right(3000)));
    QVERIFY(QFile::exists(dir.filePath("doc.pdf")));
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
    QVERIFY(csv.find("lqr,K.0," + formatExact(d.design.lqr.value->K(0)) + ",N m/rad\n") !=
            std::string::npos);
    const std::string tex = designReport(d, ReportFormat::Latex);
    QVERIFY(tex.find("\\begin{longtable}") != std::string::npos);
    QVERIFY(tex.find("operating point $\\theta_{0}$ & $0.5$ & $\\mathrm{rad}$ \\\\\n") !=
            std::string::npos);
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
    // The CSV, a machine format, keeps the computed doubles, one a cell.
    QVERIFY2(csv.find("deadbeat,poles.0.0," + formatExact(db.poles[0].real()) + ",1\n") !=
                 std::string::npos,
             csv.c_str());
    QVERIFY2(tex.find("\npole 1 & $0$ (double) &  \\\\\n") != std::string::npos, tex.c_str());
    // A real pole keeps its ten digits.
    const std::string pole = lqrPole1.toStdString();
    QVERIFY2(tex.find("\npole 1 & $" + pole + "$ &  \\\\\n") != std::string::npos, tex.c_str());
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
    const std::size_t at =
        static_cast<std::size_t>(Evaluation::index(Controller::Deadbeat, Plant::Nonlinear));
    QVERIFY2(csv.find("responses," + std::to_string(at) + ".steadyStateError," +
                      formatExact(*m.steadyStateError) + ",rad\n") != std::string::npos,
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
    const std::string md = simulationReport(r, in, ReportFormat::Markdown);
    QVERIFY2(md.find("| 0.1 | 0.25 | 4.819343991 | -0.08659635601 |\n| 0.2 | 0.5 | 0 | "
                     "0.07191383079 |\n") != std::string::npos,
             md.c_str());
    const std::string tex = simulationReport(r, in, ReportFormat::Latex);
    QVERIFY2(tex.find("$0.2$ & $0.5$ & $0$ & $0.07191383079$ \\\\\n") != std::string::npos,
             tex.c_str());
    const QStringList csv = QString::fromStdString(simulationReport(r, in, ReportFormat::Csv))
                                .split('\n')
                                .filter(QRegularExpression(QStringLiteral("^[^#]")));
    QCOMPARE(csv[3].split(',')[2].toDouble(), r.velocity[2]);
}

void TestReport::simulationCsv() {
    const DesignInput in = presetInput(Preset::Paper);
    const Design d = computeDesign(in);
    const SimulationResult r = simulate(in, d, Plant::Linear, Controller::Deadbeat);
    const QString csv = QString::fromStdString(simulationReport(r, in, ReportFormat::Csv));
    const QStringList lines =
        csv.split('\n', Qt::SkipEmptyParts).filter(QRegularExpression(QStringLiteral("^[^#]")));
    QCOMPARE(lines.size(), 92); // header + 91 samples (after the inputs)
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
    const QJsonObject j = parseJson(simulationReport(r, in, ReportFormat::Json));
    QCOMPARE(j["t"].toArray().size(), 91);
    QCOMPARE(j["plant"].toString(), QStringLiteral("nonlinear"));
    const std::string md = simulationReport(r, in, ReportFormat::Markdown);
    QVERIFY(md.find("\n| t (s) | theta (rad) |") != std::string::npos);
    const std::string tex = simulationReport(r, in, ReportFormat::Latex);
    QVERIFY(tex.find("\\endhead") != std::string::npos); // the header on every page
}

void TestReport::parsesFormat() {
    QCOMPARE(parseReportFormat("latex"), ReportFormat::Latex);
    QCOMPARE(parseReportFormat("octave"), ReportFormat::Octave);
    QCOMPARE(parseReportFormat("python"), ReportFormat::Python);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseReportFormat("xml"));
}

void TestReport::checkScripts() {
    // The data lines hold the model's parameters and ArmTune's numbers with 17 significant
    // digits (the paper's LQR gain, docs/method.md section 3.5); the bodies (run in
    // test_cli_check_scripts) compute the rest.
    const Evaluation e = evaluate(presetInput(Preset::Paper));
    const std::string octave = designReport(e, ReportFormat::Octave);
    QCOMPARE(octave, octaveCheckScript(e));
    QVERIFY(octave.find("\nm = 0.1019367991845056;") != std::string::npos);
    QVERIFY(octave.find("\ntheta0 = theta_r;") != std::string::npos);
    QVERIFY(octave.find("\nat_lqr_K = [" + formatNumber(e.design.lqr.value->K(0), 17) + ", " +
                        formatNumber(e.design.lqr.value->K(1), 17) + "];") != std::string::npos);
    QVERIFY(octave.find("at_lqr_K = [-0.0719638480903") != std::string::npos);
    const std::string python = designReport(e, ReportFormat::Python);
    QCOMPARE(python, pythonCheckScript(e));
    QVERIFY(python.rfind("#!/usr/bin/env python3\n", 0) == 0);
    QVERIFY(python.find("\nat_H = np.array([[" + formatNumber(e.design.discrete.H(0), 17) + "], [" +
                        formatNumber(e.design.discrete.H(1), 17) + "]])") != std::string::npos);
    QVERIFY(python.find("scipy.linalg.solve_discrete_are(G, H, Q, Rm)") != std::string::npos);

    // A design without its deadbeat (singular sampling, docs/method.md section 3) has no script.
    DesignInput singular = presetInput(Preset::Paper);
    singular.period = 0.47883553707136794;
    const Evaluation bad = evaluate(singular);
    QVERIFY(!bad.design.deadbeat.ok());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, octaveCheckScript(bad));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, pythonCheckScript(bad));
    try {
        pythonCheckScript(bad);
    } catch (const std::invalid_argument& x) {
        QVERIFY2(std::string(x.what()).find("--format python: the script checks the deadbeat") !=
                     std::string::npos,
                 x.what());
    }
    const SimulationResult r = simulate(e.input, e.design, Plant::Linear, Controller::Lqr);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             simulationReport(r, e.input, ReportFormat::Octave));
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

void TestReport::commandLineIsExact() {
    // Found by fuzz_cli: --disturbance 2:7% (a fraction 7 / 100 = 0.07) was written back as
    // 2:7.000000000000001% (0.07 * 100), which reads as another fraction; a requirement's
    // bound was cut to 10 digits. The command line the header prints must give the design
    // again.
    DesignInput in = presetInput(Preset::Paper);
    Disturbance d;
    d.time = 2.0;
    d.size = 7.0 / 100.0;
    d.unit = DisturbanceUnit::FractionOfSetpoint;
    in.disturbances = {d};
    d.size = 12.3456789012345 / 100.0;
    in.disturbances.push_back(d);
    in.requirements = {parseRequirement("settling<=0.12345678912345")};
    const QString line = QString::fromStdString(designCommandLine(in));
    QVERIFY2(line.contains(" --disturbance 2:7% --disturbance 2:12.3456789012345% "),
             qPrintable(line));
    QVERIFY2(line.endsWith(" --require settling<=0.12345678912345"), qPrintable(line));
}

QTEST_APPLESS_MAIN(TestReport)
#include "test_report.moc"
