#pragma once

#include "evaluation.h"

#include <QWidget>

class QCustomPlot;
class QCPGraph;

namespace armtune::ui {

/// The z-plane: the unit circle and both controllers' closed-loop poles, at equal scale.
class PolePlot : public QWidget {
    Q_OBJECT
public:
    explicit PolePlot(QWidget* parent = nullptr);
    void setEvaluation(const Evaluation& evaluation);
    QCustomPlot* plot() const { return m_plot; }
    /// The poles drawn for a controller (empty when it has none).
    QVector<QPointF> poles(Controller c) const;

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void keepAspect();
    QCustomPlot* m_plot = nullptr;
    QCPGraph* m_deadbeat = nullptr;
    QCPGraph* m_lqr = nullptr;
};

} // namespace armtune::ui
