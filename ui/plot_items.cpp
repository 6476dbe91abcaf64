#include "plot_items.h"

#include <qcustomplot.h>

namespace armtune::ui {

QCPLegend* addLegendRow(QCustomPlot* plot) {
    auto* legend = new QCPLegend;
    plot->plotLayout()->insertRow(0);
    plot->plotLayout()->addElement(0, 0, legend);
    plot->plotLayout()->setRowStretchFactor(0, 0.001);
    legend->setLayer(QStringLiteral("legend"));
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setBorderPen(Qt::NoPen);
    legend->setFont(QFont(plot->font().family(), 8));
    legend->setMargins(QMargins(4, 2, 4, 0));
    return legend;
}

QCPItemStraightLine* addStraightLine(QCustomPlot* plot, QCPAxisRect* rect, const QPen& pen) {
    auto* line = new QCPItemStraightLine(plot);
    line->setClipAxisRect(rect);
    line->point1->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    line->point2->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    line->setPen(pen);
    return line;
}

} // namespace armtune::ui
