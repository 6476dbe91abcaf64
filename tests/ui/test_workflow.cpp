// The design workflow: files (round trip, bad files, title and modified mark, unsaved
// changes), undo with one step per slider drag, settings in a temporary file (and corrupt
// settings), the disturbance editor, the gain schedule, and every export with its failure
// paths.

#include "code_export.h"
#include "compare.h"

#include "design_file.h"
#include "disturbance_editor.h"
#include "document.h"
#include "evaluator.h"
#include "exporter.h"
#include "gain_schedule.h"
#include "main_window.h"
#include "parameter_panel.h"
#include "response_plots.h"

#include <qcustomplot.h>

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDomDocument>
#include <QFile>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QStandardItemModel>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <unistd.h>

using namespace armtune;
using namespace armtune::ui;

namespace {
QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
void writeText(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}
/// A window whose dialogs are answered by the test.
struct Harness {
    explicit Harness(QSettings* settings = nullptr) : window(settings) {
        window.setErrorSink([this](const QString& m) { errors << m; });
        window.setSaveQuestion([this] {
            ++questions;
            return answer;
        });
        window.setFileChooser([this](const QString&, const QString&, bool) { return nextPath; });
    }
    MainWindow window;
    QStringList errors;
    int questions = 0;
    QMessageBox::StandardButton answer = QMessageBox::Cancel;
    QString nextPath;
};
} // namespace

class TestWorkflow : public QObject {
    Q_OBJECT
private slots:
    void saveOpenRoundTrip();
    void badFileKeepsDesign();
    void unsavedChangesAsk();
    void sliderDragIsOneUndoStep();
    void noStepWithoutChange();
    void presetsAreUndoable();
    void settingsRestoreLayoutAndDesign();
    void corruptSettingsFallBack();
    void disturbanceEditor();
    void gainSchedule();
    void exportGainTables();
    void exportImages();
    void exportPaperFigureAndSeries();
    void exportFailuresLeaveFilesIntact();
    void fileVanishesBeforeSave();
    void examplesLoad();
    void exportControllerCode();
};

void TestWorkflow::saveOpenRoundTrip() {
    QTemporaryDir dir;
    Harness h;
    MainWindow& w = h.window;
    QVERIFY(w.windowTitle().startsWith("Untitled"));
    QVERIFY(!w.isWindowModified());
    w.parameters()->control("period")->setValue(0.05);
    w.parameters()->control("arm.damping")->setValue(0.01);
    QVERIFY(w.isWindowModified());
    const QString path = dir.filePath("arm.json");
    QVERIFY(w.saveFileAs(path));
    QVERIFY(!w.isWindowModified());
    QVERIFY(w.windowTitle().startsWith("arm.json"));
    const DesignInput saved = w.document()->input();
    QCOMPARE(readDesignFile(path.toStdString()), saved);
    // Open it in a fresh window: the same input, the same results.
    Harness other;
    QVERIFY(other.window.openFile(path));
    QCOMPARE(other.window.document()->input(), saved);
    QCOMPARE(other.window.recentFiles().value(0), QFileInfo(path).absoluteFilePath());
    QVERIFY(other.window.windowTitle().startsWith("arm.json"));
    QCOMPARE(other.window.document()->undoStack()->count(), 0);
}

void TestWorkflow::badFileKeepsDesign() {
    QTemporaryDir dir;
    Harness h;
    h.window.parameters()->control("period")->setValue(0.07);
    const DesignInput before = h.window.document()->input();
    const QString path = dir.filePath("bad.json");
    writeText(path, R"({"format": "armtune-design", "version": 1, "arm": {"mass": -2}})");
    QVERIFY(!h.window.openFile(path));
    QCOMPARE(h.errors.size(), 1);
    QVERIFY2(h.errors[0].contains("arm.mass: must be in [0.001, 1000] kg"),
             qPrintable(h.errors[0]));
    QCOMPARE(h.window.document()->input(), before);
    QVERIFY(h.window.isWindowModified());
    writeText(path, "{\n\"format\": \"armtune-design\",\n\"version\": 1,,\n}");
    QVERIFY(!h.window.openFile(path));
    QVERIFY2(h.errors[1].contains("bad.json:3:"), qPrintable(h.errors[1]));
    QCOMPARE(h.window.document()->input(), before);
}

void TestWorkflow::unsavedChangesAsk() {
    QTemporaryDir dir;
    Harness h;
    h.window.show();
    QVERIFY(h.window.close()); // nothing to save: no question
    QCOMPARE(h.questions, 0);
    h.window.show();
    h.window.parameters()->control("q1")->setValue(10.0);
    h.answer = QMessageBox::Cancel;
    QVERIFY(!h.window.close());
    QCOMPARE(h.questions, 1);
    h.answer = QMessageBox::Save;
    h.nextPath = dir.filePath("saved.json");
    QVERIFY(h.window.close());
    ARMTUNE_COMPARE_ABS(readDesignFile(h.nextPath.toStdString()).q1, 10.0, 0.0);
}

void TestWorkflow::sliderDragIsOneUndoStep() {
    Harness h;
    QUndoStack* undo = h.window.document()->undoStack();
    QSlider* slider = h.window.parameters()->control("period")->slider();
    slider->setSliderDown(true); // a drag: many positions, one step
    for (int step = 1; step <= 20; ++step) {
        slider->setValue(slider->value() + 5);
    }
    QVERIFY(h.window.plots()->isFastDrawing()); // no antialiasing while dragging
    slider->setSliderDown(false);               // release
    QVERIFY(!h.window.plots()->isFastDrawing());
    QCOMPARE(h.window.plots()->plot()->notAntialiasedElements(), QCP::aeNone);
    QCOMPARE(undo->count(), 1);
    QVERIFY(h.window.document()->input().period > 0.1);
    // A second drag is a second step.
    slider->setSliderDown(true);
    slider->setValue(slider->value() - 30);
    slider->setValue(slider->value() - 30);
    slider->setSliderDown(false);
    QCOMPARE(undo->count(), 2);
    undo->undo();
    undo->undo();
    ARMTUNE_COMPARE_ABS(h.window.document()->input().period, 0.1, 0.0);
    ARMTUNE_COMPARE_ABS(h.window.parameters()->control("period")->value(), 0.1, 0.0);
    QVERIFY(!h.window.isWindowModified());
    undo->redo();
    QVERIFY(h.window.document()->input().period > 0.1);
    // Typed values are separate steps, as are different fields.
    h.window.parameters()->control("q1")->setValue(5);
    h.window.parameters()->control("q1")->setValue(6);
    h.window.parameters()->control("q2")->setValue(2);
    QCOMPARE(undo->count(), 4);
}

void TestWorkflow::noStepWithoutChange() {
    Harness h;
    h.window.parameters()->control("period")->setValue(0.1); // already 0.1
    h.window.setDesign(presetInput(Preset::Paper));          // already the paper's
    QCOMPARE(h.window.document()->undoStack()->count(), 0);
}

void TestWorkflow::presetsAreUndoable() {
    Harness h;
    h.window.setDesign(presetInput(Preset::PaperTheta0Zero));
    ARMTUNE_COMPARE_REL(h.window.evaluator()->evaluation().design.model.C1, 49.05, 1e-12);
    h.window.document()->undoStack()->undo();
    ARMTUNE_COMPARE_REL(h.window.evaluator()->evaluation().design.model.C1, 43.04542466, 1e-9);
    QVERIFY(h.window.parameters()->linearizeAtSetpoint()->isChecked());
}

void TestWorkflow::settingsRestoreLayoutAndDesign() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    const QString file = dir.filePath("kept.json");
    {
        QSettings settings(ini, QSettings::IniFormat);
        Harness h(&settings);
        h.window.show();
        h.window.parameters()->control("setpoint")->setValue(1.0);
        QVERIFY(h.window.saveFileAs(file));
        h.window.parameters()->control("r")->setValue(3.0); // unsaved, then discarded
        h.window.parameters()->limitTorque()->setChecked(true);
        h.answer = QMessageBox::Discard;
        h.window.findChild<QDockWidget*>("polesDock")->hide();
        QVERIFY(h.window.close());
    }
    QSettings settings(ini, QSettings::IniFormat);
    Harness h(&settings);
    // Issue 11.1: what comes back is what the user kept, the file, linked to it (issue 19.16:
    // Save writes there without asking), its title and modified mark matching the disk.
    QCOMPARE(h.window.document()->input(), readDesignFile(file.toStdString()));
    ARMTUNE_COMPARE_ABS(h.window.document()->input().setpoint, 1.0, 0.0);
    ARMTUNE_COMPARE_ABS(h.window.document()->input().r, 1.0, 0.0);
    QVERIFY(!h.window.document()->input().simulation.limitTorque);
    QCOMPARE(h.window.document()->filePath(), QFileInfo(file).absoluteFilePath());
    QVERIFY(h.window.windowTitle().startsWith("kept.json"));
    QVERIFY(!h.window.isWindowModified());
    QCOMPARE(h.window.recentFiles(), QStringList{QFileInfo(file).absoluteFilePath()});
    QVERIFY(h.window.findChild<QDockWidget*>("polesDock")->isHidden());
    QVERIFY(h.window.statusText().indexOf("could not be read") < 0);
    // Reset to the paper example is one action (and undoable).
    h.window.findChild<QAction*>("resetToPaper")->trigger();
    QCOMPARE(h.window.document()->input(), presetInput(Preset::Paper));
}

void TestWorkflow::corruptSettingsFallBack() {
    QTemporaryDir dir;
    const QString ini = dir.filePath("armtune.ini");
    {
        QSettings settings(ini, QSettings::IniFormat);
        settings.setValue("design/last", "{not json");
        settings.setValue("window/state", QByteArray("garbage"));
        settings.sync();
    }
    QSettings settings(ini, QSettings::IniFormat);
    Harness h(&settings);
    QCOMPARE(h.window.document()->input(), presetInput(Preset::Paper));
    QVERIFY2(h.window.statusText().contains("could not be read"),
             qPrintable(h.window.statusText()));
}

void TestWorkflow::disturbanceEditor() {
    Harness h;
    DisturbanceEditor* editor = h.window.disturbances();
    QCOMPARE(editor->table()->model()->rowCount(), 2); // the paper's two events
    editor->addEvent();
    QCOMPARE(h.window.document()->input().disturbances.size(), std::size_t(3));
    Disturbance pulse;
    pulse.time = 1.0;
    pulse.kind = DisturbanceKind::TorquePulse;
    pulse.size = 0.02;
    pulse.width = 0.3;
    editor->setEvent(2, pulse);
    // The rows are in time order: the pulse at 1 s is the first event now.
    const Disturbance& stored = h.window.document()->input().disturbances[0];
    QCOMPARE(stored.kind, DisturbanceKind::TorquePulse);
    QCOMPARE(stored.unit, DisturbanceUnit::NewtonMetres); // kept consistent with the kind
    // The pulse moves the deadbeat off the setpoint after 1 s on the linear model.
    const SimulationResult& r = *h.window.evaluator()
                                     ->evaluation()
                                     .response(Controller::Deadbeat, Plant::Linear)
                                     .result.value;
    ARMTUNE_COMPARE_ABS(r.angle[10], 0.5, 1e-12);
    QVERIFY(std::abs(r.angle[11] - 0.5) > 1e-3);
    QCOMPARE(h.window.plots()->markerTimes().size(), 3);
    editor->table()->selectRow(0);
    editor->removeSelected();
    QCOMPARE(h.window.document()->input().disturbances.size(), std::size_t(2));
    QCOMPARE(editor->table()->model()->rowCount(), 2);
    // Every edit is an undo step; undo brings the rows back.
    h.window.document()->undoStack()->undo();
    QCOMPARE(editor->table()->model()->rowCount(), 3);
    editor->restorePaperEvents();
    QCOMPARE(h.window.document()->input().disturbances, presetInput(Preset::Paper).disturbances);
    // The kind's choice holds the unit: "Jump (rad)" makes the first event a jump of 0.05 rad.
    // (test_disturbance_editor has the keyboard; here the model's edit of the kind.)
    QAbstractItemModel* model = editor->table()->model();
    QCOMPARE(model->index(0, 1).data().toString(), QStringLiteral("Jump (%)"));
    QVERIFY(model->setData(model->index(0, 1), 1));
    const Disturbance& jump = h.window.document()->input().disturbances[0];
    QCOMPARE(jump.kind, DisturbanceKind::OutputJump);
    QCOMPARE(jump.unit, DisturbanceUnit::Radians);
    QCOMPARE(jump.size, 0.05); // 10 % of 0.5 rad, the same jump
    QVERIFY(model->setData(model->index(0, 1), 3));
    QCOMPARE(h.window.document()->input().disturbances[0].kind, DisturbanceKind::TorquePulse);
    QCOMPARE(h.window.document()->input().disturbances[0].unit, DisturbanceUnit::NewtonMetres);
}

void TestWorkflow::gainSchedule() {
    Harness h;
    const std::vector<GainRow> rows = h.window.evaluator()->gainSchedule(181);
    QCOMPARE(rows.size(), std::size_t(181));
    // theta0 = 0 is row 90: docs/method.md section 4, second case (setpoint 0.5, T = 0.1).
    ARMTUNE_COMPARE_ABS(rows[90].theta0, 0.0, 1e-15);
    ARMTUNE_COMPARE_REL(rows[90].deadbeatK(0), 0.1686230312, 1e-9);
    ARMTUNE_COMPARE_REL(rows[90].lqrK(0), -0.08969977534, 1e-9);
    h.window.show();
    h.window.findChild<QDockWidget*>("scheduleDock")->raise();
    QApplication::processEvents();
    QVERIFY(h.window.schedule()->isVisible());
    QTRY_VERIFY_WITH_TIMEOUT(!h.window.schedule()->isBusy(), 30000); // on its worker thread
    QCOMPARE(h.window.schedule()->rows().size(), std::size_t(181));
    QCOMPARE(h.window.schedule()->plot()->graph(0)->dataCount(), 181);
}

void TestWorkflow::exportGainTables() {
    QTemporaryDir dir;
    Harness h;
    const Evaluation& e = h.window.evaluator()->evaluation();
    // JSON parses back with the gains and the design parameters.
    QVERIFY(exportGainTable(e, dir.filePath("g.json")).isEmpty());
    const QJsonObject j = QJsonDocument::fromJson(readAll(dir.filePath("g.json"))).object();
    ARMTUNE_COMPARE_REL(j["deadbeat"].toObject()["K"].toArray()[0].toDouble(), 0.1853829893, 1e-9);
    QCOMPARE(j["input"].toObject()["period"].toDouble(), 0.1);
    // CSV, Markdown, LaTeX, header: structure and the parameters they came from.
    QVERIFY(exportGainTable(e, dir.filePath("g.csv")).isEmpty());
    QVERIFY(readAll(dir.filePath("g.csv"))
                .startsWith("section,quantity,value,unit\narmtune,,")); // then the design file
    QVERIFY(exportGainTable(e, dir.filePath("g.md")).isEmpty());
    QVERIFY(readAll(dir.filePath("g.md")).contains("| sampling period T | 0.1 | s |"));
    QVERIFY(exportGainTable(e, dir.filePath("g.tex")).isEmpty());
    const QByteArray tex = readAll(dir.filePath("g.tex"));
    QVERIFY(tex.contains("\\begin{longtable}") && tex.contains("\\endhead") &&
            tex.contains("sampling period $T$ & $0.1$ & $\\mathrm{s}$"));
    QVERIFY(exportGainTable(e, dir.filePath("gains.h")).isEmpty());
    const QByteArray header = readAll(dir.filePath("gains.h"));
    QVERIFY(header.contains("#define ARMTUNE_DEADBEAT_K1 0.18538298931"));
    QVERIFY(header.contains("#define ARMTUNE_LQR_K1 (-0.0719638480"));
    QVERIFY(header.contains("T = 0.1 s"));
    QVERIFY(!exportGainTable(e, dir.filePath("g.txt")).isEmpty()); // unknown extension
    QVERIFY(!QFile::exists(dir.filePath("g.txt")));
}

void TestWorkflow::exportImages() {
    QTemporaryDir dir;
    Harness h;
    h.window.resize(1400, 900);
    QCustomPlot* plot = h.window.plots()->plot();
    const DesignInput& in = h.window.document()->input();
    const int rows = plot->plotLayout()->rowCount(); // the legend and the three plots
    QCOMPARE(rows, 4);
    QVERIFY(exportImage(plot, in, dir.filePath("p.png"), {800, 600, 2.0}).isEmpty());
    const QImage png(dir.filePath("p.png"));
    QCOMPARE(png.size(), QSize(1600, 1200)); // 800 x 600 at scale 2
    QVERIFY(exportImage(plot, in, dir.filePath("p.svg"), {800, 600, 1.0}).isEmpty());
    QDomDocument svg;
    QVERIFY(svg.setContent(readAll(dir.filePath("p.svg"))));
    QCOMPARE(svg.documentElement().tagName(), QStringLiteral("svg"));
    // Vector drawing: the curves are polylines, the labels text.
    QVERIFY(svg.elementsByTagName("polyline").size() + svg.elementsByTagName("path").size() > 10);
    QVERIFY(svg.elementsByTagName("text").size() > 10);
    // The caption, with the window's symbols (issue 19.24).
    QVERIFY(readAll(dir.filePath("p.svg")).contains("θr = 0.5 rad"));
    QVERIFY(!readAll(dir.filePath("p.svg")).contains("theta_r"));
    // Issue 19.2: a caption with XML's special characters stays well-formed XML.
    const QByteArray special = renderPlot(plot, QStringLiteral("|u| <= 0.05 N m & \"more\""),
                                          ImageFormat::Svg, {800, 600, 1.0});
    QDomDocument specialSvg;
    QVERIFY(specialSvg.setContent(special));
    QCOMPARE(specialSvg.elementsByTagName("desc").item(0).toElement().text(),
             QStringLiteral("|u| <= 0.05 N m & \"more\""));
    QVERIFY(exportImage(plot, in, dir.filePath("p.pdf"), {800, 600, 1.0}).isEmpty());
    const QByteArray pdf = readAll(dir.filePath("p.pdf"));
    QVERIFY(pdf.startsWith("%PDF-"));
    QCOMPARE(pdf.count("/Type /Page\n") + pdf.count("/Type /Page\r") + pdf.count("/Type /Page "),
             1);
    QVERIFY(pdf.contains("/MediaBox [0 0 800.000000 600.000000]")); // points: the layout size
    // The live plot's layout is as before (the caption row is removed again).
    QCOMPARE(plot->plotLayout()->rowCount(), rows);
}

void TestWorkflow::exportPaperFigureAndSeries() {
    QTemporaryDir dir;
    Harness h;
    QVERIFY(exportPaperFigure(h.window.evaluator()->disturbed(),
                              h.window.evaluator()->undisturbed(), PlantMode::Linear,
                              dir.filePath("fig.png"), {1200, 900, 1.0})
                .isEmpty());
    QCOMPARE(QImage(dir.filePath("fig.png")).size(), QSize(1200, 900));
    QVERIFY(exportTimeSeries(h.window.evaluator()->evaluation(), dir.filePath("ts.csv")).isEmpty());
    const QByteArray series = readAll(dir.filePath("ts.csv"));
    QVERIFY(series.contains("\n# input,period,0.1,s\n")); // the inputs first
    QList<QByteArray> lines;
    for (const QByteArray& line : series.trimmed().split('\n')) {
        if (!line.startsWith('#')) {
            lines << line;
        }
    }
    QCOMPARE(lines.size(), 92);
    QVERIFY(lines[0].startsWith("t,none.linear.theta,none.linear.omega,none.linear.u,"));
    QCOMPARE(lines[0].count(','), 8 * 3);
    QVERIFY(exportGainSchedule(h.window.evaluator()->gainSchedule(11), dir.filePath("s.csv"))
                .isEmpty());
    QCOMPARE(readAll(dir.filePath("s.csv")).count('\n'), 12);
}

void TestWorkflow::exportFailuresLeaveFilesIntact() {
    QTemporaryDir dir;
    Harness h;
    const Evaluation& e = h.window.evaluator()->evaluation();
    const QString kept = dir.filePath("kept.csv");
    writeText(kept, "old contents");
    // A folder that does not exist, a "folder" that is a file, and a full disk.
    QVERIFY(exportGainTable(e, dir.filePath("missing/g.csv")).contains("cannot create"));
    QVERIFY(exportGainTable(e, kept + "/g.csv").contains("cannot create"));
    const QString full = dir.filePath("full.csv");
    QVERIFY(QFile::link("/dev/full", full)); // a CSV name on a full disk
    QVERIFY(exportTimeSeries(e, full).contains("No space left on device"));
    QFile::remove(full);
    QVERIFY(exportImage(h.window.plots()->plot(), e.input, dir.filePath("missing/p.png"), {})
                .contains("cannot create"));
    // A read-only folder: a chmod binds where the tests do not run as root; as root, /sys is
    // a folder where even root may not create files.
    QString readOnly = QStringLiteral("/sys");
    QTemporaryDir locked;
    if (geteuid() != 0) {
        readOnly = locked.path();
        QVERIFY(QFile::setPermissions(readOnly, QFileDevice::ReadOwner | QFileDevice::ExeOwner));
    }
    const QString refused = exportGainTable(e, readOnly + "/g.csv");
    QVERIFY2(refused.contains("cannot create") && refused.contains("Permission denied"),
             qPrintable(refused));
    QCOMPARE(readAll(kept), QByteArray("old contents"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"kept.csv"});
    // Through the window, the user is told and nothing changes.
    h.nextPath = "/dev/full";
    QVERIFY(!h.window.saveFileAs("/dev/full"));
    QVERIFY(h.errors.last().contains("No space left on device"));
}

void TestWorkflow::fileVanishesBeforeSave() {
    // The design's file is deleted while it is open: Save writes it anew. Its folder is then
    // deleted too: Save fails, says where and why, and the design stays as it was, unsaved.
    QTemporaryDir dir;
    const QString folder = dir.filePath("project");
    QVERIFY(QDir().mkpath(folder));
    const QString path = folder + "/arm.json";
    Harness h;
    MainWindow& w = h.window;
    QVERIFY(w.saveFileAs(path));
    QVERIFY(w.openFile(path));
    w.parameters()->control("period")->setValue(0.05);
    QVERIFY(QFile::remove(path));
    QVERIFY(w.saveFile());
    QVERIFY(!w.isWindowModified());
    QCOMPARE(readDesignFile(path.toStdString()), w.document()->input());
    w.parameters()->control("period")->setValue(0.06);
    const DesignInput edited = w.document()->input();
    QVERIFY(QDir(folder).removeRecursively());
    QVERIFY(!w.saveFile());
    QVERIFY2(h.errors.last().contains(path) &&
                 h.errors.last().contains("No such file or directory"),
             qPrintable(h.errors.last()));
    QVERIFY(w.isWindowModified());
    QCOMPARE(w.document()->input(), edited);
    QVERIFY(!QFileInfo::exists(folder));
}

void TestWorkflow::examplesLoad() {
    Harness h;
    QFile f(":/examples/above-horizontal.json");
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(h.window.document()->openText(f.readAll(), "above").isEmpty());
    ARMTUNE_COMPARE_ABS(h.window.document()->input().setpoint, 2.2, 0.0);
    QVERIFY(h.window.evaluator()->evaluation().design.model.C1 < 0);
    QVERIFY(h.window.windowTitle().startsWith("above"));
}

void TestWorkflow::exportControllerCode() {
    QTemporaryDir dir;
    Harness h;
    MainWindow& w = h.window;
    w.parameters()->control("period")->setValue(0.05);
    CodeExportChoice asked;
    w.setCodeExportQuestion([&](CodeExportChoice& choice) {
        asked = choice;
        choice = {Controller::LqrFinite, CodePrecision::Float, dir.filePath("board")};
        return true;
    });
    QAction* action = w.findChild<QAction*>("exportControllerCode");
    QVERIFY(action);
    action->trigger();
    QVERIFY2(h.errors.isEmpty(), qPrintable(h.errors.join('\n')));
    QVERIFY(asked.folder.endsWith("armtune_controller")); // a folder is proposed
    // The files are what codegen writes for the design on screen.
    const DesignInput in = w.document()->input();
    const ControllerCode code =
        generateControllerCode(in, computeDesign(in), Controller::LqrFinite, CodePrecision::Float);
    QCOMPARE(readAll(dir.filePath("board/armtune_controller.h")),
             QByteArray::fromStdString(code.header));
    QCOMPARE(readAll(dir.filePath("board/armtune_controller.c")),
             QByteArray::fromStdString(code.source));
    QCOMPARE(readAll(dir.filePath("board/test_vectors.csv")),
             QByteArray::fromStdString(code.vectors));
    QVERIFY(code.header.find("#define ARMTUNE_CONTROLLER_PERIOD 0.05f") != std::string::npos);
    // The next export starts from this answer.
    w.setCodeExportQuestion([&](CodeExportChoice& choice) {
        asked = choice;
        return false; // cancelled: nothing happens
    });
    action->trigger();
    QCOMPARE(asked.controller, Controller::LqrFinite);
    QCOMPARE(asked.precision, CodePrecision::Float);
    QCOMPARE(asked.folder, dir.filePath("board"));
    // A folder that cannot be made: the reason, and nothing written.
    writeText(dir.filePath("plain"), "x");
    w.setCodeExportQuestion([&](CodeExportChoice& choice) {
        choice = {Controller::Lqr, CodePrecision::Double, dir.filePath("plain/board")};
        return true;
    });
    action->trigger();
    QCOMPARE(h.errors.size(), 1);
    QVERIFY2(h.errors[0].contains("cannot create the folder"), qPrintable(h.errors[0]));
    // A controller that is off cannot be chosen in the dialog, and says why; an empty folder
    // cannot be exported to.
    const Evaluation e = evaluate(in);
    QTimer::singleShot(0, [&] {
        auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
        QVERIFY(dialog);
        auto* combo = dialog->findChild<QComboBox*>("codeController");
        auto* model = qobject_cast<QStandardItemModel*>(combo->model());
        QCOMPARE(model->rowCount(), 6);
        QCOMPARE(combo->currentText(), QString::fromUtf8(controllerWords(Controller::Lqr)));
        for (int row = 0; row < model->rowCount(); ++row) {
            const auto c = static_cast<Controller>(model->item(row)->data(Qt::UserRole).toInt());
            const bool paper =
                c == Controller::Deadbeat || c == Controller::Lqr || c == Controller::LqrFinite;
            QCOMPARE(model->item(row)->isEnabled(), paper);
            if (!paper) {
                QCOMPARE(model->item(row)->toolTip(),
                         QStringLiteral("turn it on in the Controllers section first"));
            }
        }
        auto* folder = dialog->findChild<QLineEdit*>("codeFolder");
        QPushButton* ok = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
        QVERIFY(ok->isEnabled());
        folder->clear();
        QVERIFY(!ok->isEnabled());
        dialog->reject();
    });
    CodeExportChoice choice;
    choice.folder = dir.filePath("x");
    QVERIFY(!askCodeExport(nullptr, e, choice));
}

QTEST_MAIN(TestWorkflow)
#include "test_workflow.moc"
