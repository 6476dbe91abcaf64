// The menus of the design window: one function per menu.

#include "main_window.h"

#include "arm_view.h"
#include "colors.h"
#include "design_file.h"
#include "disturbance_editor.h"
#include "document.h"
#include "evaluator.h"
#include "exporter.h"
#include "gain_schedule.h"
#include "gains_panel.h"
#include "paper_panel.h"
#include "parameter_panel.h"
#include "pins.h"
#include "pole_plot.h"
#include "response_plots.h"
#include "version.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>

namespace armtune::ui {

namespace {

/// Asks for the size of an exported picture; false when cancelled. `custom` says whether the
/// user changed the width or height: if not, the export takes the default of the format the
/// file name chooses (1200 x 900 px for PNG, 504 x 378 pt for PDF and SVG), which is not known
/// before the file dialog.
bool askImageSize(QWidget* parent, ImageSize& size, bool& custom) {
    QDialog dialog(parent);
    dialog.setWindowTitle(QObject::tr("Picture size"));
    const ImageSize png = defaultImageSize(ImageFormat::Png);
    const ImageSize pdf = defaultImageSize(ImageFormat::Pdf);
    auto* note = new QLabel(QObject::tr("Defaults: %1 × %2 px for PNG, %3 × %4 pt for PDF and SVG "
                                        "(a two-column figure), chosen by the file's type.")
                                .arg(png.width)
                                .arg(png.height)
                                .arg(pdf.width)
                                .arg(pdf.height));
    note->setWordWrap(true);
    auto* width = new QSpinBox;
    width->setObjectName("imageWidth");
    width->setRange(100, 10000);
    width->setValue(size.width);
    auto* height = new QSpinBox;
    height->setObjectName("imageHeight");
    height->setRange(100, 10000);
    height->setValue(size.height);
    auto* scale = new QDoubleSpinBox;
    scale->setRange(0.25, 8.0);
    scale->setValue(size.scale);
    scale->setToolTip(QObject::tr("PNG only: 2 gives twice the pixels at the same layout"));
    auto* form = new QFormLayout(&dialog);
    form->addRow(note);
    form->addRow(QObject::tr("Width (px, pt for PDF/SVG)"), width);
    form->addRow(QObject::tr("Height"), height);
    form->addRow(QObject::tr("Scale (PNG)"), scale);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted) {
        return false;
    }
    custom = width->value() != size.width || height->value() != size.height;
    size = {width->value(), height->value(), scale->value()};
    return true;
}

/// The size to export `path` at: the one asked for, or the default of its format.
ImageSize sizeFor(const QString& path, ImageSize size, bool custom) {
    if (!custom) {
        try {
            const ImageSize d = defaultImageSize(imageFormatFor(path));
            size.width = d.width;
            size.height = d.height;
        } catch (const std::invalid_argument&) {
            // not an image name: the export refuses it and says why
        }
    }
    return size;
}

const struct {
    const char* file;
    const char* title;
} kExamples[] = {{"paper.json", "The paper's example (θ0 = θr = 0.5 rad)"},
                 {"paper-theta0-zero.json", "The paper's data linearized at θ0 = 0"},
                 {"above-horizontal.json", "An arm above horizontal (θr = 2.2 rad)"},
                 {"near-singular-sampling.json", "Near singular sampling (T = 0.47 s)"}};

} // namespace

void MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newAction = file->addAction(tr("&New"), QKeySequence::New, this, [this] {
        if (maybeSave()) {
            m_document->newDesign();
        }
    });
    newAction->setToolTip(tr("A new design: the paper's example, untitled"));
    file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
        if (!maybeSave()) {
            return;
        }
        const QString path = chooseFile(tr("Open a design"), designFilter(true), false);
        if (!path.isEmpty()) {
            openFile(path);
        }
    });
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    QMenu* examples = file->addMenu(tr("E&xamples"));
    for (const auto& ex : kExamples) {
        const QString resource = QStringLiteral(":/examples/") + QString::fromLatin1(ex.file);
        const QString title = QString::fromUtf8(ex.title);
        examples->addAction(title, this, [this, resource, title] {
            if (!maybeSave()) {
                return;
            }
            QFile f(resource);
            const QString error = f.open(QIODevice::ReadOnly)
                                      ? m_document->openText(f.readAll(), title)
                                      : tr("cannot read the example %1").arg(resource);
            if (!error.isEmpty()) {
                m_showError(error);
            }
        });
    }
    file->addSeparator();
    file->addAction(tr("&Save"), QKeySequence::Save, this, [this] { saveFile(); });
    // QKeySequence::SaveAs is empty on some platforms (this one): bind it explicitly.
    QAction* saveAs =
        file->addAction(tr("Save &As…"), QKeySequence(tr("Ctrl+Shift+S")), this, [this] {
            const QString path = chooseFile(tr("Save the design"), designFilter(), true);
            if (!path.isEmpty()) {
                saveFileAs(path);
            }
        });
    saveAs->setObjectName("saveAs");
    file->addSeparator();
    buildExportMenu(file->addMenu(tr("&Export")));
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::buildExportMenu(QMenu* exportMenu) {
    m_askSize = [this](ImageSize& size, bool& custom) { return askImageSize(this, size, custom); };
    exportMenu->addAction(tr("&Gain table…"), QKeySequence(tr("Ctrl+E")), this, [this] {
        exportWith(tr("Export the gain table"), gainTableFilter(),
                   [this](const QString& p) { return exportGainTable(*m_shown, p); });
    });
    exportMenu
        ->addAction(tr("&Plot…"), QKeySequence(tr("Ctrl+Shift+E")), this,
                    [this] {
                        ImageSize asked;
                        bool custom = false;
                        if (!m_askSize(asked, custom)) {
                            return;
                        }
                        exportWith(tr("Export the plot"), imageFilter(),
                                   [this, asked, custom](const QString& p) {
                                       const ImageSize size = sizeFor(p, asked, custom);
                                       m_plots->resample(size.columns());
                                       const auto result =
                                           exportImage(m_plots->plot(), m_shown->input, p, size);
                                       m_plots->resample(0);
                                       return result;
                                   });
                    })
        ->setObjectName("exportPlot");
    QAction* figure = exportMenu->addAction(tr("The paper's &figure (Fig. 3/4)…"), this, [this] {
        ImageSize asked;
        bool custom = false;
        if (!m_askSize(asked, custom)) {
            return;
        }
        exportWith(tr("Export the paper's figure"), imageFilter(),
                   [this, asked, custom](const QString& p) {
                       std::vector<PinnedFigure> pins;
                       for (const Pin& pin : m_pins->pins()) {
                           pins.push_back({pin.name, pin.slot,
                                           std::make_shared<const Evaluation>(
                                               Evaluator::disturbedOf(*pin.evaluation)),
                                           std::make_shared<const Evaluation>(
                                               Evaluator::undisturbedOf(*pin.evaluation))});
                       }
                       return exportPaperFigure(m_evaluator->disturbed(),
                                                m_evaluator->undisturbed(), m_plots->plantMode(), p,
                                                sizeFor(p, asked, custom), pins);
                   });
    });
    figure->setObjectName("exportPaperFigure");
    QAction* script =
        exportMenu->addAction(tr("Check &script (Octave, MATLAB, Python)…"), this, [this] {
            exportWith(tr("Export a script that checks the design"), checkScriptFilter(),
                       [this](const QString& p) { return exportCheckScript(*m_shown, p); });
        });
    script->setObjectName("exportCheckScript");
    script->setToolTip(tr("A script that designs both laws again from the parameters alone and "
                          "compares them with ArmTune's numbers (armtune-cli design --format "
                          "octave|python)"));
    exportMenu->addAction(tr("&Time series (CSV)…"), this, [this] {
        exportWith(tr("Export the time series"), tr("CSV (*.csv)"),
                   [this](const QString& p) { return exportTimeSeries(*m_shown, p); });
    });
    m_askCode = [this](CodeExportChoice& choice) { return askCodeExport(this, *m_shown, choice); };
    QAction* code = exportMenu->addAction(tr("&Controller code…"), this, [this] {
        CodeExportChoice choice = m_codeChoice;
        if (choice.folder.isEmpty()) {
            choice.folder = QDir(m_lastFolder.isEmpty() ? QDir::homePath() : m_lastFolder)
                                .filePath(QStringLiteral("armtune_controller"));
        }
        if (!m_askCode(choice)) {
            return;
        }
        m_codeChoice = choice;
        const QString error = exportControllerCode(*m_shown, choice);
        if (!error.isEmpty()) {
            showStatus(tr("Nothing was exported: %1").arg(error), true);
            m_showError(tr("Nothing was exported.\n\n%1").arg(error));
            return;
        }
        showStatus(tr("Exported %1 as C (%2) to %3: armtune_controller.h, armtune_controller.c, "
                      "test_vectors.csv.")
                       .arg(QString::fromUtf8(controllerWords(choice.controller)),
                            QString::fromUtf8(enumName(choice.precision)),
                            QDir::toNativeSeparators(choice.folder)));
    });
    code->setObjectName("exportControllerCode");
    code->setToolTip(tr("One controller's law as portable C99 for the controller board, with "
                        "test vectors (armtune-cli codegen)"));
    exportMenu->addAction(tr("Gain &schedule…"), this, [this] {
        exportWith(tr("Export the gain schedule"), tr("CSV (*.csv);;JSON (*.json)"),
                   [this](const QString& p) {
                       return exportGainSchedule(
                           m_evaluator->gainSchedule(181, m_schedule->setpointFollows()), p);
                   });
    });
}

void MainWindow::buildEditMenu() {
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts(QKeySequence::Redo); // Ctrl+Y and Ctrl+Shift+Z here
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction* copy =
        edit->addAction(tr("&Copy the gain table"), QKeySequence(tr("Ctrl+Shift+C")), this, [this] {
            QApplication::clipboard()->setText(m_gains->tableText());
            showStatus(tr("The gain table is on the clipboard (tab-separated)."));
        });
    copy->setObjectName("copyGainTable");
    copy->setToolTip(tr("The gain table as shown, tab-separated, to paste into a spreadsheet "
                        "(only the selected cells when some are selected)"));
    edit->addSeparator();
    QAction* reset = edit->addAction(tr("Reset to the &paper example"), this,
                                     [this] { setDesign(presetInput(Preset::Paper)); });
    reset->setObjectName("resetToPaper");
}

void MainWindow::buildDesignMenu() {
    QMenu* design = menuBar()->addMenu(tr("&Design"));
    QAction* paperAction = design->addAction(tr("Paper example"), this,
                                             [this] { setDesign(presetInput(Preset::Paper)); });
    paperAction->setToolTip(tr("Load the paper's worked example"));
    paperAction->setObjectName("paperExample");
    QAction* zeroAction = design->addAction(
        tr("θ0 = 0 reading"), this, [this] { setDesign(presetInput(Preset::PaperTheta0Zero)); });
    zeroAction->setToolTip(tr("The same data linearized at θ0 = 0"));
    design->addSeparator();
    QAction* require = design->addAction(tr("Requirements and tuner…"), this, [this] {
        QDockWidget* d = findChild<QDockWidget*>("requirementsDock");
        d->show();
        d->raise();
    });
    require->setObjectName("showRequirements");
    QAction* explore = design->addAction(tr("Explore trade-offs…"), this, [this] {
        QDockWidget* d = findChild<QDockWidget*>("explorerDock");
        d->show();
        d->raise();
    });
    explore->setObjectName("showExplorer");
    explore->setToolTip(tr("The LQR over a grid of R and q1: settling time against peak torque, "
                           "the Pareto front; a click adopts a design"));
    require->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    require->setToolTip(tr("What the design must do (settling, torque, margins, robust ones), "
                           "and a tuner that meets it"));
    QAction* pin = design->addAction(tr("&Pin the design"), QKeySequence(tr("Ctrl+P")), this,
                                     [this] { pinDesign(); });
    pin->setObjectName("pinDesign");
    pin->setToolTip(tr("Keep this design on the plots (lighter), in the gain table and on the Bode "
                       "plot while you edit, to compare; up to %1")
                        .arg(Pins::kMaxPins));
    pin->setIconText(tr("Pin")); // short in the toolbar
    m_toolBar->addSeparator();
    m_toolBar->addAction(paperAction);
    m_toolBar->addAction(zeroAction);
    m_toolBar->addAction(pin);
}

void MainWindow::buildViewMenu() {
    QMenu* view = menuBar()->addMenu(tr("&View"));
    // In the order they are on the screen (issue 19.24): the left column, then the right
    // column's tabs from left to right, then the z-plane and the arm below them.
    const char* const order[] = {"parametersDock", "disturbancesDock", "requirementsDock",
                                 nullptr,          "gainsDock",        "paperDock",
                                 "scheduleDock",   "minTimeDock",      "loopDock",
                                 "robustnessDock", "explorerDock",     nullptr,
                                 "polesDock",      "armDock"};
    for (const char* name : order) {
        if (!name) {
            view->addSeparator();
        } else if (auto* d = findChild<QDockWidget*>(name)) {
            QAction* toggle = d->toggleViewAction();
            view->addAction(toggle);
            // Shown from the menu, a dock tabbed with others comes to the front: otherwise
            // the only sign of it would be a new tab behind the current one.
            connect(toggle, &QAction::triggered, d, [d](bool on) {
                if (on) {
                    d->raise();
                }
            });
        }
    }
}

void MainWindow::buildHelpMenu() {
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this, [this] {
        showInformation(tr("Keyboard shortcuts"), shortcutsText());
    });
    keys->setObjectName("shortcuts");
    QAction* reset = help->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);
    reset->setObjectName("resetLayout");
    reset->setToolTip(tr("Every panel back where it was at the first start"));
    help->addSeparator();
    QAction* about = help->addAction(tr("&About ArmTune"), this,
                                     [this] { showInformation(tr("About ArmTune"), aboutText()); });
    about->setObjectName("about");
}

void MainWindow::showInformation(const QString& title, const QString& text) {
    auto* box = new QMessageBox(QMessageBox::Information, title, text, QMessageBox::Close, this);
    box->setObjectName("information");
    box->setTextFormat(Qt::RichText);
    box->setTextInteractionFlags(Qt::TextBrowserInteraction);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open(); // not exec(): the window goes on drawing, and a test can read and close it
}

QString MainWindow::aboutText() const {
    return tr("<h3>ArmTune %1</h3>"
              "<p>Optimal position control of a one-link robot arm: the time-optimal (deadbeat) "
              "law and the LQR, designed on the linearized, exactly sampled arm and tried on the "
              "nonlinear one.</p>"
              "<p>It implements K. M. Soliman and A. A. Zaher, <i>Optimal Position Control for "
              "Linearized Robot Arm</i>, Mansoura University; where the paper's printed formulas "
              "and numbers are wrong, ArmTune follows the corrected ones and says so (Design &gt; "
              "Paper example, the paper's values panel, docs/method.md).</p>"
              "<p>Licence: GNU General Public License, version 3 or later (the file LICENSE), as "
              "QCustomPlot's GPL requires of a program built with it. Built with Qt %2, "
              "QCustomPlot, Eigen and nlohmann/json.</p>")
        .arg(QStringLiteral(ARMTUNE_VERSION), QString::fromLatin1(qVersion()));
}

QString MainWindow::shortcutsText() const {
    // From the actions themselves, so the list cannot drift from what the keys do.
    QString rows;
    for (const QAction* action : m_shortcutActions) {
        QStringList keys;
        for (const QKeySequence& key : action->shortcuts()) {
            keys << key.toString(QKeySequence::NativeText).toHtmlEscaped();
        }
        QString name = action->text();
        name.remove(QLatin1Char('&'));
        rows += QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;%2</td></tr>")
                    .arg(name.toHtmlEscaped(), keys.join(QStringLiteral(", ")));
    }
    return tr("<table>%1</table><p>In a plot: drag to pan, wheel to zoom, double-click (or Reset "
              "view) to fit it again. In a number box: Enter applies the value, the arrow keys "
              "step it.</p>")
        .arg(rows);
}

void MainWindow::resetLayout() {
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
        d->setFloating(false);
        d->show();
    }
    placeDocks();
}

void MainWindow::setDesign(const DesignInput& input) { m_document->replace(input, tr("design")); }

} // namespace armtune::ui
