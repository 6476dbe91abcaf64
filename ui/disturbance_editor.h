#pragma once

#include "design_input.h"

#include <QWidget>

#include <vector>

class QTableWidget;

namespace armtune::ui {

/// A table of disturbance events (time, kind with its unit, size, pulse width) with add and
/// remove: the paper's output jumps and, beyond the paper, torque steps and pulses.
class DisturbanceEditor : public QWidget {
    Q_OBJECT
public:
    explicit DisturbanceEditor(QWidget* parent = nullptr);

    /// Shows `events` without emitting edited().
    void setDisturbances(const std::vector<Disturbance>& events);
    const std::vector<Disturbance>& disturbances() const { return m_events; }
    QTableWidget* table() const { return m_table; }

public slots:
    void addEvent();
    void removeSelected();
    void restorePaperEvents();
    /// Changes one event (what editing its row does).
    void setEvent(int row, const Disturbance& event);

signals:
    void edited(const std::vector<armtune::Disturbance>& events);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void rebuild();
    /// Sizes the columns to the table's width: none cut, nothing to scroll sideways to.
    void fitColumns();
    int m_kindWidth = 0; ///< what the kind's choice needs
    QTableWidget* m_table = nullptr;
    std::vector<Disturbance> m_events;
};

} // namespace armtune::ui
