#include "figure_export.h"

#include "colors.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>

#include <algorithm>
#include <stdexcept>

namespace armtune::ui {

ImageFormat imageFormatFor(const QString& path) {
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext == "png") {
        return ImageFormat::Png;
    }
    if (ext == "pdf") {
        return ImageFormat::Pdf;
    }
    if (ext == "svg") {
        return ImageFormat::Svg;
    }
    throw std::invalid_argument("the file '" + path.toStdString() +
                                "' must end in .png, .pdf or .svg");
}

QByteArray renderPlot(QCustomPlot* plot, const QString& caption, ImageFormat format,
                      const ImageSize& size) {
    QCPTextElement* captionElement = nullptr;
    if (!caption.isEmpty()) {
        const int row = plot->plotLayout()->rowCount();
        plot->plotLayout()->insertRow(row);
        // Qt wraps the caption to the image; QCPTextElement sizes its row for one line, so the
        // row is given the wrapped height (a long caption lost its second line below 1200 px).
        const QFont font(plot->font().family(), 8);
        captionElement = new QCPTextElement(plot, caption, font);
        captionElement->setTextFlags(Qt::TextWordWrap | Qt::AlignLeft);
        const QRect wrapped =
            QFontMetrics(font).boundingRect(QRect(0, 0, std::max(100, size.width - 12), 1 << 20),
                                            Qt::TextWordWrap | Qt::AlignLeft, caption);
        captionElement->setMinimumSize(0,
                                       wrapped.height() + 2); // + the descenders of the last line
        plot->plotLayout()->addElement(row, 0, captionElement);
    }
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    bool ok = true;
    switch (format) {
    case ImageFormat::Png: {
        const QPixmap pixmap = plot->toPixmap(size.width, size.height, size.scale);
        ok = !pixmap.isNull() && pixmap.toImage().save(&buffer, "PNG");
        break;
    }
    case ImageFormat::Svg: {
        QSvgGenerator svg;
        svg.setOutputDevice(&buffer);
        svg.setSize(QSize(size.width, size.height));
        svg.setViewBox(QRect(0, 0, size.width, size.height));
        svg.setTitle(QStringLiteral("ArmTune"));
        // QSvgGenerator writes the description into <desc> as it is: escape it (a torque
        // limit's "|u| <= 0.05" would otherwise make the file malformed XML; issue 19.2).
        svg.setDescription(caption.toHtmlEscaped());
        QCPPainter painter;
        ok = painter.begin(&svg);
        if (ok) {
            plot->toPainter(&painter, size.width, size.height);
            painter.end();
        }
        break;
    }
    case ImageFormat::Pdf: {
        QPdfWriter pdf(&buffer);
        pdf.setResolution(72); // one pixel of the layout is one point
        pdf.setPageSize(QPageSize(QSizeF(size.width, size.height), QPageSize::Point));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setCreator(QStringLiteral("ArmTune"));
        pdf.setTitle(caption);
        QCPPainter painter;
        ok = painter.begin(&pdf);
        if (ok) {
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            plot->toPainter(&painter, size.width, size.height);
            painter.end();
        }
        break;
    }
    }
    if (captionElement) {
        plot->plotLayout()->remove(captionElement);
        plot->plotLayout()->simplify();
    }
    if (!ok || bytes.isEmpty()) {
        throw std::runtime_error("renderPlot: the figure could not be drawn");
    }
    return bytes;
}

DesignInput withoutDisturbances(const DesignInput& input) {
    DesignInput in = input;
    in.disturbances.clear();
    return in;
}

DesignInput withPaperDisturbancesIfNone(const DesignInput& input) {
    DesignInput in = input;
    if (in.disturbances.empty()) {
        in.disturbances = DesignInput{}.disturbances;
    }
    return in;
}

namespace {

/// The angle the controller measured, held over each sample (thin, dotted), with an entry in
/// the panel's legend (made with the first one).
QCPGraph* addMeasured(QCPAxisRect* rect, QCPLayoutGrid* head, const SimulationResult& s,
                      Controller controller) {
    QCustomPlot* plot = rect->parentPlot();
    QCPGraph* g = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    g->setData(QVector<double>(s.time.begin(), s.time.end()),
               QVector<double>(s.measuredAngle.begin(), s.measuredAngle.end()), true);
    g->setLineStyle(QCPGraph::lsStepLeft);
    g->setPen(QPen(controllerColor(controller), 1.0, Qt::DotLine));
    g->setName(QStringLiteral("measured θ (held)"));
    g->removeFromLegend();
    if (head->elementCount() == 1) { // the title alone: the legend goes beside it
        auto* legend = new QCPLegend;
        head->addElement(0, 1, legend);
        legend->setLayer(QStringLiteral("legend"));
        legend->setBorderPen(Qt::NoPen);
        legend->setFont(QFont(plot->font().family(), 8));
        g->addToLegend(legend);
    }
    return g;
}

/// One panel of the paper's figure: the angle of `controller` on the plants `plant` shows and
/// the setpoint in `rect`; the panel's title (and a measured angle's legend) in `head`, a row
/// above it, where they hide no curve (issue 11.7).
void addPaperPanel(QCustomPlot* plot, QCPAxisRect* rect, QCPLayoutGrid* head, const Evaluation& e,
                   Controller controller, const char* title, PlantMode plant) {
    auto* label = new QCPTextElement(plot, QString::fromUtf8(title),
                                     QFont(plot->font().family(), 9, QFont::Bold));
    label->setTextFlags(Qt::AlignLeft | Qt::AlignVCenter);
    head->addElement(0, 0, label);
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    x->setLabel(QStringLiteral("t (s)"));
    y->setLabel(QStringLiteral("θ (rad)"));
    double lo = e.input.setpoint, hi = e.input.setpoint;
    for (Plant p : kPlants) {
        const bool shown =
            plant == PlantMode::Both || (plant == PlantMode::Linear) == (p == Plant::Linear);
        const Response& resp = e.response(controller, p);
        if (!shown || !resp.result.ok()) {
            continue;
        }
        const SimulationResult& s = *resp.result.value;
        const std::vector<double>& t = s.fineTime;
        const std::vector<double>& a = s.fineAngle;
        QCPGraph* g = plot->addGraph(x, y);
        g->setData(QVector<double>(t.begin(), t.end()), QVector<double>(a.begin(), a.end()), true);
        QPen pen(controllerColor(controller), 1.5);
        if (plant == PlantMode::Both && p == Plant::Linear) {
            pen.setStyle(Qt::DashLine);
        }
        g->setPen(pen);
        QCPGraph* measured =
            s.measuredAngle.empty() ? nullptr : addMeasured(rect, head, s, controller);
        for (const QCPGraph* shown : {g, measured}) {
            bool found = false;
            const QCPRange range = shown ? shown->getValueRange(found) : QCPRange();
            if (found) {
                lo = std::min(lo, range.lower);
                hi = std::max(hi, range.upper);
            }
        }
        x->setRange(0.0, t.back());
    }
    if (!e.response(controller, Plant::Linear).result.ok()) {
        auto* note = new QCPItemText(plot);
        note->setClipAxisRect(rect);
        note->position->setAxisRect(rect);
        note->position->setType(QCPItemPosition::ptAxisRectRatio);
        note->position->setCoords(0.5, 0.5);
        note->setText(QStringLiteral("not available: see the design report"));
    }
    auto* sp = new QCPItemStraightLine(plot);
    sp->setClipAxisRect(rect);
    sp->point1->setAxes(x, y);
    sp->point2->setAxes(x, y);
    sp->point1->setCoords(0, e.input.setpoint);
    sp->point2->setCoords(1, e.input.setpoint);
    sp->setPen(QPen(colors::reference(), 1.0, Qt::DashDotLine));
    const double pad = std::max(0.06 * (hi - lo), 1e-6);
    y->setRange(lo - pad, hi + pad);
}

} // namespace

std::unique_ptr<QCustomPlot> buildPaperFigure(const Evaluation& disturbed,
                                              const Evaluation& undisturbed, PlantMode plant) {
    auto plot = std::make_unique<QCustomPlot>();
    plot->plotLayout()->clear();
    plot->setAutoAddPlottableToLegend(false); // a panel's legend lists only what is added to it
    // One column at the top level, so that a caption row spans the whole figure.
    auto* grid = new QCPLayoutGrid;
    plot->plotLayout()->addElement(0, 0, grid);
    const struct {
        Controller controller;
        const char* title;
    } rows[] = {{Controller::None, "a- Uncontrolled system"},
                {Controller::Deadbeat, "b- Time-Optimal Control"},
                {Controller::Lqr, "c- Pontryagin's Minimum Principle (LQR)"}};
    const Evaluation* columns[2] = {&undisturbed, &disturbed};
    const char* columnTitles[2] = {"Fig. 3: undisturbed system response",
                                   "Fig. 4: disturbed system response"};
    QFont titleFont(plot->font().family(), 10, QFont::Bold);
    for (int c = 0; c < 2; ++c) {
        grid->addElement(0, c, new QCPTextElement(plot.get(), columnTitles[c], titleFont));
    }
    auto* group = new QCPMarginGroup(plot.get());
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 2; ++c) {
            const Evaluation& e = *columns[c];
            auto* head = new QCPLayoutGrid;
            grid->addElement(1 + 2 * r, c, head);
            head->setMargins(QMargins(60, 0, 0, 0)); // the title above the plot, not its axis
            auto* rect = new QCPAxisRect(plot.get());
            grid->addElement(2 + 2 * r, c, rect);
            rect->setMarginGroup(QCP::msLeft, group);
            addPaperPanel(plot.get(), rect, head, e, rows[r].controller, rows[r].title, plant);
        }
        grid->setRowStretchFactor(1 + 2 * r, 0.001);
    }
    grid->setRowStretchFactor(0, 0.001);
    return plot;
}

} // namespace armtune::ui
