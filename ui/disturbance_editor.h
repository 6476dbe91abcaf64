#pragma once

#include "design_input.h"

#include <QWidget>

#include <vector>

class QLabel;
class QTableView;

namespace armtune::ui {

class DisturbanceModel;

/// A table of disturbance events (time, kind with its unit, size, pulse width) with add and
/// remove: the paper's output jumps and, beyond the paper, torque steps and pulses. A model
/// and view: a click on a cell opens its editor with the text selected, so that typing
/// replaces it; Up and Down step a number, Enter applies (one undo step) and keeps the cell
/// open, Tab and Shift+Tab apply and go to the next or previous cell, Escape leaves it. The
/// rows are sorted by time when a time is applied; the row, its current cell and its
/// selection move together. A value out of range is refused in red under the table (the
/// field and its range), the last good one kept.
class DisturbanceEditor : public QWidget {
    Q_OBJECT
public:
    explicit DisturbanceEditor(QWidget* parent = nullptr);

    /// Shows the events of `in` (in time order) and the run they belong to (the setpoint for
    /// the % jumps, the end of the run), without emitting edited().
    void setInput(const DesignInput& in);
    const std::vector<Disturbance>& disturbances() const;
    QTableView* table() const { return m_table; }
    DisturbanceModel* model() const { return m_model; }
    /// Why the last entry was refused, or empty.
    QString message() const;
    /// The note under the table (a % jump of a zero setpoint), or empty.
    QString note() const;

public slots:
    void addEvent();
    void removeSelected();
    void restorePaperEvents();
    /// Changes one event (what editing its row does); the unit follows the kind, and the
    /// values are clamped to their valid ranges.
    void setEvent(int row, const Disturbance& event);

signals:
    void edited(const std::vector<armtune::Disturbance>& events);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    /// Sizes the columns to the table's width: none cut, nothing to scroll sideways to.
    void fitColumns();
    void showNote();
    int m_kindWidth = 0; ///< what the longest kind needs
    DisturbanceModel* m_model = nullptr;
    QTableView* m_table = nullptr;
    QLabel* m_message = nullptr; ///< a refused entry, in red
    QLabel* m_note = nullptr;    ///< % jumps of a zero setpoint
};

} // namespace armtune::ui
