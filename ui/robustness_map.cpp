#include "robustness_map.h"

#include "colors.h"
#include "format.h"

#include <qcustomplot.h>

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QToolTip>
#include <QVBoxLayout>

#include <cmath>

namespace armtune::ui {

namespace {

constexpr Controller kMapControllers[2] = {Controller::Deadbeat, Controller::Lqr};

/// Viridis (perceptually uniform, colour-blind safe): short settling times dark, long bright.
QCPColorGradient settlingGradient() {
    QCPColorGradient g;
    g.clearColorStops();
    g.setColorStopAt(0.0, QColor(0x44, 0x01, 0x54));
    g.setColorStopAt(0.25, QColor(0x3b, 0x52, 0x8b));
    g.setColorStopAt(0.5, QColor(0x21, 0x91, 0x8c));
    g.setColorStopAt(0.75, QColor(0x5e, 0xc9, 0x62));
    g.setColorStopAt(1.0, QColor(0xfd, 0xe7, 0x25));
    g.setNanHandling(QCPColorGradient::nhTransparent);
    return g;
}

QColor unsettledColor() { return QColor(0xc8, 0xc8, 0xc8); }
QColor unstableColor() { return QColor(0xb0, 0x00, 0x20); }
QBrush unstableBrush() { return QBrush(unstableColor(), Qt::BDiagPattern); }

/// A small square of the legend line: a brush, or a drawn cross.
QLabel* swatch(const QBrush& brush, bool cross = false) {
    QPixmap pix(14, 14);
    pix.fill(Qt::white);
    QPainter p(&pix);
    if (cross) {
        p.setPen(QPen(Qt::black, 2));
        p.drawLine(7, 1, 7, 13);
        p.drawLine(1, 7, 13, 7);
    } else {
        p.fillRect(pix.rect(), brush);
        p.setPen(Qt::darkGray);
        p.drawRect(0, 0, 13, 13);
    }
    p.end();
    auto* label = new QLabel;
    label->setPixmap(pix);
    return label;
}

QString ms(const std::optional<double>& seconds) {
    return seconds ? QStringLiteral("%1 s").arg(*seconds, 0, 'g', 4) : QStringLiteral("–");
}

} // namespace

RobustnessMap::RobustnessMap(QWidget* parent) : QWidget(parent) {
    m_plot = new QCustomPlot(this);
    m_plot->setObjectName("robustnessMapPlot");
    m_plot->setMinimumSize(300, 120); // the window still fits 1280 x 720
    m_plot->setMouseTracking(true);   // hovering reads a cell out
    m_readout = new QLabel(this);
    m_readout->setObjectName("robustnessReadout");
    m_readout->setWordWrap(true);
    m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_readout->setText(tr("Hover over a cell to read it; click one to make it the real arm."));
    // Two lines kept for it: a cell's description wraps, and a read-out that grew under the
    // pointer shrank the maps, so that a click pressed one cell and released on another.
    m_readout->setMinimumHeight(2 * m_readout->fontMetrics().lineSpacing());
    auto* legend = new QHBoxLayout;
    legend->setSpacing(4);
    legend->addWidget(swatch(unstableBrush()));
    legend->addWidget(new QLabel(tr("unstable")));
    legend->addSpacing(8);
    legend->addWidget(swatch(QBrush(unsettledColor())));
    auto* unsettled = new QLabel(tr("stable, never settles in the ±2 % band"));
    unsettled->setWordWrap(true); // the panel fits a 360 px column
    legend->addWidget(unsettled, 1);
    legend->addSpacing(8);
    legend->addWidget(swatch(QBrush(), true));
    legend->addWidget(new QLabel(tr("real arm")));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(m_plot, 1);
    layout->addLayout(legend);
    layout->addWidget(m_readout);
    build();
    connect(m_plot, &QCustomPlot::mouseMove, this, &RobustnessMap::hover);
    connect(m_plot, &QCustomPlot::mousePress, this,
            [this](QMouseEvent* e) { m_pressed = hit(e->position()); });
    connect(m_plot, &QCustomPlot::mouseRelease, this, &RobustnessMap::release);
}

void RobustnessMap::build() {
    m_plot->plotLayout()->clear();
    auto* group = new QCPMarginGroup(m_plot);
    m_scale = new QCPColorScale(m_plot);
    m_scale->setType(QCPAxis::atRight);
    m_scale->setLabel(tr("settling time (s)"));
    m_scale->setGradient(settlingGradient());
    m_scale->setBarWidth(10);
    m_scale->setMarginGroup(QCP::msTop | QCP::msBottom, group);
    for (int i = 0; i < 2; ++i) {
        m_titles[i] = new QCPTextElement(m_plot, controllerName(kMapControllers[i]),
                                         QFont(font().family(), 9, QFont::Bold));
        m_titles[i]->setTextColor(controllerColor(kMapControllers[i]).darker(130));
        m_plot->plotLayout()->addElement(0, i, m_titles[i]);
        auto* rect = new QCPAxisRect(m_plot);
        m_plot->plotLayout()->addElement(1, i, rect);
        rect->setMarginGroup(QCP::msTop | QCP::msBottom, group);
        rect->setBackground(unstableBrush()); // shows through the unstable cells only
        rect->axis(QCPAxis::atBottom)->setLabel(tr("mass ratio m_real/m (–)"));
        QCPAxis* x = rect->axis(QCPAxis::atBottom);
        QCPAxis* y = rect->axis(QCPAxis::atLeft);
        m_status[i] = new QCPColorMap(x, y);
        QCPColorGradient grey;
        grey.clearColorStops();
        grey.setColorStopAt(0.0, unsettledColor());
        grey.setColorStopAt(1.0, unsettledColor());
        grey.setNanHandling(QCPColorGradient::nhTransparent);
        m_status[i]->setGradient(grey);
        m_status[i]->setDataRange(QCPRange(0.0, 1.0));
        m_status[i]->setInterpolate(false);
        m_time[i] = new QCPColorMap(x, y);
        m_time[i]->setInterpolate(false);
        m_time[i]->setColorScale(m_scale);
        for (int layer = 0; layer < 2; ++layer) {
            QCPGraph* g = m_plot->addGraph(x, y);
            g->setLineStyle(QCPGraph::lsNone);
            g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssPlus,
                                               layer == 0 ? QPen(Qt::white, 5) : QPen(Qt::black, 2),
                                               QBrush(), layer == 0 ? 17 : 15));
            m_cross[i][layer] = g;
        }
    }
    m_plot->plotLayout()->addElement(1, 2, m_scale);
    m_plot->plotLayout()->setRowStretchFactor(0, 0.01);
}

void RobustnessMap::setResult(std::shared_ptr<const RobustnessResult> result) {
    m_result = std::move(result);
    for (auto& cells : m_cells) {
        cells.clear();
    }
    const RobustnessRequest& q = m_result->request;
    const int nx = q.massRatio.count, ny = q.second.count;
    const std::size_t points = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    if (!m_result->map.empty() && m_result->map.size() % points == 0) {
        const std::size_t perPoint = m_result->map.size() / points;
        for (auto& cells : m_cells) {
            cells.assign(points, nullptr);
        }
        for (std::size_t j = 0; j < m_result->map.size(); ++j) {
            const RobustnessRow& r = m_result->map[j];
            m_cells[static_cast<std::size_t>(index(r.controller))][j / perPoint] = &r;
        }
    }
    double longest = 0.0;
    for (const auto& cells : m_cells) {
        for (const RobustnessRow* r : cells) {
            if (r && r->stable && r->settlingTime) {
                longest = std::max(longest, *r->settlingTime);
            }
        }
    }
    m_scale->setDataRange(QCPRange(0.0, longest > 0.0 ? longest : 1.0));
    for (int i = 0; i < 2; ++i) {
        fill(i);
        QCPAxis* y = m_time[i]->valueAxis();
        y->setLabel(i > 0                         ? QString()
                    : q.axis == SecondAxis::Delay ? tr("computation delay τ (s)")
                                                  : tr("length ratio l_real/l (–)"));
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void RobustnessMap::fill(int i) {
    const RobustnessRequest& q = m_result->request;
    const int nx = q.massRatio.count, ny = q.second.count;
    // Cells centred on the grid points: the map spans half a cell beyond the first and last.
    auto* time = new QCPColorMapData(nx, ny, QCPRange(q.massRatio.from, q.massRatio.to),
                                     QCPRange(q.second.from, q.second.to));
    auto* status = new QCPColorMapData(*time);
    const std::vector<const RobustnessRow*>& cells = m_cells[static_cast<std::size_t>(i)];
    for (int row = 0; row < ny; ++row) {
        for (int col = 0; col < nx; ++col) {
            const std::size_t k = static_cast<std::size_t>(row) * nx + col;
            const RobustnessRow* r = k < cells.size() ? cells[k] : nullptr;
            const bool settled = r && r->stable && r->settlingTime;
            time->setCell(col, row, settled ? *r->settlingTime : NAN);
            status->setCell(col, row, r && r->stable && !settled ? 0.0 : NAN);
        }
    }
    m_time[i]->setData(time);
    m_status[i]->setData(status);
    m_time[i]->setVisible(!cells.empty());
    m_status[i]->setVisible(!cells.empty());
    const double hx = nx > 1 ? 0.5 * (q.massRatio.to - q.massRatio.from) / (nx - 1) : 0.05;
    const double hy = ny > 1 ? 0.5 * (q.second.to - q.second.from) / (ny - 1) : 0.05;
    m_time[i]->keyAxis()->setRange(q.massRatio.from - hx, q.massRatio.to + hx);
    m_time[i]->valueAxis()->setRange(q.second.from - hy, q.second.to + hy);
}

void RobustnessMap::setRealArm(double massRatio, double second) {
    for (auto& layers : m_cross) {
        for (QCPGraph* g : layers) {
            g->setData(QVector<double>{massRatio}, QVector<double>{second}, true);
        }
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

const RobustnessRow* RobustnessMap::row(Controller c, MapCell cell) const {
    if (!m_result) {
        return nullptr;
    }
    const int nx = m_result->request.massRatio.count, ny = m_result->request.second.count;
    const auto& cells = m_cells[static_cast<std::size_t>(index(c))];
    if (cell.column < 0 || cell.column >= nx || cell.row < 0 || cell.row >= ny || cells.empty()) {
        return nullptr;
    }
    return cells[static_cast<std::size_t>(cell.row) * nx + cell.column];
}

std::optional<MapCell> RobustnessMap::cellAt(Controller c, const QPointF& pixel) const {
    const QCPColorMap* map = m_time[index(c)];
    if (!m_result || !map->keyAxis()->axisRect()->rect().contains(pixel.toPoint())) {
        return std::nullopt;
    }
    MapCell cell;
    map->data()->coordToCell(map->keyAxis()->pixelToCoord(pixel.x()),
                             map->valueAxis()->pixelToCoord(pixel.y()), &cell.column, &cell.row);
    if (!row(c, cell)) {
        return std::nullopt;
    }
    return cell;
}

QPointF RobustnessMap::cellCenter(Controller c, MapCell cell) const {
    const QCPColorMap* map = m_time[index(c)];
    double key = 0.0, value = 0.0;
    map->data()->cellToCoord(cell.column, cell.row, &key, &value);
    return {map->keyAxis()->coordToPixel(key), map->valueAxis()->coordToPixel(value)};
}

std::optional<std::pair<int, MapCell>> RobustnessMap::hit(const QPointF& pixel) const {
    for (int i = 0; i < 2; ++i) {
        if (const std::optional<MapCell> cell = cellAt(kMapControllers[i], pixel)) {
            return std::pair{i, *cell};
        }
    }
    return std::nullopt;
}

QString RobustnessMap::describe(Controller c, MapCell cell) const {
    const RobustnessRow* r = row(c, cell);
    if (!r) {
        return {};
    }
    const QString second = m_result->request.axis == SecondAxis::Delay
                               ? tr("delay %1 ms").arg(1e3 * r->delay, 0, 'g', 4)
                               : tr("length ratio %1").arg(r->lengthRatio, 0, 'f', 3);
    const QString verdict = !r->stable        ? tr("unstable")
                            : r->settlingTime ? tr("stable, settles in %1").arg(ms(r->settlingTime))
                                              : tr("stable, never settles in the band");
    return tr("%1 — mass ratio %2, %3: %4; overshoot %5, peak |u| %6 N m")
        .arg(controllerName(c))
        .arg(r->massRatio, 0, 'f', 3)
        .arg(second, verdict,
             r->overshoot ? QStringLiteral("%1 %").arg(*r->overshoot, 0, 'g', 3)
                          : QStringLiteral("–"))
        .arg(r->peakTorque, 0, 'g', 4);
}

QString RobustnessMap::readout() const { return m_readout->text(); }

void RobustnessMap::hover(QMouseEvent* event) {
    const std::optional<std::pair<int, MapCell>> h = hit(event->position());
    if (!h) {
        QToolTip::hideText();
        return;
    }
    const QString text = describe(kMapControllers[h->first], h->second);
    m_readout->setText(text);
    QToolTip::showText(event->globalPosition().toPoint(), text, m_plot);
}

void RobustnessMap::release(QMouseEvent* event) {
    const std::optional<std::pair<int, MapCell>> h = hit(event->position());
    const bool same =
        h && m_pressed && h->first == m_pressed->first && h->second == m_pressed->second;
    m_pressed.reset();
    if (!same || event->button() != Qt::LeftButton) {
        return;
    }
    const RobustnessRow* r = row(kMapControllers[h->first], h->second);
    emit cellClicked(r->massRatio,
                     m_result->request.axis == SecondAxis::Delay ? r->delay : r->lengthRatio);
}

} // namespace armtune::ui
