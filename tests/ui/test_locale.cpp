// Every number ArmTune writes or shows uses '.', whatever the locale (issue 19.1). The whole
// test runs under a German locale (decimal comma), made with localedef into a temporary
// LOCPATH and chosen with LC_ALL before the QApplication reads it, as a German session
// would; then it does what app/main.cpp does. armtune-cli, armtune-plot and armtune run under
// it too, and write what they write under LC_ALL=C.

#include "evaluator.h"
#include "exporter.h"
#include "figure_export.h"
#include "format.h"
#include "main_window.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QDir>
#include <QDomDocument>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonDocument>
#include <QLabel>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <memory>

using namespace armtune;
using namespace armtune::ui;

namespace {

QString g_skip;           ///< why there is no German locale, or empty
QString g_decimalAtStart; ///< the C library's decimal point once the QApplication had started

/// Makes de_DE.UTF-8 in `dir` and selects it for this process and the programs it starts: an
/// empty string, or why it could not.
QString useGermanLocale(const QString& dir) {
    if (QStandardPaths::findExecutable(QStringLiteral("localedef")).isEmpty()) {
        return QStringLiteral("localedef is not installed (Debian: libc-bin), so no German "
                              "locale can be made to test a decimal comma");
    }
    const QByteArray target = QFile::encodeName(dir + QStringLiteral("/de_DE.UTF-8"));
    // localedef exits 1 for mere warnings: whether the locale is there is what counts.
    const int status =
        std::system(("localedef -i de_DE -f UTF-8 '" + target + "' >/dev/null 2>&1").constData());
    if (!QFile::exists(dir + QStringLiteral("/de_DE.UTF-8/LC_NUMERIC"))) {
        return QStringLiteral("localedef -i de_DE -f UTF-8 failed (status %1; Debian: the "
                              "locales package has the de_DE source)")
            .arg(status);
    }
    qputenv("LOCPATH", QFile::encodeName(dir));
    qputenv("LC_ALL", "de_DE.UTF-8");
    return {};
}

/// A digit, a comma and a digit: a decimal comma ("0,75").
bool hasDecimalComma(const QString& text) {
    static const QRegularExpression comma(QStringLiteral("\\d,\\d"));
    return text.contains(comma);
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

struct Output {
    int exitCode = -1;
    QByteArray out;
};

/// Runs `program` with `args` in this process's environment (German), or with LC_ALL=C.
Output run(const QString& program, const QStringList& args, bool cLocale,
           const QString& home = {}) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (cLocale) {
        env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C"));
    }
    if (!home.isEmpty()) {
        env.insert(QStringLiteral("HOME"), home);
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), home);
    }
    p.setProcessEnvironment(env);
    p.start(program, args);
    Output o;
    if (p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit) {
        o.exitCode = p.exitCode();
        o.out = p.readAllStandardOutput();
    }
    return o;
}

/// The tick labels of every axis of `plot` as last drawn; fails the test where one has a
/// decimal comma. The count of labels with a '.'.
int checkTickLabels(const QCustomPlot& plot, const char* what) {
    int points = 0;
    for (const QCPAxisRect* rect : plot.axisRects()) {
        for (const QCPAxis* axis : rect->axes()) {
            for (const QString& label : axis->tickVectorLabels()) {
                if (label.contains(QLatin1Char(','))) {
                    qWarning("%s: tick label '%s'", what, qPrintable(label));
                    return -1;
                }
                points += label.contains(QLatin1Char('.'));
            }
        }
    }
    return points;
}

/// Shows `w` and waits until it has drawn its first evaluation.
bool shownAndEvaluated(MainWindow& w) {
    w.resize(1500, 950);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w) ||
        !QTest::qWaitFor([&] { return !w.evaluator()->isBusy(); })) {
        return false;
    }
    QApplication::processEvents();
    return true;
}

/// The texts of an SVG's <text> elements; empty when it is not well-formed.
QStringList svgTexts(const QByteArray& svg) {
    QDomDocument doc;
    QStringList texts;
    if (doc.setContent(svg)) {
        const QDomNodeList nodes = doc.elementsByTagName(QStringLiteral("text"));
        for (int i = 0; i < nodes.size(); ++i) {
            texts << nodes.item(i).toElement().text();
        }
    }
    return texts;
}

} // namespace

class TestLocale : public QObject {
    Q_OBJECT
private slots:
    void init();
    void theTestRunsUnderADecimalComma();
    void theWindowShowsPoints();
    void theWindowExportsPoints();
    void theProgramsWritePoints();
};

void TestLocale::init() {
    if (!g_skip.isEmpty()) {
        QSKIP(qPrintable(g_skip));
    }
}

void TestLocale::theTestRunsUnderADecimalComma() {
    // The locale is real: Qt's system locale and the C library wrote "0,75" at the start.
    QCOMPARE(QLocale::system().toString(0.75), QStringLiteral("0,75"));
    QCOMPARE(g_decimalAtStart, QStringLiteral(","));
    // And after main.cpp's setup, '.' for both, with the German messages' locale left alone.
    QCOMPARE(QLocale().toString(0.75), QStringLiteral("0.75"));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", 0.75);
    QCOMPARE(QByteArray(buffer), QByteArray("0.75"));
    QCOMPARE(std::strtod("0.75", nullptr), 0.75);
    QVERIFY(QByteArray(std::setlocale(LC_CTYPE, nullptr)).startsWith("de_DE"));
}

void TestLocale::theWindowShowsPoints() {
    MainWindow w;
    QVERIFY(shownAndEvaluated(w));
    // The plots' tick labels.
    int plots = 0, points = 0;
    for (QCustomPlot* plot : w.findChildren<QCustomPlot*>()) {
        plot->replot(QCustomPlot::rpImmediateRefresh);
        const int n = checkTickLabels(*plot, qPrintable(plot->objectName()));
        QVERIFY2(n >= 0, qPrintable(plot->objectName()));
        points += n;
        ++plots;
    }
    QVERIFY(plots >= 3);
    QVERIFY(points > 10); // the test sees numbers
    // The spin boxes, tables and labels.
    for (const QAbstractSpinBox* box : w.findChildren<QAbstractSpinBox*>()) {
        QVERIFY2(!hasDecimalComma(box->text()), qPrintable(box->text()));
    }
    int cells = 0;
    for (const QAbstractItemView* view : w.findChildren<QAbstractItemView*>()) {
        const QAbstractItemModel* model = view->model();
        for (int r = 0; model && r < model->rowCount(); ++r) {
            for (int c = 0; c < model->columnCount(); ++c) {
                const QString text = model->data(model->index(r, c)).toString();
                QVERIFY2(!hasDecimalComma(text), qPrintable(text));
                cells += text.contains(QLatin1Char('.'));
            }
        }
    }
    QVERIFY(cells > 5);
    for (const QLabel* label : w.findChildren<QLabel*>()) {
        QVERIFY2(!hasDecimalComma(label->text()), qPrintable(label->text()));
    }
    // A spin box of the window's own kind (the export's size dialog has one): '.' too.
    QDoubleSpinBox scale;
    scale.setValue(1.5);
    QCOMPARE(scale.text(), QStringLiteral("1.50"));
}

void TestLocale::theWindowExportsPoints() {
    MainWindow w;
    QVERIFY(shownAndEvaluated(w));
    const Evaluation& e = w.evaluator()->evaluation();
    QTemporaryDir dir;
    QCustomPlot* plot = w.plots()->plot();
    // PNG: the tick labels the export drew (its layout is the last one drawn).
    QVERIFY(exportImage(plot, e.input, dir.filePath("p.png"), {800, 600, 1.0}).isEmpty());
    QVERIFY(checkTickLabels(*plot, "png") > 3);
    // SVG: the texts as written.
    for (const QString& name : {QStringLiteral("p.svg"), QStringLiteral("f.svg")}) {
        const QString path = dir.filePath(name);
        const QString error =
            name == QStringLiteral("p.svg")
                ? exportImage(plot, e.input, path, {800, 600, 1.0})
                : exportPaperFigure(w.evaluator()->disturbed(), w.evaluator()->undisturbed(),
                                    PlantMode::Both, path, {800, 600, 1.0});
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const QStringList texts = svgTexts(readAll(path));
        QVERIFY(texts.size() > 10);
        int points = 0;
        for (const QString& t : texts) {
            QVERIFY2(!hasDecimalComma(t), qPrintable(t));
            points += t.contains(QLatin1Char('.'));
        }
        QVERIFY(points > 3);
    }
    // The gain table, the time series: text through core, which the locale must not reach.
    for (const QString& name : {QStringLiteral("g.md"), QStringLiteral("g.tex"),
                                QStringLiteral("g.h"), QStringLiteral("g.json")}) {
        QVERIFY(exportGainTable(e, dir.filePath(name)).isEmpty());
        const QString text = QString::fromUtf8(readAll(dir.filePath(name)));
        QVERIFY2(!hasDecimalComma(text), qPrintable(name));
        QVERIFY(text.contains(QStringLiteral("0.")));
    }
    QVERIFY(!QJsonDocument::fromJson(readAll(dir.filePath("g.json"))).isNull());
    QVERIFY(exportTimeSeries(e, dir.filePath("t.csv")).isEmpty());
    QList<QByteArray> rows; // after the inputs' "# " lines
    for (const QByteArray& line : readAll(dir.filePath("t.csv")).trimmed().split('\n')) {
        if (!line.startsWith('#')) {
            rows << line;
        }
    }
    QVERIFY(rows.size() > 10);
    QVERIFY(rows[0].startsWith("t,"));
    for (const QByteArray& row : rows) { // a decimal comma would add columns
        QCOMPARE(row.count(','), rows[0].count(','));
    }
}

void TestLocale::theProgramsWritePoints() {
    // Each command's output under the German locale is byte for byte what it is under C.
    const QString cli = QStringLiteral(ARMTUNE_CLI_PATH);
    const QList<QStringList> commands{
        {"design"},
        {"design", "--format", "json"},
        {"design", "--format", "header"},
        {"simulate", "--format", "csv"},
        {"margins", "--delay", "0.01"},
        {"sweep", "--theta0", "0:1:3"},
        {"robustness", "--monte-carlo", "20", "--band"},
    };
    for (const QStringList& args : commands) {
        const Output german = run(cli, args, false), c = run(cli, args, true);
        QCOMPARE(german.exitCode, 0);
        QVERIFY(german.out.contains("0."));
        QVERIFY2(german.out == c.out, qPrintable(args.join(' ')));
    }
    // armtune-plot (Qt, so setlocale(LC_ALL, "")): the same pixels and the same SVG.
    QTemporaryDir dir;
    for (const QString& name : {QStringLiteral("r.png"), QStringLiteral("r.svg"),
                                QStringLiteral("f.png"), QStringLiteral("f.svg")}) {
        QStringList args{"plot", "--plant", "both", "--width", "600", "--height", "450"};
        if (name.startsWith(QLatin1Char('f'))) {
            args << "--figure"
                 << "paper";
        }
        QCOMPARE(
            run(cli, args + QStringList{"--output", dir.filePath("de-" + name)}, false).exitCode,
            0);
        QCOMPARE(run(cli, args + QStringList{"--output", dir.filePath("c-" + name)}, true).exitCode,
                 0);
        const QByteArray german = readAll(dir.filePath("de-" + name));
        QVERIFY(german.size() > 1000);
        QVERIFY2(german == readAll(dir.filePath("c-" + name)), qPrintable(name));
        if (name.endsWith(QStringLiteral(".svg"))) {
            for (const QString& t : svgTexts(german)) {
                QVERIFY2(!hasDecimalComma(t), qPrintable(t));
            }
        }
    }
    // armtune itself: its start-up line ("first frame after 12.3 ms") is printf'd after the
    // QApplication set the locale.
    QTemporaryDir home;
    const Output gui = run(QStringLiteral(ARMTUNE_GUI_PATH),
                           {"--first-frame", "--quit-after-first-frame"}, false, home.path());
    QCOMPARE(gui.exitCode, 0);
    QVERIFY2(QRegularExpression(QStringLiteral("after \\d+\\.\\d ms, resident \\d+\\.\\d MB"))
                 .match(QString::fromUtf8(gui.out))
                 .hasMatch(),
             gui.out.constData());
}

int main(int argc, char** argv) {
    QTemporaryDir locales; // kept until the end: armtune-plot reads it too
    g_skip = locales.isValid() ? useGermanLocale(locales.path())
                               : QStringLiteral("no temporary folder for the locale");
    QApplication app(argc, argv); // setlocale(LC_ALL, ""): the German decimal comma
    g_decimalAtStart = QString::fromLocal8Bit(std::localeconv()->decimal_point);
    if (g_skip.isEmpty() && g_decimalAtStart != QStringLiteral(",")) {
        g_skip = QStringLiteral("the C library did not take the de_DE.UTF-8 that localedef made");
    }
    armtune::ui::useDecimalPoint(); // what app/main.cpp does
    TestLocale test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_locale.moc"
