#include "explorer_panel.h"

#include "colors.h"
#include "format.h"
#include "robustness.h"
#include "robustness_evaluator.h"
#include "sweep.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace armtune::ui {

namespace {

/// The delay margin's colours, short (red) to long (blue): ColorBrewer's RdYlBu.
const QColor kClassColors[ExplorerPanel::kClasses] = {
    QColor(0xd7, 0x30, 0x27), QColor(0xfc, 0x8d, 0x59), QColor(0xfe, 0xe0, 0x90),
    QColor(0xe0, 0xf3, 0xf8), QColor(0x91, 0xbf, 0xdb), QColor(0x45, 0x75, 0xb4)};

/// The delay margin in samples bounding the classes: 0.25, 0.5, 1, 2, 4 (and beyond).
constexpr double kClassBounds[ExplorerPanel::kClasses - 1] = {0.25, 0.5, 1.0, 2.0, 4.0};

int classOf(const ExplorePoint& p) {
    if (p.delayMarginInfinite) {
        return ExplorerPanel::kClasses - 1;
    }
    const double samples = *p.delayMargin / p.period;
    int c = 0;
    while (c < ExplorerPanel::kClasses - 1 && samples >= kClassBounds[c]) {
        ++c;
    }
    return c;
}

QCPGraph* dots(QCustomPlot* plot, const QColor& fill, const QPen& pen, double size,
               QCPScatterStyle::ScatterShape shape = QCPScatterStyle::ssDisc) {
    QCPGraph* g = plot->addGraph();
    g->setLineStyle(QCPGraph::lsNone);
    g->setScatterStyle(QCPScatterStyle(shape, pen, QBrush(fill), size));
    return g;
}

} // namespace

ExplorerPanel::ExplorerPanel(QWidget* parent) : QWidget(parent) {
    m_pool.setMaxThreadCount(1);
    m_r = new QLineEdit(QStringLiteral("0.01:100:30"));
    m_r->setObjectName(QStringLiteral("exploreR"));
    m_r->setToolTip(tr("R from FROM to TO in COUNT log-spaced values"));
    m_q1 = new QLineEdit(QStringLiteral("0.1:100:30"));
    m_q1->setObjectName(QStringLiteral("exploreQ1"));
    m_q1->setToolTip(tr("q1 from FROM to TO in COUNT log-spaced values"));
    m_period = new QLineEdit;
    m_period->setObjectName(QStringLiteral("explorePeriod"));
    m_period->setPlaceholderText(tr("the design's T"));
    m_period->setToolTip(tr("T from FROM to TO in COUNT values (s); empty: the design's period"));
    m_controller = new QComboBox;
    m_controller->addItems(
        {controllerShortName(Controller::Lqr), controllerShortName(Controller::Lqi)});
    m_controller->setToolTip(tr("The controller designed at every point"));
    auto* form = new QFormLayout;
    form->addRow(tr("R"), m_r);
    form->addRow(tr("q1"), m_q1);
    form->addRow(tr("T (s)"), m_period);
    form->addRow(tr("Law"), m_controller);
    m_message = new QLabel;
    m_message->setWordWrap(true);

    m_plot = new QCustomPlot;
    m_plot->setObjectName(QStringLiteral("explorerPlot"));
    m_plot->setMinimumHeight(200);
    m_plot->xAxis->setLabel(tr("settling time (s)"));
    m_plot->yAxis->setLabel(tr("peak |u| (N m)"));
    m_plot->setToolTip(QString());
    m_plot->setMouseTracking(true);
    m_plot->installEventFilter(this);
    m_plot->legend->setVisible(true);
    m_plot->legend->setFont(QFont(font().family(), 7));
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    m_unstable = dots(m_plot, Qt::white, QPen(colors::guide()), 5);
    m_unstable->setName(tr("unstable loop"));
    for (int c = 0; c < kClasses; ++c) {
        m_classes[static_cast<std::size_t>(c)] =
            dots(m_plot, kClassColors[c], QPen(kClassColors[c].darker(140)), 6);
        m_classes[static_cast<std::size_t>(c)]->removeFromLegend();
    }
    m_meets =
        dots(m_plot, Qt::transparent, QPen(colors::pass(), 1.6), 11, QCPScatterStyle::ssCircle);
    m_meets->setName(tr("meets the requirements"));
    m_front = m_plot->addGraph();
    m_front->setPen(QPen(colors::reference(), 1.4));
    m_front->setLineStyle(QCPGraph::lsLine);
    m_front->setName(tr("Pareto front"));
    m_current =
        dots(m_plot, colors::cursor(), QPen(colors::cursor(), 1.5), 14, QCPScatterStyle::ssStar);
    m_current->setName(tr("this design"));
    m_scale = new QCPColorScale(m_plot);
    m_scale->setType(QCPAxis::atRight);
    m_scale->setLabel(tr("delay margin (samples)"));
    m_scale->setBarWidth(8);
    QCPColorGradient g;
    g.clearColorStops();
    for (int c = 0; c < kClasses; ++c) {
        g.setColorStopAt(static_cast<double>(c) / (kClasses - 1), kClassColors[c]);
    }
    g.setLevelCount(kClasses);
    m_scale->setGradient(g);
    m_scale->setDataRange(QCPRange(0.125, 8.0)); // the classes' bounds on a log scale
    m_scale->setDataScaleType(QCPAxis::stLogarithmic);
    m_scale->axis()->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    m_plot->plotLayout()->addElement(0, 1, m_scale);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_plot, 1);
    layout->addWidget(m_message);
    for (QLineEdit* e : {m_r, m_q1, m_period}) {
        connect(e, &QLineEdit::editingFinished, this, &ExplorerPanel::request);
    }
    connect(m_controller, &QComboBox::currentIndexChanged, this, &ExplorerPanel::request);
}

ExplorerPanel::~ExplorerPanel() {
    stopWork();
    m_pool.waitForDone();
}

void ExplorerPanel::stopWork() {
    m_closing = true;
    if (m_stop) {
        *m_stop = true;
    }
}

void ExplorerPanel::setInput(const DesignInput& in) {
    m_input = in;
    request();
}

void ExplorerPanel::setShown(bool shown) {
    m_shown = shown;
    if (shown && m_pending) {
        request();
    }
}

QString ExplorerPanel::message() const { return m_message->text(); }

void ExplorerPanel::showMessage(const QString& text, bool error) {
    m_message->setStyleSheet(error ? colors::textStyle(colors::error()) : QString());
    m_message->setText(text);
}

std::optional<ExploreSpec> ExplorerPanel::spec(QString& error) const {
    ExploreSpec s;
    try {
        s.r = parseGrid(m_r->text().trimmed().toStdString());
    } catch (const std::invalid_argument& e) {
        error = tr("R: %1").arg(QString::fromUtf8(e.what()));
        return std::nullopt;
    }
    try {
        s.q1 = parseGrid(m_q1->text().trimmed().toStdString());
    } catch (const std::invalid_argument& e) {
        error = tr("q1: %1").arg(QString::fromUtf8(e.what()));
        return std::nullopt;
    }
    const QString period = m_period->text().trimmed();
    try {
        s.period = period.isEmpty() ? GridSpec{m_input.period, m_input.period, 1}
                                    : parseGrid(period.toStdString());
    } catch (const std::invalid_argument& e) {
        error = tr("T: %1").arg(QString::fromUtf8(e.what()));
        return std::nullopt;
    }
    s.controller = m_controller->currentIndex() == 1 ? Controller::Lqi : Controller::Lqr;
    s.plant = Plant::Nonlinear;
    try {
        checkExplore(m_input, s);
    } catch (const std::invalid_argument& e) {
        error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
    if (static_cast<double>(s.r.count) * s.q1.count * s.period.count > 1e5) {
        error = tr("At most 100000 designs in the window (the command line's explore takes more)");
        return std::nullopt;
    }
    return s;
}

void ExplorerPanel::request() {
    if (m_closing) {
        return;
    }
    if (!m_shown) {
        m_pending = true;
        return;
    }
    m_pending = false;
    if (m_running) {
        *m_stop = true; // the newest request runs when this one ends
        m_pending = true;
        return;
    }
    start();
}

void ExplorerPanel::start() {
    QString error;
    const std::optional<ExploreSpec> s = spec(error);
    if (!s) {
        showMessage(error, true);
        return;
    }
    m_running = true;
    ++m_computations;
    m_stop = std::make_shared<std::atomic<bool>>(false);
    const std::uint64_t generation = ++m_generation;
    showMessage(tr("Designing %1 controllers…")
                    .arg(static_cast<long long>(s->r.count) * s->q1.count * s->period.count),
                false);
    m_pool.start([this, input = m_input, spec = *s, stop = m_stop, generation] {
        lowerStudyThread();
        const auto begin = std::chrono::steady_clock::now();
        std::shared_ptr<const std::vector<ExplorePoint>> points;
        QString error;
        try {
            std::vector<ExplorePoint> all = explore(input, spec, 0, stop.get());
            // The current design itself, wherever the grid is: the last point, not drawn as
            // a grid dot (markPareto() is not run again: it is on no front of the grid's).
            ExploreSpec here = spec;
            here.r = {input.r, input.r, 1};
            here.q1 = {input.q1, input.q1, 1};
            here.period = {input.period, input.period, 1};
            here.logarithmic = false; // a weight of 0 is a design too
            all.push_back(explore(input, here, 1, stop.get()).front());
            all.back().pareto = false;
            points = std::make_shared<const std::vector<ExplorePoint>>(std::move(all));
        } catch (const StudyStopped&) {
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        m_mailbox.post([this, points, error, generation, seconds] {
            m_seconds = seconds;
            finished(points, error, generation);
        });
    });
}

void ExplorerPanel::finished(std::shared_ptr<const std::vector<ExplorePoint>> points, QString error,
                             std::uint64_t generation) {
    m_running = false;
    if (m_closing) {
        return;
    }
    if (m_pending) {
        request();
        return;
    }
    if (generation != m_generation) {
        return;
    }
    if (!points) {
        showMessage(error, !error.isEmpty());
        return;
    }
    m_points = *points;
    draw();
}

void ExplorerPanel::draw() {
    std::array<QVector<double>, kClasses> cx, cy;
    QVector<double> ux, uy, mx, my;
    std::vector<std::size_t> front;
    m_drawn.clear();
    std::size_t meets = 0;
    const std::size_t grid = m_points.empty() ? 0 : m_points.size() - 1; // the last: the design
    for (std::size_t i = 0; i < grid; ++i) {
        const ExplorePoint& p = m_points[i];
        if (!p.designed || !p.settlingTime) {
            continue;
        }
        m_drawn.push_back(i);
        if (p.delayMargin || p.delayMarginInfinite) {
            const auto c = static_cast<std::size_t>(classOf(p));
            cx[c] << *p.settlingTime;
            cy[c] << p.peakTorque;
        } else {
            ux << *p.settlingTime;
            uy << p.peakTorque;
        }
        if (p.meets) {
            mx << *p.settlingTime;
            my << p.peakTorque;
            ++meets;
        }
        if (p.pareto) {
            front.push_back(i);
        }
    }
    for (std::size_t c = 0; c < static_cast<std::size_t>(kClasses); ++c) {
        m_classes[c]->setData(cx[c], cy[c]);
    }
    m_unstable->setData(ux, uy);
    m_meets->setData(mx, my);
    std::sort(front.begin(), front.end(), [this](std::size_t a, std::size_t b) {
        return *m_points[a].settlingTime < *m_points[b].settlingTime;
    });
    QVector<double> fx, fy;
    for (std::size_t i : front) {
        fx << *m_points[i].settlingTime;
        fy << m_points[i].peakTorque;
    }
    m_front->setData(fx, fy, true);
    // The current design: its own R, q1 and T, on the grid or not.
    QVector<double> sx, sy;
    if (!m_points.empty() && m_points.back().designed && m_points.back().settlingTime) {
        sx << *m_points.back().settlingTime;
        sy << m_points.back().peakTorque;
    }
    m_current->setData(sx, sy);
    m_plot->rescaleAxes(true);
    for (QCPAxis* a : {m_plot->xAxis, m_plot->yAxis}) {
        const QCPRange r = a->range();
        const double pad = std::max(r.size() * 0.05, 1e-9);
        a->setRange(r.lower - pad, r.upper + pad);
    }
    m_plot->replot();
    showMessage(tr("%1 designs (%2 settle, %3 on the front, %4 meet the requirements) in %5 s. "
                   "Hover to read a design; click to adopt it.")
                    .arg(grid)
                    .arg(m_drawn.size())
                    .arg(front.size())
                    .arg(meets)
                    .arg(m_seconds, 0, 'f', 2),
                false);
}

QString ExplorerPanel::pointText(std::size_t i) const {
    const ExplorePoint& p = m_points.at(i);
    const QString dm = p.delayMarginInfinite ? QStringLiteral("∞")
                       : p.delayMargin       ? tr("%1 s (%2 T)")
                                             .arg(formatValue(*p.delayMargin, 4),
                                                  formatValue(*p.delayMargin / p.period, 3))
                                       : tr("none (unstable)");
    return tr("R = %1, q1 = %2, T = %3 s\nsettling %4 s, peak |u| %5 N m\ndelay margin %6%7%8")
        .arg(formatValue(p.r, 4), formatValue(p.q1, 4), formatValue(p.period, 4),
             formatOptional(p.settlingTime, 4), formatValue(p.peakTorque, 4), dm,
             p.pareto ? tr("\non the Pareto front") : QString(),
             p.meets ? tr("\nmeets the requirements") : QString());
}

std::optional<std::size_t> ExplorerPanel::pointAt(const QPointF& pos) const {
    std::optional<std::size_t> best;
    double nearest = 10.0;
    for (std::size_t i : m_drawn) {
        const ExplorePoint& p = m_points[i];
        const double x = m_plot->xAxis->coordToPixel(*p.settlingTime);
        const double y = m_plot->yAxis->coordToPixel(p.peakTorque);
        const double d = std::hypot(x - pos.x(), y - pos.y());
        if (d <= nearest) {
            nearest = d;
            best = i;
        }
    }
    return best;
}

bool ExplorerPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_plot && event->type() == QEvent::MouseMove) {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (const std::optional<std::size_t> i = pointAt(e->position())) {
            QToolTip::showText(e->globalPosition().toPoint(), pointText(*i), m_plot);
        } else {
            QToolTip::hideText();
        }
    } else if (watched == m_plot && event->type() == QEvent::MouseButtonRelease) {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton) {
            if (const std::optional<std::size_t> i = pointAt(e->position())) {
                const ExplorePoint& p = m_points[*i];
                emit adoptRequested(p.r, p.q1, p.period);
            }
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace armtune::ui
