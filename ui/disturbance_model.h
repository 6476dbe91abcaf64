#pragma once

#include "design_input.h"
#include "validation.h"

#include <QAbstractTableModel>

#include <vector>

namespace armtune::ui {

/// The disturbance events as a table: the time (s), the kind with its unit ("Jump (%)", "Jump
/// (rad)", "Step (N m)", "Pulse (N m)"), the size in that unit (percent for a fraction of the
/// setpoint) and a pulse's width (s). The rows are in time order: a committed time that
/// passes another event's moves its row, and the view's current cell and selection move with
/// it (persistent indexes). A value out of its valid range is refused (refused() says why,
/// naming the field and the range) and the last good value kept. An event after the end of
/// the run is greyed with a tool tip saying so, and so is a jump in % of a zero setpoint
/// (which is 0 rad).
class DisturbanceModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Time, Kind, Size, Width, ColumnCount };

    explicit DisturbanceModel(QObject* parent = nullptr);

    /// The labels of the kind's choice, in the order of the Kind column's edit value.
    static QStringList kindLabels();
    /// The choice (index into kindLabels()) that describes `d`.
    static int kindOption(const Disturbance& d);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    /// Edit role: a number (or its text, "1e-3") in the shown unit for Time, Size and Width,
    /// the choice's index for Kind. Emits edited() once when the events change, refused() and
    /// returns false for a value outside the field's range (nothing changes).
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    /// Shows the events of `in` (in time order) and the run they belong to (setpoint, period,
    /// duration), without emitting edited().
    void setInput(const DesignInput& in);
    /// Replaces the events (sorted by time) and emits edited() when they changed.
    void setEvents(std::vector<Disturbance> events);
    const std::vector<Disturbance>& events() const { return m_events; }
    /// True when the run reaches the event of `row` (its sample is within the simulated span).
    bool isReached(int row) const;
    /// The end of the run, n T in s.
    double runEnd() const;
    /// The valid range of a number cell, in the unit it shows (% for a fraction).
    FieldRange range(const QModelIndex& index) const;
    /// "Size (rad)", "t (s)": the field a message names.
    QString fieldName(const QModelIndex& index) const;
    /// True when a jump in % of the setpoint is shown while the setpoint is 0.
    bool hasZeroPercentJumps() const;

signals:
    void edited(const std::vector<armtune::Disturbance>& events);
    void refused(const QString& message);

private:
    bool setNumber(int row, int column, const QVariant& value);
    bool setKind(int row, int option);
    /// Stores `d` at `row` and keeps the rows in time order.
    void store(int row, const Disturbance& d);
    /// Puts the rows in time order (stable), moving the persistent indexes with them.
    void sortByTime();
    void refreshReach();
    QString refuse(int row, int column, const QString& typed);

    std::vector<Disturbance> m_events;
    std::vector<bool> m_reached;
    DesignInput m_context; ///< the run (its disturbances are not used)
};

/// The number as a cell shows it: up to ten significant digits, the shortest form.
QString cellNumber(double value);

} // namespace armtune::ui
