#pragma once

#include "evaluation.h"

#include <QWidget>

class QLabel;
class QTableWidget;

namespace armtune::ui {

/// For each controller: K1, K2, feed-forward, closed-loop poles, the metrics of its response
/// on the chosen plant, and its diagnostics (the deadbeat's controllability, the DARE
/// residual). A controller that could not be designed shows its message instead.
class GainsPanel : public QWidget {
    Q_OBJECT
public:
    explicit GainsPanel(QWidget* parent = nullptr);

    void setEvaluation(const Evaluation& evaluation, Plant metricsPlant);

    /// The text of a cell; row keys: "K1", "K2", "feed-forward", "pole 1", "pole 2",
    /// "settling", "rise", "overshoot", "steady-state error", "peak |u|", "cost J",
    /// "recovery", "diagnostic".
    QString cell(const QString& row, Controller c) const;
    /// The error shown for a controller (empty when it was designed).
    QString error(Controller c) const;
    QTableWidget* table() const { return m_table; }
    /// The warnings shown under the table (Evaluation::warnings()), one a line.
    QStringList warnings() const;

private:
    QTableWidget* m_table = nullptr;
    QLabel* m_plantLabel = nullptr;
    QLabel* m_errors = nullptr;
    QLabel* m_warnings = nullptr;
    QStringList m_rowKeys;
    std::array<QString, 4> m_error;
};

} // namespace armtune::ui
