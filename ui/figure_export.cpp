#include "figure_export.h"

#include "colors.h"
#include "fields.h"
#include "pins.h"
#include "plot_items.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QFileInfo>
#include <QFontMetrics>
#include <QGuiApplication>
#include <QLocale>
#include <QPageSize>
#include <QPdfWriter>
#include <QScreen>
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

ImageSize defaultImageSize(ImageFormat format) {
    return format == ImageFormat::Png ? ImageSize{1200, 900, 1.0} : ImageSize{504, 378, 1.0};
}

QString figureCaption(const DesignInput& input) {
    return QStringLiteral("ArmTune: ") +
           QString::fromStdString(designCaption(input, CaptionSymbols::Window));
}

QString wrapText(const QString& text, const QFont& font, int width) {
    const QFontMetrics metrics(font);
    QStringList lines;
    QString line;
    auto add = [&](const QString& piece) {
        if (line.isEmpty()) {
            line = piece;
        } else if (metrics.horizontalAdvance(line + QLatin1Char(' ') + piece) <= width) {
            line += QLatin1Char(' ') + piece;
        } else {
            lines << line;
            line = piece;
        }
    };
    const QStringList items = text.split(QStringLiteral(", "));
    for (int i = 0; i < items.size(); ++i) {
        const QString item = items[i] + (i + 1 < items.size() ? QStringLiteral(",") : QString());
        if (metrics.horizontalAdvance(item) <= width) {
            add(item);
        } else {
            for (const QString& word : item.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
                add(word);
            }
        }
    }
    if (!line.isEmpty()) {
        lines << line;
    }
    return lines.join(QLatin1Char('\n'));
}

ExportLayout::ExportLayout(QCustomPlot* plot, const QString& caption, QSize size) : m_plot(plot) {
    const int width = size.width();
    for (QCPLayoutElement* element : plot->plotLayout()->elements(true)) {
        auto* legend = qobject_cast<QCPLegend*>(element);
        if (!legend || legend->fillOrder() != QCPLayoutGrid::foColumnsFirst ||
            legend->itemCount() < 2) {
            continue;
        }
        m_wraps.push_back({legend, legend->wrap(), legend->iconSize(), legend->iconTextPadding()});
        int wrap = legend->wrap() > 0 ? legend->wrap() : legend->itemCount();
        // A legend wider than the image widened the layout past it (issue 19.14, 500 px): the
        // line samples shorter first, then fewer entries a row.
        if (legend->minimumOuterSizeHint().width() > width) {
            legend->setIconSize(20, legend->iconSize().height());
            legend->setIconTextPadding(4);
        }
        while (wrap > 1 && legend->minimumOuterSizeHint().width() > width) {
            legend->setWrap(--wrap);
            legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true); // re-placed by the wrap
        }
    }
    if (!caption.isEmpty()) {
        // Broken into lines here: QCPTextElement sizes itself for the text's longest line, so a
        // caption Qt wrapped itself still widened the layout to that line (issue 19.14, 400 px).
        const QFont font(plot->font().family(), 8);
        const int row = plot->plotLayout()->rowCount();
        plot->plotLayout()->insertRow(row);
        m_caption = new QCPTextElement(plot, wrapText(caption, font, width - 12), font);
        m_caption->setTextFlags(Qt::AlignLeft | Qt::AlignVCenter);
        m_caption->setMargins(QMargins(4, 2, 4, 2));
        plot->plotLayout()->addElement(row, 0, m_caption);
    }
    // The plots may be shorter than on screen (QCPAxisRect's least is 50 x 50 px): at 500 x 300
    // three of them, the legend and the caption took more than the height, and the caption
    // was cut.
    for (QCPAxisRect* rect : plot->axisRects()) {
        m_minimumSizes.emplace_back(rect, rect->minimumSize());
        rect->setMinimumSize(std::min(rect->minimumSize().width(), 30),
                             std::min(rect->minimumSize().height(), 16));
    }
    // The layout at the image's size (what QCustomPlot::updateLayout does), for the plots'
    // heights: a value axis 60 px high had five labels on top of each other.
    const QRect viewport = plot->viewport();
    plot->setViewport(QRect(QPoint(0, 0), size));
    for (const auto phase : {QCPLayoutElement::upPreparation, QCPLayoutElement::upMargins,
                             QCPLayoutElement::upLayout}) {
        plot->plotLayout()->update(phase);
    }
    for (QCPAxisRect* rect : plot->axisRects()) {
        for (QCPAxis* axis : rect->axes(QCPAxis::atLeft | QCPAxis::atRight)) {
            const QSharedPointer<QCPAxisTicker> ticker = axis->ticker();
            const int fit = std::max(2, rect->height() / 28);
            if (ticker->tickCount() > fit) {
                m_ticks.emplace_back(ticker, ticker->tickCount());
                ticker->setTickCount(fit);
            }
        }
    }
    plot->setViewport(viewport);
}

ExportLayout::~ExportLayout() {
    if (m_caption) {
        m_plot->plotLayout()->remove(m_caption);
        m_plot->plotLayout()->simplify();
    }
    for (const auto& [rect, minimum] : m_minimumSizes) {
        rect->setMinimumSize(minimum);
    }
    for (auto it = m_ticks.rbegin(); it != m_ticks.rend(); ++it) { // a shared one: the first
        it->first->setTickCount(it->second);
    }
    for (const LegendState& was : m_wraps) {
        was.legend->setWrap(was.wrap);
        was.legend->setIconSize(was.iconSize);
        was.legend->setIconTextPadding(was.iconTextPadding);
        was.legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
    }
}

int layoutDpi() {
    const QScreen* screen = QGuiApplication::primaryScreen();
    return screen ? qRound(screen->logicalDotsPerInchY()) : 96;
}

QSize layoutSize(ImageFormat format, const ImageSize& size) {
    if (format == ImageFormat::Png) {
        return {size.width, size.height};
    }
    const double pixelsPerPoint = layoutDpi() / 72.0;
    return {qRound(size.width * pixelsPerPoint), qRound(size.height * pixelsPerPoint)};
}

QByteArray renderPlot(QCustomPlot* plot, const QString& caption, ImageFormat format,
                      const ImageSize& size) {
    const QSize laidOut = layoutSize(format, size);
    const ExportLayout layout(plot, caption, laidOut);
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
        svg.setResolution(layoutDpi()); // width and height in mm: size.width x size.height pt
        svg.setSize(laidOut);
        svg.setViewBox(QRect(QPoint(0, 0), laidOut));
        svg.setTitle(QStringLiteral("ArmTune"));
        // QSvgGenerator writes the description into <desc> as it is: escape it (a torque
        // limit's "|u| <= 0.05" would otherwise make the file malformed XML; issue 19.2).
        svg.setDescription(caption.toHtmlEscaped());
        QCPPainter painter;
        ok = painter.begin(&svg);
        if (ok) {
            plot->toPainter(&painter, laidOut.width(), laidOut.height());
            painter.end();
        }
        break;
    }
    case ImageFormat::Pdf: {
        QPdfWriter pdf(&buffer);
        pdf.setResolution(layoutDpi()); // the text is drawn at the size it was laid out for
        pdf.setPageSize(QPageSize(QSizeF(size.width, size.height), QPageSize::Point));
        pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
        pdf.setCreator(QStringLiteral("ArmTune"));
        pdf.setTitle(caption);
        QCPPainter painter;
        ok = painter.begin(&pdf);
        if (ok) {
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            plot->toPainter(&painter, laidOut.width(), laidOut.height());
            painter.end();
        }
        break;
    }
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

/// The angle the controller measured, held over each sample (thin, dotted).
QCPGraph* addMeasured(QCPAxisRect* rect, const SimulationResult& s, Controller controller) {
    QCustomPlot* plot = rect->parentPlot();
    QCPGraph* g = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    g->setData(QVector<double>(s.time.begin(), s.time.end()),
               QVector<double>(s.measuredAngle.begin(), s.measuredAngle.end()), true);
    g->setLineStyle(QCPGraph::lsStepLeft);
    g->setPen(QPen(controllerColor(controller), 1.0, Qt::DotLine));
    g->setName(QStringLiteral("measured θ (held)"));
    return g;
}

bool plantShown(PlantMode plant, Plant p) {
    return plant == PlantMode::Both || (plant == PlantMode::Linear) == (p == Plant::Linear);
}

/// The angle of `controller` in each of `pins` (the evaluation `column` picks) on the plants
/// `plant` shows, widening [lo, hi] to them.
void addPinnedCurves(QCPAxisRect* rect, const std::vector<PinnedFigure>& pins,
                     const std::shared_ptr<const Evaluation> PinnedFigure::*column,
                     Controller controller, PlantMode plant, double& lo, double& hi) {
    QCustomPlot* plot = rect->parentPlot();
    for (const PinnedFigure& pin : pins) {
        const Evaluation* e = (pin.*column).get();
        for (Plant p : kPlants) {
            if (!e || !plantShown(plant, p) || !e->response(controller, p).result.ok()) {
                continue;
            }
            const SimulationResult& s = *e->response(controller, p).result.value;
            QCPGraph* g =
                plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            g->setData(QVector<double>(s.fineTime.begin(), s.fineTime.end()),
                       QVector<double>(s.fineAngle.begin(), s.fineAngle.end()), true);
            g->setPen(pinnedPen(controller, pin.slot,
                                plant == PlantMode::Both && p == Plant::Linear ? 0.8 : 1.3));
            g->setName(pinLegendName(pin.name));
            bool found = false;
            const QCPRange range = g->getValueRange(found);
            if (found) {
                lo = std::min(lo, range.lower);
                hi = std::max(hi, range.upper);
            }
        }
    }
}

/// One panel of the paper's figure: the angle of `controller` on the plants `plant` shows and
/// the setpoint in `rect`, its title in `head`, a row above it, where it hides no curve (issue
/// 11.7); the pins' angles under it. True when it drew a measured angle.
bool addPaperPanel(QCustomPlot* plot, QCPAxisRect* rect, QCPLayoutGrid* head, const Evaluation& e,
                   Controller controller, const QString& title, PlantMode plant,
                   const std::vector<PinnedFigure>& pins,
                   const std::shared_ptr<const Evaluation> PinnedFigure::*column) {
    auto* label = new QCPTextElement(plot, title, QFont(plot->font().family(), 9, QFont::Bold));
    label->setTextFlags(Qt::AlignLeft | Qt::AlignVCenter);
    head->addElement(0, 0, label);
    QCPAxis* x = rect->axis(QCPAxis::atBottom);
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    x->setLabel(QStringLiteral("t (s)"));
    y->setLabel(QStringLiteral("θ (rad)"));
    bool anyMeasured = false;
    double lo = e.input.setpoint, hi = e.input.setpoint;
    addPinnedCurves(rect, pins, column, controller, plant, lo, hi);
    for (Plant p : kPlants) {
        const bool shown = plantShown(plant, p);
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
        QCPGraph* measured = s.measuredAngle.empty() ? nullptr : addMeasured(rect, s, controller);
        anyMeasured = anyMeasured || measured;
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
    const auto [from, to] = paddedRange(lo, hi);
    y->setRange(from, to);
    return anyMeasured;
}

/// The figure's legend, in a row above the panels: the line styles, in black (a line's colour
/// is its panel's controller).
void addFigureLegend(QCustomPlot* plot, QCPAxisRect* rect, PlantMode plant, bool measured,
                     const std::vector<PinnedFigure>& pins) {
    QCPLegend* legend = addLegendRow(plot); // one row, wrapped by ExportLayout
    auto entry = [&](const QString& name, Qt::PenStyle style, double width) {
        QCPGraph* g = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setPen(QPen(colors::reference(), width, style));
        g->setName(name);
        g->addToLegend(legend);
    };
    if (plant != PlantMode::Linear) {
        entry(QStringLiteral("nonlinear arm"), Qt::SolidLine, 1.5);
    }
    if (plant != PlantMode::Nonlinear) {
        entry(QStringLiteral("linear model"),
              plant == PlantMode::Both ? Qt::DashLine : Qt::SolidLine, 1.5);
    }
    entry(QStringLiteral("setpoint"), Qt::DashDotLine, 1.0);
    if (measured) {
        entry(QStringLiteral("measured θ (held)"), Qt::DotLine, 1.0);
    }
    for (const PinnedFigure& pin : pins) {
        QCPGraph* g = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setPen(pinLegendPen(pin.slot));
        g->setName(pinLegendName(pin.name));
        g->addToLegend(legend);
    }
}

} // namespace

std::unique_ptr<QCustomPlot> buildPaperFigure(const Evaluation& disturbed,
                                              const Evaluation& undisturbed, PlantMode plant,
                                              int width, const std::vector<PinnedFigure>& pins) {
    auto plot = std::make_unique<QCustomPlot>();
    plot->setLocale(QLocale::c()); // '.' in the tick labels, whatever the locale (issue 19.1)
    plot->plotLayout()->clear();
    plot->setAutoAddPlottableToLegend(false); // the legend lists only what is added to it
    // One column at the top level, so that the legend's and a caption's rows span the figure.
    auto* grid = new QCPLayoutGrid;
    plot->plotLayout()->addElement(0, 0, grid);
    const struct {
        Controller controller;
        const char* title;
    } rows[] = {{Controller::None, "a- Uncontrolled system"},
                {Controller::Deadbeat, "b- Time-Optimal Control"},
                {Controller::Lqr, "c- Pontryagin's Minimum Principle (LQR)"}};
    const Evaluation* columns[2] = {&undisturbed, &disturbed};
    const std::shared_ptr<const Evaluation> PinnedFigure::*pinColumns[2] = {
        &PinnedFigure::undisturbed, &PinnedFigure::disturbed};
    const char* columnTitles[2] = {"Fig. 3: undisturbed system response",
                                   "Fig. 4: disturbed system response"};
    // A column's width, and a panel title's beside the axis's margin: the titles are broken
    // onto lines that fit (at 600 px the LQR's was cut, issue 19.14).
    const int column = width / 2 - 8;
    constexpr int kTitleIndent = 60; // the title above the plot, not its axis
    QFont titleFont(plot->font().family(), 10, QFont::Bold);
    for (int c = 0; c < 2; ++c) {
        grid->addElement(0, c,
                         new QCPTextElement(
                             plot.get(), wrapText(columnTitles[c], titleFont, column), titleFont));
    }
    const QFont panelFont(plot->font().family(), 9, QFont::Bold);
    auto* group = new QCPMarginGroup(plot.get());
    bool measured = false;
    QCPAxisRect* first = nullptr;
    for (int r = 0; r < 3; ++r) {
        const QString title =
            wrapText(QString::fromUtf8(rows[r].title), panelFont, column - kTitleIndent);
        for (int c = 0; c < 2; ++c) {
            const Evaluation& e = *columns[c];
            auto* head = new QCPLayoutGrid;
            grid->addElement(1 + 2 * r, c, head);
            head->setMargins(QMargins(kTitleIndent, 0, 0, 0));
            auto* rect = new QCPAxisRect(plot.get());
            grid->addElement(2 + 2 * r, c, rect);
            rect->setMarginGroup(QCP::msLeft, group);
            first = first ? first : rect;
            measured = addPaperPanel(plot.get(), rect, head, e, rows[r].controller, title, plant,
                                     pins, pinColumns[c]) ||
                       measured;
        }
        grid->setRowStretchFactor(1 + 2 * r, 0.001);
    }
    grid->setRowStretchFactor(0, 0.001);
    addFigureLegend(plot.get(), first, plant, measured, pins);
    return plot;
}

} // namespace armtune::ui
