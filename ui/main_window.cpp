#include "main_window.h"

#include "arm_view.h"
#include "colors.h"
#include "gains_panel.h"
#include "paper_panel.h"
#include "parameter_panel.h"
#include "pole_plot.h"
#include "presenter.h"
#include "response_plots.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>

namespace armtune::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("mainWindow");
    setWindowTitle(tr("ArmTune — optimal position control of a one-link arm"));
    m_presenter = new Presenter(this);
    m_parameters = new ParameterPanel;
    m_plots = new ResponsePlots;
    m_gains = new GainsPanel;
    m_poles = new PolePlot;
    m_arm = new ArmPanel;
    m_paper = new PaperPanel;
    setCentralWidget(m_plots);

    auto dock = [this](const QString& title, const char* name, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    dock(tr("Parameters"), "parametersDock", m_parameters, Qt::LeftDockWidgetArea);
    QDockWidget* gains = dock(tr("Gains and metrics"), "gainsDock", m_gains, Qt::RightDockWidgetArea);
    QDockWidget* poles = dock(tr("Closed-loop poles (z-plane)"), "polesDock", m_poles, Qt::RightDockWidgetArea);
    QDockWidget* arm = dock(tr("Arm"), "armDock", m_arm, Qt::RightDockWidgetArea);
    QDockWidget* paper = dock(tr("The paper's values"), "paperDock", m_paper, Qt::RightDockWidgetArea);
    splitDockWidget(gains, poles, Qt::Vertical);
    splitDockWidget(poles, arm, Qt::Horizontal);
    tabifyDockWidget(gains, paper);
    gains->raise();
    resizeDocks({gains}, {600}, Qt::Horizontal);

    // Toolbar: plant, which responses, preset.
    QToolBar* bar = addToolBar(tr("View"));
    bar->setObjectName("viewToolBar");
    bar->addWidget(new QLabel(tr(" Plant: ")));
    m_plantChoice = new QComboBox;
    m_plantChoice->setObjectName("plantChoice");
    m_plantChoice->addItems({tr("Linearized model"), tr("Nonlinear arm"), tr("Both (linear dashed)")});
    m_plantChoice->setCurrentIndex(1);
    m_plantChoice->setToolTip(tr("The plant the controllers act on in the plots"));
    bar->addWidget(m_plantChoice);
    bar->addSeparator();
    for (Controller c : kControllers) {
        auto* box = new QCheckBox(controllerName(c));
        box->setObjectName(QStringLiteral("show-") + toString(c));
        box->setChecked(m_plots->isControllerVisible(c));
        box->setStyleSheet(QStringLiteral("QCheckBox { color: %1; font-weight: bold; }")
                               .arg(controllerColor(c).name()));
        box->setToolTip(tr("Show or hide this response"));
        bar->addWidget(box);
        m_toggles[static_cast<int>(c)] = box;
        connect(box, &QCheckBox::toggled, this, [this, c](bool on) { m_plots->setControllerVisible(c, on); });
    }
    auto* paperAction = new QAction(tr("Paper example"), this);
    paperAction->setObjectName("paperExampleAction");
    paperAction->setToolTip(tr("Load the paper's worked example"));
    connect(paperAction, &QAction::triggered, this, [this] { setDesign(presetInput(Preset::Paper)); });
    auto* zeroAction = new QAction(tr("θ0 = 0 reading"), this);
    zeroAction->setToolTip(tr("The same data linearized at θ0 = 0"));
    connect(zeroAction, &QAction::triggered, this,
            [this] { setDesign(presetInput(Preset::PaperTheta0Zero)); });
    bar->addSeparator();
    bar->addAction(paperAction);
    bar->addAction(zeroAction);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::closeAllWindows);
    QMenu* design = menuBar()->addMenu(tr("&Design"));
    design->addAction(paperAction);
    design->addAction(zeroAction);

    m_status = new QLabel;
    m_status->setObjectName("statusMessage");
    m_status->setWordWrap(true);
    statusBar()->addWidget(m_status, 1);

    connect(m_parameters, &ParameterPanel::edited, this,
            [this](const DesignInput& in, bool) { m_presenter->setInput(in); });
    connect(m_presenter, &Presenter::evaluated, this, &MainWindow::showEvaluation);
    connect(m_presenter, &Presenter::rejected, this, [this](const QString&, const QString& message) {
        m_status->setStyleSheet(QStringLiteral("color: #b00020;"));
        m_status->setText(tr("Not applied: %1. Showing the last valid design.").arg(message));
    });
    connect(m_plantChoice, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_plots->setPlantMode(static_cast<PlantMode>(i));
        m_gains->setEvaluation(m_presenter->evaluation(), metricsPlant());
    });
    connect(m_arm, &ArmPanel::timeChanged, this, [this](double t) { m_plots->setCursorTime(t); });
    connect(m_paper, &PaperPanel::loadPaperExample, this,
            [this] { setDesign(presetInput(Preset::Paper)); });

    m_plots->setPlantMode(PlantMode::Nonlinear);
    setDesign(m_presenter->input());
    resize(1560, 960);
}

void MainWindow::setDesign(const DesignInput& input) {
    m_parameters->setInput(input);
    m_presenter->setInput(input);
}

Plant MainWindow::metricsPlant() const {
    return m_plantChoice->currentIndex() == 0 ? Plant::Linear : Plant::Nonlinear;
}

void MainWindow::showEvaluation(const Evaluation& e) {
    m_status->setStyleSheet(QString());
    m_status->setText(tr("θ0 = %1 rad, C1 = %2 1/s², T = %3 s: %4 samples per response.")
                          .arg(QLocale::c().toString(e.design.operatingPoint, 'g', 6),
                               QLocale::c().toString(e.design.model.C1, 'g', 6),
                               QLocale::c().toString(e.input.period, 'g', 6))
                          .arg(e.response(Controller::None, Plant::Linear).result.value->time.size()));
    m_plots->setEvaluation(e);
    m_gains->setEvaluation(e, metricsPlant());
    m_poles->setEvaluation(e);
    m_arm->setEvaluation(e);
    m_paper->setEvaluation(e);
}

QString MainWindow::statusText() const { return m_status->text(); }

} // namespace armtune::ui
