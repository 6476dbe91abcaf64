#pragma once

#include "evaluation.h"

#include <QWidget>

#include <complex>
#include <optional>
#include <vector>

class QCustomPlot;
class QCPAxisRect;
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
    /// The read-out of the poles within a few pixels of `pixel` (a position on the plot), as
    /// hovering there shows it: every controller's pole there, so poles on top
    /// of each other are told apart (issue 11.23); empty when none is near.
    QString polesNear(QPoint pixel) const;
    /// The read-out shown as a tool tip at the pointer (empty when no pole is near it).
    QString readout() const;

protected:
    void resizeEvent(QResizeEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct ShownPole {
        Controller controller;
        int index; ///< 1 or 2
        std::complex<double> z;
        QString text; ///< to its accuracy: "0 (double)" for the deadbeat's
    };
    /// Equal scales on both axes; while not panned or zoomed, with the unit circle whole.
    void keepAspect();
    /// keepAspect()'s ranges for the axis rect's size.
    void fitAspect(const QCPAxisRect* rect);
    void showReadout();
    QCustomPlot* m_plot = nullptr;
    bool m_fitted = true; ///< not panned or zoomed since the start or a double-click
    QString m_readout;
    std::vector<ShownPole> m_shown;
    std::optional<QPoint> m_hover; ///< the pointer on the plot, if it is there
    QCPGraph* m_deadbeat = nullptr;
    QCPGraph* m_lqr = nullptr;
};

} // namespace armtune::ui
