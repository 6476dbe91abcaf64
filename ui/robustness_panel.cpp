#include "robustness_panel.h"

#include "colors.h"
#include "document.h"
#include "evaluator.h"
#include "fields.h"
#include "response_plots.h"
#include "robustness_map.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

namespace armtune::ui {

namespace {

/// The summary's rows: a name and how to read it from a summary.
struct SummaryLine {
    const char* name;
    std::function<QString(const MonteCarloSummary&)> text;
};

QString optional(const std::optional<double>& x, const char* unit, int digits = 4) {
    return x ? QStringLiteral("%1%2").arg(*x, 0, 'g', digits).arg(QString::fromUtf8(unit))
             : QStringLiteral("–");
}

const std::vector<SummaryLine>& summaryLines() {
    static const std::vector<SummaryLine> lines{
        {"stable",
         [](const MonteCarloSummary& s) {
             return QStringLiteral("%1 % of %2")
                 .arg(100.0 * s.fractionStable, 0, 'g', 4)
                 .arg(s.arms);
         }},
        {"settling time, median",
         [](const MonteCarloSummary& s) { return optional(s.medianSettlingTime, " s"); }},
        {"settling time, 95 %",
         [](const MonteCarloSummary& s) { return optional(s.p95SettlingTime, " s"); }},
        {"peak |u|, median",
         [](const MonteCarloSummary& s) { return optional(s.medianPeakTorque, " N m"); }},
        {"peak |u|, 95 %",
         [](const MonteCarloSummary& s) { return optional(s.p95PeakTorque, " N m"); }},
        {"worst gain margin",
         [](const MonteCarloSummary& s) { return optional(s.worstGainMargin, ""); }},
        {"worst phase margin",
         [](const MonteCarloSummary& s) { return optional(s.worstPhaseMargin, "°", 3); }},
        {"worst delay margin",
         [](const MonteCarloSummary& s) {
             return s.worstDelayMargin
                        ? QStringLiteral("%1 ms").arg(1e3 * *s.worstDelayMargin, 0, 'g', 3)
                        : QStringLiteral("–");
         }},
    };
    return lines;
}

QDoubleSpinBox* ratioBox(double value, double max, const QString& tip) {
    auto* box = new QDoubleSpinBox;
    box->setRange(0.0, max);
    box->setDecimals(2);
    box->setSingleStep(0.05);
    box->setValue(value);
    box->setToolTip(tip);
    box->setKeyboardTracking(false);
    return box;
}

} // namespace

DesignInput withRealArmAt(const DesignInput& input, double massRatio, double second,
                          SecondAxis axis) {
    DesignInput after = input;
    after.realArm.sameMass = false;
    after.realArm.mass = massRatio * input.arm.mass;
    if (axis == SecondAxis::Delay) {
        after.sensor.delay = second;
    } else {
        after.realArm.sameLength = false;
        after.realArm.length = second * input.arm.length;
    }
    clampToLimits(after);
    return after;
}

RobustnessPanel::RobustnessPanel(QWidget* parent) : QWidget(parent) {
    m_evaluator = new RobustnessEvaluator(this);
    m_map = new RobustnessMap;
    m_status = new QLabel;
    m_status->setObjectName("robustnessStatus");
    m_status->setWordWrap(true);
    m_summary = new QTableWidget(static_cast<int>(summaryLines().size()), 2);
    m_summary->setObjectName("monteCarloSummary");
    m_summary->setHorizontalHeaderLabels({tr("Deadbeat"), tr("LQR")});
    QStringList names;
    for (const SummaryLine& l : summaryLines()) {
        names << tr(l.name);
    }
    m_summary->setVerticalHeaderLabels(names);
    m_summary->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_summary->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_summary->verticalHeader()->setDefaultSectionSize(m_summary->fontMetrics().height() + 4);
    m_summary->setVisible(false);
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(m_map);
    splitter->addWidget(m_summary);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    layout->addWidget(buildRanges());
    layout->addWidget(buildMonteCarlo());
    layout->addWidget(m_status);
    layout->addWidget(splitter, 1);
    connect(m_map, &RobustnessMap::cellClicked, this, [this](double mass, double second) {
        emit realArmPicked(mass, second, request().axis);
    });
    connect(m_evaluator, &RobustnessEvaluator::computed, this, &RobustnessPanel::showResult);
    connect(m_evaluator, &RobustnessEvaluator::busyChanged, this, [this](bool busy) {
        if (busy) {
            setStatus(tr("computing…"));
        }
    });
    setStatus(tr("Computed while this tab is shown."));
}

QWidget* RobustnessPanel::buildRanges() {
    auto* box = new QWidget;
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(2);
    m_axis = new QComboBox;
    m_axis->setObjectName("robustnessAxis");
    m_axis->addItems({tr("vertical axis: length ratio"), tr("vertical axis: delay")});
    m_axis->setToolTip(tr("The map's vertical axis: the real arm's length ratio, or the "
                          "computation delay τ from 0 to 3 T"));
    m_plant = new QComboBox;
    m_plant->setObjectName("robustnessPlant");
    m_plant->addItems({tr("nonlinear arm"), tr("linearized model")});
    m_plant->setToolTip(tr("The plant of the study: the real arm integrated, or its "
                           "linearization at the model's operating point"));
    // Four columns (name, from, to, points) and the two choices on one row: the panel fits a
    // 360 px column and leaves the maps 100 px at 1280 x 720 (issue 11.12).
    auto* choices = new QHBoxLayout;
    choices->addWidget(m_axis);
    choices->addWidget(m_plant);
    choices->addStretch(1);
    grid->addLayout(choices, 0, 0, 1, 4);
    const QString labels[2] = {tr("Mass ratio"), tr("Length ratio")};
    for (int a = 0; a < 2; ++a) {
        m_from[a] = ratioBox(0.6, 5.0, tr("The first grid value (ratio to the model's)"));
        m_from[a]->setPrefix(tr("from "));
        m_to[a] = ratioBox(1.4, 5.0, tr("The last grid value (ratio to the model's)"));
        m_to[a]->setPrefix(tr("to "));
        m_count[a] = new QSpinBox;
        m_count[a]->setRange(2, 81);
        m_count[a]->setValue(21);
        m_count[a]->setSuffix(tr(" points"));
        m_count[a]->setKeyboardTracking(false);
        m_count[a]->setToolTip(tr("Grid points on this axis (41 × 41 is the issue's benchmark)"));
        auto* label = new QLabel(labels[a]);
        if (a == 1) {
            m_secondLabel = label;
        }
        grid->addWidget(label, a + 1, 0);
        grid->addWidget(m_from[a], a + 1, 1);
        grid->addWidget(m_to[a], a + 1, 2);
        grid->addWidget(m_count[a], a + 1, 3);
        connect(m_from[a], &QDoubleSpinBox::valueChanged, this, &RobustnessPanel::controlsChanged);
        connect(m_to[a], &QDoubleSpinBox::valueChanged, this, &RobustnessPanel::controlsChanged);
        connect(m_count[a], &QSpinBox::valueChanged, this, &RobustnessPanel::controlsChanged);
    }
    connect(m_axis, &QComboBox::currentIndexChanged, this, &RobustnessPanel::axisChanged);
    connect(m_plant, &QComboBox::currentIndexChanged, this, &RobustnessPanel::controlsChanged);
    return box;
}

QWidget* RobustnessPanel::buildMonteCarlo() {
    auto* box = new QWidget;
    auto* row = new QHBoxLayout(box);
    row->setContentsMargins(0, 0, 0, 0);
    m_monteCarlo = new QCheckBox(tr("Monte Carlo"));
    m_monteCarlo->setObjectName("monteCarloBand");
    m_monteCarlo->setToolTip(tr("N real arms with mass, length and payload within ±spread of "
                                "the model's: their summary here, their θ band on the plots"));
    m_arms = new QSpinBox;
    m_arms->setRange(1, 1000);
    m_arms->setValue(100);
    m_arms->setToolTip(tr("Arms drawn (up to 1000)"));
    m_spread = new QDoubleSpinBox;
    m_spread->setRange(0.0, 0.95);
    m_spread->setSingleStep(0.05);
    m_spread->setValue(0.2);
    m_spread->setToolTip(tr("Relative spread of mass, length and payload"));
    m_seed = new QSpinBox;
    m_seed->setRange(0, 1000000);
    m_seed->setValue(1);
    m_seed->setToolTip(tr("Seed of the draws: the same seed draws the same arms"));
    m_seed->setMaximumWidth(m_seed->fontMetrics().horizontalAdvance(tr("seed 00000")) + 30);
    // (not sized for "seed 1000000": the row fits a 360 px column; a longer one scrolls)
    for (QAbstractSpinBox* b : std::initializer_list<QAbstractSpinBox*>{m_arms, m_spread, m_seed}) {
        b->setKeyboardTracking(false);
    }
    m_arms->setPrefix(tr("N "));
    m_spread->setPrefix(tr("± "));
    m_seed->setPrefix(tr("seed "));
    row->addWidget(m_monteCarlo);
    row->addWidget(m_arms);
    row->addWidget(m_spread);
    row->addWidget(m_seed);
    row->addStretch(1);
    connect(m_monteCarlo, &QCheckBox::toggled, this, [this](bool on) {
        m_summary->setVisible(on);
        controlsChanged();
    });
    connect(m_arms, &QSpinBox::valueChanged, this, &RobustnessPanel::controlsChanged);
    connect(m_spread, &QDoubleSpinBox::valueChanged, this, &RobustnessPanel::controlsChanged);
    connect(m_seed, &QSpinBox::valueChanged, this, &RobustnessPanel::controlsChanged);
    return box;
}

void RobustnessPanel::axisChanged() {
    const bool delay = m_axis->currentIndex() == 1;
    m_secondLabel->setText(delay ? tr("Delay τ/T") : tr("Length ratio"));
    {
        const QSignalBlocker a(m_from[1]), b(m_to[1]);
        m_from[1]->setMaximum(delay ? 3.0 : 5.0);
        m_to[1]->setMaximum(delay ? 3.0 : 5.0);
        m_from[1]->setValue(delay ? 0.0 : 0.6);
        m_to[1]->setValue(delay ? 3.0 : 1.4);
    }
    controlsChanged();
}

RobustnessRequest RobustnessPanel::request() const {
    RobustnessRequest q;
    q.input = robustnessInput(m_input);
    q.massRatio = GridSpec{m_from[0]->value(), m_to[0]->value(), m_count[0]->value()};
    q.axis = m_axis->currentIndex() == 1 ? SecondAxis::Delay : SecondAxis::LengthRatio;
    const double unit = q.axis == SecondAxis::Delay ? m_input.period : 1.0; // tau/T to s
    q.second = GridSpec{m_from[1]->value() * unit, m_to[1]->value() * unit, m_count[1]->value()};
    q.plant = m_plant->currentIndex() == 1 ? Plant::Linear : Plant::Nonlinear;
    q.monteCarlo = m_monteCarlo->isChecked();
    q.arms = m_arms->value();
    q.spread = m_spread->value();
    q.seed = static_cast<std::uint64_t>(m_seed->value());
    return q;
}

void RobustnessPanel::setInput(const DesignInput& input) {
    const bool studyChanged = robustnessInput(input) != robustnessInput(m_input);
    m_input = input;
    updateCross();
    if (studyChanged && m_bandShown) {
        m_bandShown = false;
        emit bandChanged(nullptr); // it was the band of another design
    }
    if (m_shown) {
        compute();
    }
}

void RobustnessPanel::setShown(bool shown) {
    m_shown = shown;
    if (shown) {
        compute();
    }
}

void RobustnessPanel::controlsChanged() {
    if (!m_monteCarlo->isChecked() && m_bandShown) {
        m_bandShown = false;
        emit bandChanged(nullptr);
    }
    updateCross();
    if (m_shown) {
        compute();
    }
}

void RobustnessPanel::compute() {
    const RobustnessRequest q = request();
    const std::shared_ptr<const RobustnessResult> last = m_evaluator->result();
    if (last && last->request == q && !m_evaluator->isBusy()) {
        showResult(last); // nothing new to compute (the real arm moved, say)
        return;
    }
    m_evaluator->setRequest(q);
}

void RobustnessPanel::updateCross() {
    const ArmParameters real = realArmParameters(m_input);
    const bool delay = m_axis->currentIndex() == 1;
    m_map->setRealArm(real.mass / m_input.arm.mass,
                      delay ? m_input.sensor.delay : real.length / m_input.arm.length);
}

void RobustnessPanel::showResult(const std::shared_ptr<const RobustnessResult>& result) {
    if (!result || result->asked != request()) {
        return; // a newer request is on its way
    }
    m_map->setResult(result);
    updateCross();
    if (!result->mapError.isEmpty()) {
        setStatus(tr("Map not computed: %1").arg(result->mapError), true);
    } else if (result->preview()) {
        setStatus(tr("Preview: %1 × %2 real arms on the %3; the %4 × %5 map follows.")
                      .arg(result->request.massRatio.count)
                      .arg(result->request.second.count)
                      .arg(plantName(result->request.plant))
                      .arg(result->asked.massRatio.count)
                      .arg(result->asked.second.count));
    } else {
        setStatus(tr("%1 × %2 real arms on the %3, both controllers designed on the model.")
                      .arg(result->request.massRatio.count)
                      .arg(result->request.second.count)
                      .arg(plantName(result->request.plant)));
    }
    showSummary(result);
}

void RobustnessPanel::showSummary(const std::shared_ptr<const RobustnessResult>& shared) {
    const RobustnessResult& result = *shared;
    m_summary->clearContents();
    if (!result.request.monteCarlo) {
        return;
    }
    if (!result.monteCarloError.isEmpty()) {
        setStatus(tr("Monte Carlo not computed: %1").arg(result.monteCarloError), true);
    }
    if (result.monteCarlo) {
        const std::optional<MonteCarloSummary>* s[2] = {&result.monteCarlo->deadbeat,
                                                        &result.monteCarlo->lqr};
        for (int c = 0; c < 2; ++c) {
            for (std::size_t r = 0; r < summaryLines().size(); ++r) {
                const QString text = *s[c] ? summaryLines()[r].text(**s[c]) : tr("not designed");
                m_summary->setItem(static_cast<int>(r), c, new QTableWidgetItem(text));
            }
        }
    }
    std::shared_ptr<const RobustnessBand> band;
    if (result.band) {
        band = std::shared_ptr<const RobustnessBand>(shared, &*result.band); // shares the result
    }
    m_bandShown = band != nullptr;
    emit bandChanged(band);
}

void RobustnessPanel::setStatus(const QString& text, bool error) {
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
    m_status->setText(text);
}

QString RobustnessPanel::statusText() const { return m_status->text(); }

void connectRobustness(RobustnessPanel* panel, Evaluator* evaluator, Document* document,
                       ResponsePlots* plots) {
    panel->setInput(evaluator->evaluation().input);
    QObject::connect(evaluator, &Evaluator::evaluated, panel,
                     [panel](std::shared_ptr<const Evaluation> e) { panel->setInput(e->input); });
    QObject::connect(panel, &RobustnessPanel::realArmPicked, document,
                     [document](double mass, double second, SecondAxis axis) {
                         document->replace(withRealArmAt(document->input(), mass, second, axis),
                                           QObject::tr("real arm from the robustness map"));
                     });
    QObject::connect(panel, &RobustnessPanel::bandChanged, plots, &ResponsePlots::setBand);
}

} // namespace armtune::ui
