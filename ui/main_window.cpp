#include "main_window.h"

#include "arm_view.h"
#include "colors.h"
#include "design_file.h"
#include "disturbance_editor.h"
#include "document.h"
#include "evaluator.h"
#include "explorer_panel.h"
#include "exporter.h"
#include "fields.h"
#include "gain_schedule.h"
#include "gains_panel.h"
#include "loop_panel.h"
#include "min_time_panel.h"
#include "paper_panel.h"
#include "parameter_panel.h"
#include "pins_panel.h"
#include "pole_plot.h"
#include "recovery.h"
#include "requirements_panel.h"
#include "response_plots.h"
#include "robustness_panel.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLayout>
#include <QMenuBar>
#include <QPixmapCache>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <type_traits>

namespace armtune::ui {

namespace {
constexpr int kMaxRecent = 8;

QString joinProblems(const QString& a, const QString& b) {
    return a.isEmpty() ? b : a + QLatin1Char(' ') + b;
}
} // namespace

MainWindow::MainWindow(QSettings* settings, QWidget* parent)
    : QMainWindow(parent), m_settings(settings) {
    setObjectName("mainWindow");
    // Qt's pixmap cache (the style's drawings of header sections, buttons and frames, one per
    // size and state) may hold 10 MB: with the sizes a long session's tables and labels go
    // through, it filled to that over some 6000 edits, most of the window's growth in memory.
    // 1 MB keeps what is drawn again and again (test_soak).
    QPixmapCache::setCacheLimit(kPixmapCacheKilobytes);
#ifdef __GLIBC__
    // A fixed mmap threshold: blocks of 64 kB and more (a study's results, a long response) are
    // mapped on their own and given back whole when freed. glibc's default raises the threshold
    // after the first such block is freed, and then they come from the heap, where they leave
    // holes among the long-lived blocks: the soak's resident memory crept up 0.35 MB a
    // thousand edits with its default, 0.2 MB with this (test_soak).
    mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);
#endif
    m_document = new Document(this);
    m_evaluator = new Evaluator(this);
    m_parameters = new ParameterPanel;
    m_plots = new ResponsePlots;
    m_gains = new GainsPanel;
    m_loop = new LoopPanel;
    m_poles = new PolePlot;
    m_arm = new ArmPanel;
    m_paper = new PaperPanel;
    m_disturbances = new DisturbanceEditor;
    m_requirements = new RequirementsPanel;
    m_explorer = new ExplorerPanel;
    m_schedule = new GainSchedulePanel([](const DesignInput& in, bool follows) {
        return Evaluator::gainScheduleOf(in, 181, follows);
    });
    m_robustness = new RobustnessPanel;
    m_minTime = new MinTimePanel;
    m_pins = new Pins(this);
    m_shown = m_evaluator->sharedEvaluation();
    // The plots with the pins' line under them (shown while there is any).
    auto* central = new QWidget;
    central->setObjectName("plotsArea");
    m_pinsPanel = new PinsPanel(m_pins, central);
    auto* centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    centralLayout->addWidget(m_plots, 1);
    centralLayout->addWidget(m_pinsPanel);
    setCentralWidget(central);
    setDefaultDialogs();
    buildDocks();
    buildToolBar();
    m_status = new StatusLine;
    m_status->setObjectName("statusMessage");
    m_status->setTextFormat(Qt::PlainText);
    statusBar()->addWidget(m_status, 1);
    buildFileMenu();
    buildEditMenu();
    buildDesignMenu();
    buildViewMenu();
    buildHelpMenu();
    rebuildRecentMenu();
    connectPanels();
    m_requirements->setInput(m_document->input());
    m_explorer->setInput(m_document->input());
    for (QAction* action : findChildren<QAction*>()) { // once: a spin box's every key asks
        if (!action->shortcuts().isEmpty()) {
            m_shortcutActions.push_back(action);
        }
    }
    for (QAbstractSpinBox* spin : findChildren<QAbstractSpinBox*>()) {
        spin->installEventFilter(this);
    }

    m_plots->setPlantMode(PlantMode::Nonlinear);
    // The layout's minimum size was last set while the docks were still side by side, before
    // they were tabbed (1273 x 969): let it compute today's before any size is set.
    layout()->activate();
    resize(1560, 960);
    restoreSession();
    fitToScreen();
    if (!m_layoutRestored) {
        placeDocks(); // for the size it has now, which the screen may have cut
    }
    updateTitle();
}

void MainWindow::fitToScreen() {
    // The screen the window lands on: a geometry saved on a second screen goes back to it.
    const QScreen* landing = QGuiApplication::screenAt(geometry().center());
    const QScreen* shown = landing ? landing : screen();
    if (!shown) {
        return;
    }
    const QRect room = shown->availableGeometry();
    QRect frame = geometry();
    if (room.contains(frame)) {
        return; // the default or the restored geometry fits: keep it
    }
    frame.setSize(frame.size().boundedTo(room.size()).expandedTo(minimumSizeHint()));
    // Slide it onto the screen: left and top edges win when it is larger than the room.
    frame.moveLeft(std::max(room.left(), std::min(frame.left(), room.right() - frame.width() + 1)));
    frame.moveTop(std::max(room.top(), std::min(frame.top(), room.bottom() - frame.height() + 1)));
    setGeometry(frame);
}

void MainWindow::setDefaultDialogs() {
    m_ask = [this] {
        return QMessageBox::warning(
            this, tr("Unsaved changes"),
            tr("“%1” has unsaved changes. Save them?").arg(m_document->displayName()),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    };
    m_choose = [this](const FileRequest& request) {
        QFileDialog dialog(this, request.caption, request.folder, request.filter);
        dialog.setAcceptMode(request.save ? QFileDialog::AcceptSave : QFileDialog::AcceptOpen);
        dialog.setFileMode(request.save ? QFileDialog::AnyFile : QFileDialog::ExistingFile);
        // The dialog itself adds the selected filter's extension, so that it asks before
        // overwriting the file that is really written.
        auto suffix = [&dialog](const QString& filter) {
            dialog.setDefaultSuffix(filterExtension(filter));
        };
        suffix(dialog.selectedNameFilter());
        connect(&dialog, &QFileDialog::filterSelected, &dialog, suffix);
        if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) {
            return FileChoice{};
        }
        return FileChoice{dialog.selectedFiles().constFirst(), dialog.selectedNameFilter()};
    };
    m_showError = [this](const QString& message) {
        QMessageBox::warning(this, tr("ArmTune"), message);
    };
    m_askRecover = [this](const RecoveredDesign& r) {
        QMessageBox box(QMessageBox::Question, tr("Recover unsaved changes"),
                        tr("ArmTune did not close normally. The unsaved changes to “%1” were "
                           "kept at %2.")
                            .arg(r.displayName, QLocale::c().toString(r.written.toLocalTime(),
                                                                      "yyyy-MM-dd HH:mm:ss")),
                        QMessageBox::NoButton, this);
        box.setInformativeText(r.filePath.isEmpty()
                                   ? tr("The design was never saved. Restore it?")
                                   : tr("Its file is %1. Restore the changes (the file itself "
                                        "is as it was saved)?")
                                         .arg(QDir::toNativeSeparators(r.filePath)));
        QPushButton* restore = box.addButton(tr("&Restore"), QMessageBox::AcceptRole);
        box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
        box.setDefaultButton(restore);
        box.exec();
        return box.clickedButton() == restore;
    };
}

void MainWindow::enableRecovery(const QString& folder) {
    delete m_recovery;
    m_recovery = new RecoveryStore(m_document, folder, this);
    // Said at every failed write (a couple of seconds after the edits pause), in the error
    // colour: not a dialog, which would interrupt a drag.
    connect(m_recovery, &RecoveryStore::writeFailed, this, [this](const QString& message) {
        showStatus(tr("Crash recovery is not keeping your unsaved changes: %1.").arg(message),
                   true);
    });
    connect(m_recovery, &RecoveryStore::writeRecovered, this,
            [this] { showStatus(tr("Crash recovery keeps your unsaved changes again.")); });
}

int MainWindow::offerRecovery() {
    if (!m_recovery) {
        return 0;
    }
    QStringList problems;
    const std::vector<RecoveredDesign> orphans = m_recovery->findOrphans(&problems);
    if (!problems.isEmpty()) {
        showStatus(problems.join(QLatin1Char(' ')), true);
    }
    for (const RecoveredDesign& r : orphans) {
        if (m_askRecover(r)) {
            m_document->restoreRecovered(r.input, r.filePath, r.displayName);
            // This window's own file holds it before the old one goes; if it cannot be
            // written, the old one stays, the only copy on disk until the design is saved.
            const bool kept = m_recovery->flush();
            m_recovery->release(r, !kept);
            if (kept) {
                showStatus(tr("Restored the unsaved changes to “%1”; save them to keep them.")
                               .arg(r.displayName));
            } else {
                showStatus(tr("Restored the unsaved changes to “%1”; save them to keep them. "
                              "Crash recovery cannot write its copy, so %2 stays.")
                               .arg(r.displayName, QDir::toNativeSeparators(r.recoveryPath)),
                           true);
            }
            return 1;
        }
        m_recovery->release(r);
    }
    return 0;
}

void MainWindow::setFileChooser(
    std::function<QString(const QString& caption, const QString& filter, bool save)> choose) {
    m_choose = [choose = std::move(choose)](const FileRequest& r) {
        return FileChoice{choose(r.caption, r.filter, r.save),
                          r.filter.section(QStringLiteral(";;"), 0, 0)};
    };
}

QString MainWindow::chooseFile(const QString& caption, const QString& filter, bool save) {
    const FileChoice choice = m_choose(FileRequest{caption, filter, save, m_lastFolder});
    if (choice.path.isEmpty() || !save) {
        return choice.path;
    }
    return withFilterExtension(choice.path, choice.filter);
}

void MainWindow::useFolder(const QString& path) {
    m_lastFolder = QFileInfo(path).absolutePath();
    if (m_settings) {
        m_settings->setValue("files/folder", m_lastFolder);
    }
}

void MainWindow::buildDocks() {
    // A tab's title is short, so that the five tabs of the right column fit 400 px (issue
    // 11.12); the View menu says what it is.
    const struct {
        const char* title;
        const char* name;
        QWidget* widget;
        const char* menuText;
    } docks[] = {
        {QT_TR_NOOP("Parameters"), "parametersDock", m_parameters, nullptr},
        {QT_TR_NOOP("Disturbances"), "disturbancesDock", m_disturbances, nullptr},
        {QT_TR_NOOP("Requirements"), "requirementsDock", m_requirements,
         QT_TR_NOOP("Requirements and the tuner")},
        {QT_TR_NOOP("Gains"), "gainsDock", m_gains, QT_TR_NOOP("Gains and metrics")},
        {QT_TR_NOOP("Poles (z-plane)"), "polesDock", m_poles,
         QT_TR_NOOP("Closed-loop poles (z-plane)")},
        {QT_TR_NOOP("Arm"), "armDock", m_arm, nullptr},
        {QT_TR_NOOP("Paper"), "paperDock", m_paper, QT_TR_NOOP("The paper's values")},
        {QT_TR_NOOP("Gain schedule"), "scheduleDock", m_schedule, nullptr},
        {QT_TR_NOOP("Min time"), "minTimeDock", m_minTime,
         QT_TR_NOOP("Minimum time under the torque limit")},
        {QT_TR_NOOP("Loop"), "loopDock", m_loop, nullptr},
        {QT_TR_NOOP("Robustness"), "robustnessDock", m_robustness, nullptr},
        {QT_TR_NOOP("Trade-offs"), "explorerDock", m_explorer, QT_TR_NOOP("Trade-off explorer")}};
    for (const auto& d : docks) {
        auto* dock = new QDockWidget(tr(d.title), this);
        dock->setObjectName(d.name);
        dock->setWidget(d.widget);
        if (d.menuText) {
            dock->toggleViewAction()->setText(tr(d.menuText));
        }
    }
    // The panels that compute only while they are seen. A tab floated out of its group (dragged
    // out, or by a double click on its title) says only visibilityChanged(false), twice, on
    // its way out, though it is then shown on its own: its visibility is read again once it has
    // landed (test_soak floats three of them).
    auto follow = [this](const char* name, auto* panel) {
        QDockWidget* dock = findChild<QDockWidget*>(name);
        using Panel = std::remove_pointer_t<decltype(panel)>;
        connect(dock, &QDockWidget::visibilityChanged, panel, &Panel::setShown);
        connect(dock, &QDockWidget::topLevelChanged, panel, [dock, panel] {
            QTimer::singleShot(0, panel, [dock, panel] { panel->setShown(dock->isVisible()); });
        });
    };
    follow("scheduleDock", m_schedule);
    follow("robustnessDock", m_robustness);
    follow("minTimeDock", m_minTime);
    follow("explorerDock", m_explorer);
    placeDocks();
}

namespace {
/// Below this width the right column is too narrow for the z-plane and the arm side by side.
constexpr int kWideWindow = 1500;
} // namespace

// The docks' arrangement saved by an earlier version (version 0: a 600 px right column that
// left the plots 467 of 1280 px) is not restored: the window starts with today's.
const int MainWindow::kLayoutVersion = 1;

void MainWindow::placeDocks() {
    const QSize size = this->size();
    auto find = [this](const char* name) { return findChild<QDockWidget*>(name); };
    QDockWidget* params = find("parametersDock");
    QDockWidget* gains = find("gainsDock");
    QDockWidget* poles = find("polesDock");
    QDockWidget* arm = find("armDock");
    addDockWidget(Qt::LeftDockWidgetArea, params);
    addDockWidget(Qt::LeftDockWidgetArea, find("disturbancesDock"));
    addDockWidget(Qt::LeftDockWidgetArea, find("requirementsDock"));
    for (const char* name : {"gainsDock", "polesDock", "armDock", "paperDock", "scheduleDock",
                             "minTimeDock", "loopDock", "robustnessDock", "explorerDock"}) {
        addDockWidget(Qt::RightDockWidgetArea, find(name));
    }
    tabifyDockWidget(params, find("disturbancesDock"));
    tabifyDockWidget(find("disturbancesDock"), find("requirementsDock"));
    params->raise();
    splitDockWidget(gains, poles, Qt::Vertical);
    if (width() >= kWideWindow) {
        splitDockWidget(poles, arm, Qt::Horizontal);
    } else {
        tabifyDockWidget(poles, arm);
        poles->raise();
    }
    tabifyDockWidget(gains, find("paperDock"));
    tabifyDockWidget(find("paperDock"), find("scheduleDock"));
    tabifyDockWidget(find("scheduleDock"), find("minTimeDock"));
    tabifyDockWidget(find("minTimeDock"), find("loopDock"));
    // Closed until View > Minimum time opens it: a sixth tab does not fit the right column's
    // 384 px unelided (test_window_fit), and a closed panel computes nothing.
    find("minTimeDock")->hide();
    // Likewise the Requirements (Design > Requirements and tuner, or the View menu): a third
    // tab of the left column does not fit its 240 px.
    find("requirementsDock")->hide();
    tabifyDockWidget(find("loopDock"), find("robustnessDock"));
    // Closed until Design > Explore trade-offs or the View menu opens it, as Min time.
    tabifyDockWidget(find("robustnessDock"), find("explorerDock"));
    find("explorerDock")->hide();
    gains->raise();
    // While the docks were moved one by one they stood side by side, and the layout's minimum
    // (which a hidden window is held to) grew to 1280 x 1718: let it compute today's.
    layout()->activate();
    resize(size);
    sizeDocks();
}

void MainWindow::sizeDocks() {
    auto find = [this](const char* name) { return findChild<QDockWidget*>(name); };
    QDockWidget* params = find("parametersDock");
    QDockWidget* gains = find("gainsDock");
    const int separator = style()->pixelMetric(QStyle::PM_DockWidgetSeparatorExtent, nullptr, this);
    const int left = std::clamp(width() * 3 / 16, 240, 420);
    const int right = std::clamp(width() / 2 - left - 2 * separator - 4, 360, 760);
    resizeDocks({params, gains}, {left, right}, Qt::Horizontal);
    // The gains table (17 rows), the Loop panel's plots and the robustness maps above, the
    // z-plane and the arm below: three quarters above (at 1280 x 720 the maps were 70 px tall
    // with 480 : 400, 81 px with 2 : 1 once the panel fitted 360 px in five rows).
    const int room = height() - menuBar()->sizeHint().height() - statusBar()->sizeHint().height();
    resizeDocks({gains, find("polesDock")}, {room * 3 / 4, room / 4}, Qt::Vertical);
}

void MainWindow::buildToolBar() {
    QToolBar* bar = addToolBar(tr("View"));
    bar->setObjectName("viewToolBar");
    m_toolBar = bar;
    bar->addWidget(new QLabel(tr(" Plant: ")));
    m_plantChoice = new QComboBox;
    m_plantChoice->setObjectName("plantChoice");
    m_plantChoice->addItems(
        {tr("Linearized model"), tr("Nonlinear arm"), tr("Both (linear dashed)")});
    m_plantChoice->setCurrentIndex(1);
    m_plantChoice->setToolTip(tr("The plant the controllers act on in the plots"));
    bar->addWidget(m_plantChoice);
    bar->addSeparator();
    for (Controller c : kControllers) {
        // The paper's four by their names; those beyond it, shown only while on, by their short
        // ones (with all five on the toolbar still fits 1280 px).
        const bool paper = isPaperController(c);
        auto* box = new QCheckBox(paper ? controllerName(c) : controllerShortName(c));
        box->setObjectName(QStringLiteral("show-") + toString(c));
        box->setChecked(m_plots->isControllerVisible(c));
        box->setStyleSheet(QStringLiteral("QCheckBox { color: %1; font-weight: bold; }")
                               .arg(controllerColor(c).name()));
        box->setToolTip(paper ? tr("Show or hide this response")
                              : tr("Show or hide this response: %1").arg(controllerName(c)));
        const auto i = static_cast<std::size_t>(c);
        m_toggleActions[i] = bar->addWidget(box);
        m_toggleActions[i]->setVisible(paper); // off until its switch is on
        m_toggles[i] = box;
        m_loop->setControllerVisible(c, box->isChecked());
        m_gains->setControllerVisible(c, box->isChecked());
        connect(box, &QCheckBox::toggled, this, [this, c](bool on) {
            m_plots->setControllerVisible(c, on);
            m_loop->setControllerVisible(c, on);
            m_gains->setControllerVisible(c, on);
        });
    }
}

/// The one-way path of a design: control -> document -> evaluator -> panels.
void MainWindow::connectPanels() {
    connectPanel(m_parameters, m_document);
    // Before the evaluator: the evaluation of the first edit shows its own status line.
    connect(m_document, &Document::inputChanged, this, [this] { m_notice.clear(); });
    connect(m_document, &Document::inputChanged, m_evaluator, &Evaluator::setInput);
    connect(m_document, &Document::inputChanged, this,
            [this](const DesignInput& in) { m_disturbances->setInput(in); });
    connect(m_parameters, &ParameterPanel::fieldEdited, this,
            [this](const QString&, double, bool dragging) { m_plots->setFastDrawing(dragging); });
    connect(m_parameters, &ParameterPanel::editFinished, this,
            [this] { m_plots->setFastDrawing(false); });
    connect(m_disturbances, &DisturbanceEditor::edited, this,
            [this](const std::vector<Disturbance>& d) {
                DesignInput in = m_document->input();
                in.disturbances = d;
                m_document->replace(in, tr("disturbances"));
            });
    connect(m_document, &Document::inputChanged, this,
            [this](const DesignInput& in) { m_requirements->setInput(in); });
    connect(m_requirements, &RequirementsPanel::edited, this,
            [this](const std::vector<Requirement>& list) {
                DesignInput in = m_document->input();
                in.requirements = list;
                m_document->replace(in, tr("requirements"));
            });
    connect(m_document, &Document::inputChanged, m_explorer, &ExplorerPanel::setInput);
    connect(m_explorer, &ExplorerPanel::adoptRequested, this,
            [this](double r, double q1, double period) {
                DesignInput in = m_document->input();
                in.r = r;
                in.q1 = q1;
                in.period = period;
                clampToLimits(in);
                m_document->replace(in, tr("adopt the explored design"));
            });
    connect(m_requirements, &RequirementsPanel::applyRequested, this,
            [this](const DesignInput& after, const QString& what) {
                m_document->replace(after, what);
            });
    connect(m_document, &Document::titleChanged, this, &MainWindow::updateTitle);
    connect(m_evaluator, &Evaluator::evaluated, this, &MainWindow::showEvaluation);
    connectRobustness(m_robustness, m_evaluator, m_document, m_plots); // after the plots
    connect(
        m_evaluator, &Evaluator::rejected, this, [this](const QString&, const QString& message) {
            showStatus(tr("Not applied: %1. Showing the last valid design.").arg(message), true);
        });
    connect(m_evaluator, &Evaluator::busyChanged, this, [this](bool busy) {
        if (busy) {
            showStatus(tr("Computing %1 samples per response in the background…")
                           .arg(std::llround(m_document->input().simulation.duration /
                                             m_document->input().period)));
        }
    });
    connect(m_plantChoice, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_plots->setPlantMode(static_cast<PlantMode>(i));
        m_gains->setEvaluation(*m_shown, metricsPlant());
    });
    // A new design gets a fitted view (issue 11.4): the old zoom means nothing for it.
    connect(m_document, &Document::designReplaced, m_plots, &ResponsePlots::resetView);
    connect(m_arm, &ArmPanel::timeChanged, this, [this](double t) { m_plots->setCursorTime(t); });
    connect(m_paper, &PaperPanel::loadPaperExample, this,
            [this] { setDesign(presetInput(Preset::Paper)); });
    connect(m_schedule, &GainSchedulePanel::exportRequested, this, [this] {
        exportWith(
            tr("Export the gain schedule"), tr("CSV (*.csv);;JSON (*.json)"),
            [this](const QString& path) { return exportGainSchedule(m_schedule->rows(), path); });
    });
    connectPins();
}

MainWindow::~MainWindow() {
    // The store first, while the document it writes lives (children go in the order they
    // were made, and the document is older); a failed last write has no status line to go to.
    if (m_recovery) {
        m_recovery->disconnect(this);
        delete m_recovery;
        m_recovery = nullptr;
    }
    m_requirements->cancelTune();
    m_explorer->stopWork();
    m_robustness->evaluator()->stopWork();
}

bool MainWindow::openFile(const QString& path) {
    const QString error = m_document->open(path);
    if (!error.isEmpty()) {
        showStatus(tr("Not opened: %1").arg(error), true);
        m_showError(
            tr("The design was not opened; the current one is unchanged.\n\n%1").arg(error));
        return false;
    }
    useFolder(path);
    addRecent(path);
    return true;
}

bool MainWindow::openRecent(const QString& path) {
    if (!QFileInfo(path).isFile()) { // said before any question about unsaved changes
        m_recent.removeAll(path);
        rebuildRecentMenu();
        if (m_settings) {
            m_settings->setValue("files/recent", m_recent);
        }
        const QString gone =
            tr("'%1' is no longer there; it was removed from the recent files.").arg(path);
        showStatus(gone, true);
        m_showError(gone);
        return false;
    }
    return maybeSave() && openFile(path);
}

bool MainWindow::saveFile() {
    if (m_document->filePath().isEmpty()) {
        const QString path = chooseFile(tr("Save the design"), designFilter(), true);
        return !path.isEmpty() && saveFileAs(path);
    }
    return saveFileAs(m_document->filePath());
}

bool MainWindow::saveFileAs(const QString& path) {
    const QString error = m_document->saveAs(path);
    if (!error.isEmpty()) {
        showStatus(tr("Not saved: %1").arg(error), true); // not a stale "Exported"
        m_showError(tr("The design was not saved.\n\n%1").arg(error));
        return false;
    }
    useFolder(path);
    showStatus(tr("Saved %1.").arg(QDir::toNativeSeparators(QFileInfo(path).absoluteFilePath())));
    addRecent(path);
    return true;
}

bool MainWindow::maybeSave() {
    if (!m_document->isModified()) {
        return true;
    }
    switch (m_ask()) {
    case QMessageBox::Save:
        return saveFile();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::ShortcutOverride) {
        return QMainWindow::eventFilter(watched, event);
    }
    auto* spin = qobject_cast<QAbstractSpinBox*>(watched);
    const auto* key = static_cast<QKeyEvent*>(event);
    const QKeySequence pressed(key->keyCombination());
    for (const QAction* action : m_shortcutActions) {
        if (spin && action->isEnabled() && action->shortcuts().contains(pressed)) {
            spin->interpretText(); // commit what was typed, as Enter would
            return true;           // not accepted: the shortcut map runs the window's action
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveSession();
    if (m_recovery) {
        m_recovery->discard(); // a normal quit: nothing to recover
    }
    event->accept();
}

void MainWindow::exportWith(const QString& caption, const QString& filter,
                            const std::function<QString(const QString&)>& write) {
    const QString path = chooseFile(caption, filter, true);
    if (path.isEmpty()) {
        return;
    }
    const QString error = write(path);
    if (!error.isEmpty()) {
        showStatus(tr("Nothing was exported: %1").arg(error), true); // not a stale "Exported"
        m_showError(tr("Nothing was exported.\n\n%1").arg(error));
    } else {
        useFolder(path);
        showStatus(tr("Exported %1.").arg(QDir::toNativeSeparators(path)));
    }
}

void MainWindow::updateTitle() {
    setWindowTitle(tr("%1[*] — ArmTune").arg(m_document->displayName()));
    setWindowModified(m_document->isModified());
}

void MainWindow::addRecent(const QString& path) {
    const QString abs = QFileInfo(path).absoluteFilePath();
    m_recent.removeAll(abs);
    m_recent.prepend(abs);
    while (m_recent.size() > kMaxRecent) {
        m_recent.removeLast();
    }
    rebuildRecentMenu();
    if (m_settings) {
        m_settings->setValue("files/recent", m_recent);
    }
}

void MainWindow::rebuildRecentMenu() {
    m_recentMenu->clear();
    for (const QString& path : m_recent) {
        m_recentMenu
            ->addAction(QFileInfo(path).fileName(), this, [this, path] { openRecent(path); })
            ->setToolTip(path);
    }
    m_recentMenu->setEnabled(!m_recent.isEmpty());
}

void MainWindow::restoreSession() {
    DesignInput start = presetInput(Preset::Paper);
    QString path, problem;
    bool reopened = false;
    m_document->newDesign(); // an empty history, untitled
    if (m_settings) {
        problem = restoreRecent();
        m_lastFolder = m_settings->value("files/folder").toString();
        restoreViewChoices();
        restoreWindowGeometry(m_settings->value("window/geometry").toByteArray());
        m_layoutRestored =
            restoreState(m_settings->value("window/state").toByteArray(), kLayoutVersion);
        m_parameters->setExpandedSections(m_settings->value("panel/expanded").toStringList());
        // A design with a file is reopened from the file, by its absolute path: what the
        // user kept is what is on disk, and Save writes there again.
        const QString file = m_settings->value("design/file").toString();
        if (!file.isEmpty()) {
            const QString error = m_document->open(file);
            reopened = error.isEmpty();
            if (!reopened) {
                problem = joinProblems(
                    problem, tr("The last design could not be reopened (%1).").arg(error));
            }
        }
        const QString last = reopened ? QString() : m_settings->value("design/last").toString();
        if (!last.isEmpty()) {
            try {
                start = designFromJson(last.toStdString());
                path = m_settings->value("design/name").toString();
            } catch (const std::exception& e) {
                problem = joinProblems(problem,
                                       tr("The last design in the settings could not be read (%1); "
                                          "starting from the paper's example.")
                                           .arg(QString::fromUtf8(e.what())));
            }
        }
    }
    if (!reopened && (start != presetInput(Preset::Paper) || !path.isEmpty())) {
        m_document->openText(QByteArray::fromStdString(designToJson(start)),
                             path.isEmpty() ? tr("Untitled") : path);
    }
    if (!problem.isEmpty()) {
        qWarning().noquote() << "armtune:" << problem;
        // Kept in the status line until the first edit, not replaced by the first evaluation.
        m_notice = problem;
        showStatus(problem, true);
    }
}

QString MainWindow::restoreRecent() {
    // Only names of files: a corrupt entry (not a string, empty) is dropped, not listed blank.
    const QVariant saved = m_settings->value("files/recent");
    const QStringList entries = saved.toStringList();
    m_recent.clear();
    int dropped = 0;
    for (const QString& path : entries) {
        const QString clean = path.trimmed();
        if (clean.isEmpty() || clean.contains(QChar::Null) || m_recent.contains(clean) ||
            m_recent.size() == kMaxRecent) {
            ++dropped;
        } else {
            m_recent << clean;
        }
    }
    rebuildRecentMenu();
    // A file of garbage parses without an error, into none of the window's keys.
    bool known = false;
    for (const char* group : {"design", "files", "panel", "view", "window"}) {
        known = known || m_settings->childGroups().contains(QLatin1String(group));
    }
    const QFileInfo file(m_settings->fileName());
    const bool unreadable =
        m_settings->status() != QSettings::NoError ||
        (file.isFile() && file.size() > 0 && !known) ||
        (saved.isValid() && entries.isEmpty() && saved.typeId() != QMetaType::QStringList &&
         !saved.toString().isEmpty());
    if (unreadable) {
        return tr("The settings file %1 could not be read; the recent files are lost.")
            .arg(QDir::toNativeSeparators(m_settings->fileName()));
    }
    if (dropped > 0) {
        return tr("%n entry(ies) of the recent files could not be read and were dropped.", nullptr,
                  dropped);
    }
    return {};
}

void MainWindow::restoreWindowGeometry(const QByteArray& saved) {
    if (saved.isEmpty() || !restoreGeometry(saved)) {
        return;
    }
    // Absurd values (hand-edited or corrupt settings: 32767 x 23001 px at x = -5000) would
    // allocate gigabytes for a window that never shows: the default size is kept instead.
    const QRect frame = geometry();
    const QScreen* landing = QGuiApplication::screenAt(frame.center());
    const QScreen* shown = landing ? landing : screen();
    const QRect room = shown ? shown->availableGeometry() : QRect();
    const double area = double(frame.width()) * frame.height();
    const double roomArea = double(room.width()) * room.height();
    if (frame.width() <= 0 || frame.height() <= 0 || (room.isValid() && area > 4.0 * roomArea)) {
        setGeometry(QRect(room.isValid() ? room.topLeft() : QPoint(0, 0), QSize(1560, 960)));
    }
}

void MainWindow::restoreViewChoices() {
    bool ok = false;
    const int plant = m_settings->value("view/plant").toInt(&ok);
    if (ok && plant >= 0 && plant < m_plantChoice->count()) {
        m_plantChoice->setCurrentIndex(plant);
    }
    if (m_settings->contains("view/hiddenCurves")) {
        const QStringList hidden = m_settings->value("view/hiddenCurves").toStringList();
        for (Controller c : kControllers) {
            controllerToggle(c)->setChecked(!hidden.contains(QString::fromLatin1(toString(c))));
        }
    }
}

void MainWindow::saveSession() {
    if (!m_settings) {
        return;
    }
    m_settings->setValue("window/geometry", saveGeometry());
    m_settings->setValue("window/state", saveState(kLayoutVersion));
    m_settings->setValue("panel/expanded", m_parameters->expandedSections());
    // After Save / Discard / Cancel was answered, unsaved changes still there were discarded:
    // keep what the user kept, the file's content (reopened from it) or, untitled, nothing.
    const bool discarded = m_document->isModified();
    const QString file = m_document->filePath();
    m_settings->setValue("design/file",
                         file.isEmpty() ? QString() : QFileInfo(file).absoluteFilePath());
    if (file.isEmpty() && !discarded) { // an untitled design as it is (an example, say)
        m_settings->setValue("design/last",
                             QString::fromStdString(designToJson(m_document->input())));
        m_settings->setValue("design/name", m_document->displayName());
    } else {
        m_settings->remove("design/last");
        m_settings->remove("design/name");
    }
    m_settings->setValue("files/recent", m_recent);
    m_settings->setValue("view/plant", m_plantChoice->currentIndex());
    QStringList hidden;
    for (Controller c : kControllers) {
        if (!controllerToggle(c)->isChecked()) {
            hidden << QString::fromLatin1(toString(c));
        }
    }
    m_settings->setValue("view/hiddenCurves", hidden);
    m_settings->sync();
}

void MainWindow::showToggles(const Design& design) {
    bool beyond = false;
    for (Controller c : kControllers) {
        const bool on = !controllerOff(design, c);
        m_toggleActions[static_cast<std::size_t>(c)]->setVisible(on);
        beyond = beyond || (on && !isPaperController(c));
    }
    // With any of those beyond the paper shown, the paper's by their short names too: with all
    // of them on, the toolbar's actions still fit 1280 px.
    for (Controller c : kPaperControllers) {
        controllerToggle(c)->setText(beyond ? controllerShortName(c) : controllerName(c));
    }
}

Plant MainWindow::metricsPlant() const {
    return m_plantChoice->currentIndex() == 0 ? Plant::Linear : Plant::Nonlinear;
}

void MainWindow::showEvaluation(std::shared_ptr<const Evaluation> shown) {
    m_shown = std::move(shown);
    returnFreedMemory();
    const Evaluation& e = *m_shown;
    if (!m_notice.isEmpty()) {
        showStatus(m_notice, true);
    } else {
        showStatus(tr("θ0 = %1 rad, C1 = %2 1/s², T = %3 s: %4 samples per response.")
                       .arg(QLocale::c().toString(e.design.operatingPoint, 'g', 6),
                            QLocale::c().toString(e.design.model.C1, 'g', 6),
                            QLocale::c().toString(e.input.period, 'g', 6))
                       .arg(responseSamples(e.input) + 1)); // a diverged response stops early
    }
    showToggles(e.design);
    m_plots->setEvaluation(m_shown);
    m_gains->setEvaluation(e, metricsPlant());
    m_loop->setEvaluation(e);
    m_poles->setEvaluation(e);
    m_arm->setEvaluation(m_shown);
    m_paper->setEvaluation(e);
    m_schedule->invalidate(e.input, e.design.operatingPoint);
    m_minTime->invalidate(e.input);
}

void MainWindow::returnFreedMemory() {
#ifdef __GLIBC__
    // glibc keeps the pages of what the workers' results freed in its arenas, scattered among
    // live blocks, so that a long session's resident memory creeps up though what is in use
    // does not (test_soak: +3.8 MB of arena over 10^4 edits with a flat 29 MB in use).
    // malloc_trim gives the free pages back: under 0.01 ms after a thousand edits
    // (bench_recompute reliability), but a walk of every arena, so at most once a second.
    if (!m_trimClock.isValid() || m_trimClock.elapsed() >= kTrimIntervalMs) {
        malloc_trim(0);
        m_trimClock.start();
    }
#endif
}

QString MainWindow::statusText() const { return m_status->message(); }

void MainWindow::showStatus(const QString& text, bool error) {
    m_status->setStyleSheet(error ? colors::textStyle(colors::error()) : QString());
    m_status->setMessage(text);
}

void StatusLine::setMessage(const QString& text) {
    m_message = text;
    setToolTip(text);
    elide();
}

QSize StatusLine::minimumSizeHint() const {
    // One line's height whether or not there is a message: the status bar never changes.
    const QMargins m = contentsMargins();
    return {0, fontMetrics().height() + m.top() + m.bottom() + 2 * margin()};
}

QSize StatusLine::sizeHint() const { return minimumSizeHint(); }

void StatusLine::resizeEvent(QResizeEvent* event) {
    QLabel::resizeEvent(event);
    elide();
}

void StatusLine::elide() {
    QString line = m_message;
    line.replace(QLatin1Char('\n'), QLatin1Char(' '));
    setText(fontMetrics().elidedText(line.simplified(), Qt::ElideRight, contentsRect().width()));
}

} // namespace armtune::ui
