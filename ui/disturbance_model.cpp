#include "disturbance_model.h"

#include "colors.h"
#include "disturbance_grid.h"
#include "simulation.h"

#include <QColor>
#include <QLocale>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>

namespace armtune::ui {

namespace {

/// The kind and the unit in one choice, so that the table fits a 240 px column (issue 11.12:
/// a unit column of its own cut "Jump" and "Width (s)").
struct KindOption {
    const char* label;
    DisturbanceKind kind;
    DisturbanceUnit unit;
};
const KindOption kKindOptions[] = {
    {QT_TRANSLATE_NOOP("armtune::ui::DisturbanceModel", "Jump (%)"), DisturbanceKind::OutputJump,
     DisturbanceUnit::FractionOfSetpoint},
    {QT_TRANSLATE_NOOP("armtune::ui::DisturbanceModel", "Jump (rad)"), DisturbanceKind::OutputJump,
     DisturbanceUnit::Radians},
    {QT_TRANSLATE_NOOP("armtune::ui::DisturbanceModel", "Step (N m)"), DisturbanceKind::TorqueStep,
     DisturbanceUnit::NewtonMetres},
    {QT_TRANSLATE_NOOP("armtune::ui::DisturbanceModel", "Pulse (N m)"),
     DisturbanceKind::TorquePulse, DisturbanceUnit::NewtonMetres},
};
constexpr int kOptionCount = static_cast<int>(std::size(kKindOptions));

bool isPercent(const Disturbance& d) { return d.unit == DisturbanceUnit::FractionOfSetpoint; }

/// The size as shown: percent for a fraction of the setpoint.
double shownSize(const Disturbance& d) { return isPercent(d) ? d.size * 100.0 : d.size; }

/// The valid range of the size as shown.
FieldRange sizeRange(DisturbanceUnit unit) {
    switch (unit) {
    case DisturbanceUnit::FractionOfSetpoint:
        return {limits::kDisturbanceFraction.min * 100.0, limits::kDisturbanceFraction.max * 100.0,
                "%"};
    case DisturbanceUnit::Radians:
        return limits::kDisturbanceRadians;
    case DisturbanceUnit::NewtonMetres:
        break;
    }
    return limits::kDisturbanceTorque;
}

std::vector<Disturbance> sortedByTime(std::vector<Disturbance> events) {
    std::stable_sort(events.begin(), events.end(),
                     [](const Disturbance& a, const Disturbance& b) { return a.time < b.time; });
    return events;
}

} // namespace

QString cellNumber(double value) { return QLocale::c().toString(value, 'g', 10); }

DisturbanceModel::DisturbanceModel(QObject* parent) : QAbstractTableModel(parent) {
    m_context.disturbances.clear();
}

QStringList DisturbanceModel::kindLabels() {
    QStringList labels;
    for (const KindOption& option : kKindOptions) {
        labels << tr(option.label);
    }
    return labels;
}

int DisturbanceModel::kindOption(const Disturbance& d) {
    for (int i = 0; i < kOptionCount; ++i) {
        if (kKindOptions[i].kind == d.kind && (d.isTorque() || kKindOptions[i].unit == d.unit)) {
            return i;
        }
    }
    return 0;
}

int DisturbanceModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_events.size());
}

int DisturbanceModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

FieldRange DisturbanceModel::range(const QModelIndex& index) const {
    switch (index.column()) {
    case Time:
        return limits::kDisturbanceTime;
    case Size:
        return sizeRange(m_events.at(static_cast<std::size_t>(index.row())).unit);
    default:
        break;
    }
    return limits::kPulseWidth;
}

QString DisturbanceModel::fieldName(const QModelIndex& index) const {
    switch (index.column()) {
    case Time:
        return tr("time t (s)");
    case Kind:
        return tr("kind");
    case Size:
        return tr("size (%1)").arg(QString::fromUtf8(range(index).unit));
    default:
        break;
    }
    return tr("width (s)");
}

double DisturbanceModel::runEnd() const { return simulatedSpan(m_context); }

bool DisturbanceModel::isReached(int row) const {
    return row >= 0 && row < static_cast<int>(m_reached.size()) &&
           m_reached[static_cast<std::size_t>(row)];
}

bool DisturbanceModel::hasZeroPercentJumps() const {
    return m_context.setpoint == 0.0 &&
           std::any_of(m_events.begin(), m_events.end(),
                       [](const Disturbance& d) { return !d.isTorque() && isPercent(d); });
}

QVariant DisturbanceModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const Disturbance& d = m_events[static_cast<std::size_t>(index.row())];
    const bool reached = isReached(index.row());
    const bool zeroPercent = !d.isTorque() && isPercent(d) && m_context.setpoint == 0.0;
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case Time:
            return cellNumber(d.time);
        case Kind:
            return kindLabels().value(kindOption(d));
        case Size:
            return cellNumber(shownSize(d));
        default:
            return d.hasWidth() ? cellNumber(d.width) : QStringLiteral("–");
        }
    case Qt::EditRole:
        switch (index.column()) {
        case Time:
            return d.time;
        case Kind:
            return kindOption(d);
        case Size:
            return shownSize(d);
        default:
            return d.width;
        }
    case Qt::ForegroundRole:
        if (!reached || (zeroPercent && index.column() == Size)) {
            return QColor(colors::guide());
        }
        return {};
    case Qt::ToolTipRole: {
        QString tip;
        switch (index.column()) {
        case Time:
            tip = tr("When the event happens, s (0 … 10⁴)");
            break;
        case Kind:
            tip = tr("Jump: the angle changes suddenly (the paper's output disturbance), by a "
                     "percentage of the setpoint or in rad. Step or pulse: a torque at the joint "
                     "that the controller does not know, from the time on or for the width, in "
                     "N m. Changing % to rad keeps the jump (20 % of 0.5 rad is 0.1 rad).");
            break;
        case Size:
            tip = isPercent(d)   ? tr("Size of the jump in percent of the setpoint θr "
                                        "(−1000 … 1000)")
                  : d.isTorque() ? tr("Torque added at the joint, N m (−10⁶ … 10⁶)")
                                 : tr("Size of the jump, rad (−2π … 2π)");
            if (zeroPercent) {
                tip += tr(". A percentage of θr = 0 is 0 rad: this jump does nothing; choose "
                          "Jump (rad)");
            }
            break;
        default:
            tip = d.hasWidth() ? tr("Length of the torque pulse, s (10⁻⁶ … 10⁴)")
                               : tr("Only a torque pulse has a width");
            break;
        }
        if (!reached) {
            tip = tr("After the end of the run (T_end = %1 s): not reached. ")
                      .arg(cellNumber(runEnd())) +
                  tip;
        }
        return tip;
    }
    default:
        break;
    }
    return {};
}

QVariant DisturbanceModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    if (role == Qt::DisplayRole) {
        switch (section) {
        case Time:
            return tr("t (s)");
        case Kind:
            return tr("Kind");
        case Size:
            return tr("Size");
        default:
            return tr("Width\n(s)"); // two lines: 240 px
        }
    }
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Time:
            return tr("When the event happens, s; the rows are kept in time order");
        case Kind:
            return tr("What the event does, with the unit of its size");
        case Size:
            return tr("In the unit of the kind");
        default:
            return tr("Length of a torque pulse, s");
        }
    }
    return {};
}

Qt::ItemFlags DisturbanceModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) {
        return Qt::NoItemFlags;
    }
    Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
    if (index.column() != Width || m_events[static_cast<std::size_t>(index.row())].hasWidth()) {
        f |= Qt::ItemIsEditable;
    }
    return f;
}

bool DisturbanceModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount() ||
        !(flags(index) & Qt::ItemIsEditable)) {
        return false;
    }
    return index.column() == Kind ? setKind(index.row(), value.toInt())
                                  : setNumber(index.row(), index.column(), value);
}

QString DisturbanceModel::refuse(int row, int column, const QString& typed) {
    const QModelIndex i = index(row, column);
    const FieldRange r = range(i);
    const QString unit = column == Size ? QString() : QStringLiteral(" s");
    const QString message =
        tr("Event %1, %2: %3 is not valid here (%4 … %5%6): kept %7.")
            .arg(row + 1)
            .arg(fieldName(i), typed, cellNumber(r.min), cellNumber(r.max),
                 column == Size ? QStringLiteral(" ") + QString::fromUtf8(r.unit) : unit,
                 data(i, Qt::DisplayRole).toString());
    emit refused(message);
    return message;
}

bool DisturbanceModel::setNumber(int row, int column, const QVariant& value) {
    double v = 0.0;
    bool ok = false;
    QString typed;
    if (value.typeId() == QMetaType::QString) {
        typed = value.toString().trimmed();
        v = QLocale::c().toDouble(typed, &ok);
    } else {
        v = value.toDouble(&ok);
        typed = cellNumber(v);
    }
    const FieldRange r = range(index(row, column));
    if (!ok || !std::isfinite(v) || v < r.min || v > r.max) {
        refuse(row, column, typed.isEmpty() ? tr("nothing") : typed);
        return false;
    }
    Disturbance d = m_events[static_cast<std::size_t>(row)];
    switch (column) {
    case Time:
        d.time = v;
        break;
    case Size:
        d.size = isPercent(d) ? v / 100.0 : v;
        break;
    default:
        d.width = v;
        break;
    }
    store(row, d);
    return true;
}

bool DisturbanceModel::setKind(int row, int option) {
    if (option < 0 || option >= kOptionCount) {
        return false;
    }
    const Disturbance old = m_events[static_cast<std::size_t>(row)];
    const KindOption& to = kKindOptions[option];
    Disturbance d = old;
    d.kind = to.kind;
    d.unit = to.unit;
    if (to.unit != old.unit) {
        const double setpoint = m_context.setpoint;
        if (!old.isTorque() && !d.isTorque()) {
            // % <-> rad: the same jump in the other unit (20 % of 0.5 rad = 0.1 rad).
            if (to.unit == DisturbanceUnit::Radians) {
                d.size = old.size * setpoint;
            } else if (setpoint != 0.0) {
                d.size = old.size / setpoint;
            } else if (old.size != 0.0) {
                emit refused(tr("Event %1: a jump of %2 rad is no percentage of θr = 0 (any "
                                "percentage of it is 0 rad): kept Jump (rad).")
                                 .arg(row + 1)
                                 .arg(cellNumber(old.size)));
                return false;
            }
            const FieldRange r = sizeRange(d.unit);
            const double shown = shownSize(d);
            if (shown < r.min || shown > r.max) {
                emit refused(tr("Event %1: %2 rad is %3 % of θr = %4 rad, outside the valid "
                                "range (%5 … %6 %): kept Jump (rad).")
                                 .arg(row + 1)
                                 .arg(cellNumber(old.size), cellNumber(shown), cellNumber(setpoint),
                                      cellNumber(r.min), cellNumber(r.max)));
                return false;
            }
        } else {
            // A jump becomes a torque or back: no common unit; a sensible size in the new one.
            d.size = to.unit == DisturbanceUnit::FractionOfSetpoint ? 0.1
                     : to.unit == DisturbanceUnit::Radians          ? 0.05
                                                                    : 0.01;
        }
    }
    store(row, d);
    return true;
}

void DisturbanceModel::store(int row, const Disturbance& d) {
    Disturbance& slot = m_events[static_cast<std::size_t>(row)];
    if (d == slot && d.width == slot.width) {
        return;
    }
    slot = d;
    refreshReach();
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
    sortByTime();
    emit edited(m_events);
}

void DisturbanceModel::sortByTime() {
    std::vector<int> order(m_events.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [this](int a, int b) {
        return m_events[static_cast<std::size_t>(a)].time <
               m_events[static_cast<std::size_t>(b)].time;
    });
    if (std::is_sorted(order.begin(), order.end())) {
        return;
    }
    emit layoutAboutToBeChanged({}, QAbstractItemModel::VerticalSortHint);
    std::vector<int> newRow(order.size());
    std::vector<Disturbance> sorted;
    sorted.reserve(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        newRow[static_cast<std::size_t>(order[i])] = static_cast<int>(i);
        sorted.push_back(m_events[static_cast<std::size_t>(order[i])]);
    }
    m_events = std::move(sorted);
    refreshReach();
    const QModelIndexList from = persistentIndexList();
    QModelIndexList to;
    for (const QModelIndex& i : from) {
        to << index(newRow[static_cast<std::size_t>(i.row())], i.column());
    }
    changePersistentIndexList(from, to);
    emit layoutChanged({}, QAbstractItemModel::VerticalSortHint);
}

void DisturbanceModel::setInput(const DesignInput& in) {
    DesignInput context = in;
    context.disturbances.clear();
    const bool runChanged = context.setpoint != m_context.setpoint ||
                            context.period != m_context.period ||
                            context.simulation.duration != m_context.simulation.duration;
    m_context = context;
    std::vector<Disturbance> events = sortedByTime(in.disturbances);
    if (events.size() != m_events.size()) {
        beginResetModel();
        m_events = std::move(events);
        refreshReach();
        endResetModel();
        return;
    }
    if (events == m_events && !runChanged) {
        return;
    }
    m_events = std::move(events);
    refreshReach();
    if (!m_events.empty()) { // the rows stay: the current cell and the selection too
        emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    }
}

void DisturbanceModel::setEvents(std::vector<Disturbance> events) {
    events = sortedByTime(std::move(events));
    if (events == m_events) {
        return;
    }
    beginResetModel();
    m_events = std::move(events);
    refreshReach();
    endResetModel();
    emit edited(m_events);
}

void DisturbanceModel::refreshReach() {
    DesignInput in = m_context;
    in.disturbances = m_events;
    m_reached.assign(m_events.size(), true);
    if (!(in.period > 0.0) || !std::isfinite(in.simulation.duration)) {
        return;
    }
    const std::size_t n = responseSamples(in);
    DisturbanceGrid grid;
    fillDisturbanceGrid(in, 0, grid); // the samples only: n = 0 fills no long arrays

    for (std::size_t i = 0; i < m_events.size() && i < grid.samples.size(); ++i) {
        m_reached[i] = grid.samples[i] <= n;
    }
}

} // namespace armtune::ui
