#include "disturbance_editor.h"

#include "parameter_control.h"
#include "validation.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <iterator>
#include <memory>

namespace armtune::ui {

namespace {
enum Column { kTime, kKind, kSize, kWidth, kColumns };

/// The kind and the unit in one choice, so that the table fits a 240 px column (issue 11.12:
/// a unit column of its own cut "Jump" and "Width (s)").
struct KindOption {
    const char* label;
    DisturbanceKind kind;
    DisturbanceUnit unit;
};
const KindOption kKindOptions[] = {
    {QT_TRANSLATE_NOOP("armtune::ui::DisturbanceEditor", "Jump (%)"), DisturbanceKind::OutputJump,
     DisturbanceUnit::FractionOfSetpoint},
    {QT_TRANSLATE_NOOP("armtune::ui::DisturbanceEditor", "Jump (rad)"), DisturbanceKind::OutputJump,
     DisturbanceUnit::Radians},
    {QT_TRANSLATE_NOOP("armtune::ui::DisturbanceEditor", "Step (N m)"), DisturbanceKind::TorqueStep,
     DisturbanceUnit::NewtonMetres},
    {QT_TRANSLATE_NOOP("armtune::ui::DisturbanceEditor", "Pulse (N m)"),
     DisturbanceKind::TorquePulse, DisturbanceUnit::NewtonMetres},
};

int kindOption(const Disturbance& d) {
    for (int i = 0; i < static_cast<int>(std::size(kKindOptions)); ++i) {
        if (kKindOptions[i].kind == d.kind && (d.isTorque() || kKindOptions[i].unit == d.unit)) {
            return i;
        }
    }
    return 0;
}

QComboBox* kindChoice() {
    auto* kind = new QComboBox;
    for (const KindOption& option : kKindOptions) {
        kind->addItem(DisturbanceEditor::tr(option.label));
    }
    kind->setToolTip(DisturbanceEditor::tr(
        "Jump: the angle changes suddenly (the paper's output disturbance), by a percentage of "
        "the setpoint or in rad. Step or pulse: a torque at the joint that the controller does "
        "not know, from the time on or for the width, in N m."));
    return kind;
}

/// The size as shown: percent for a fraction of the setpoint.
double shownSize(const Disturbance& d) {
    return d.unit == DisturbanceUnit::FractionOfSetpoint ? d.size * 100.0 : d.size;
}
} // namespace

DisturbanceEditor::DisturbanceEditor(QWidget* parent) : QWidget(parent) {
    m_table = new QTableWidget(0, kColumns, this);
    m_table->setObjectName("disturbanceTable");
    m_table->setHorizontalHeaderLabels(
        {tr("t (s)"), tr("Kind"), tr("Size"), tr("Width\n(s)")}); // two lines: 240 px
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_table->horizontalHeader()->setMinimumSectionSize(30); // with a vertical scroll bar too
    {
        const std::unique_ptr<QComboBox> measure(kindChoice());
        m_kindWidth = measure->sizeHint().width();
    }
    m_table->installEventFilter(this);
    m_table->horizontalHeaderItem(kWidth)->setToolTip(tr("Length of a torque pulse, s"));
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setToolTip(tr("Events during the simulation. Output jumps move the angle at the "
                           "first sample at or after their time; torques add to the "
                           "controller's torque at the joint over whole sampling intervals."));
    auto* add = new QPushButton(tr("Add"), this);
    add->setObjectName("addDisturbance");
    add->setToolTip(tr("Add an event (an output jump of +10 % one second after the last)"));
    auto* remove = new QPushButton(tr("Remove"), this);
    remove->setObjectName("removeDisturbance");
    remove->setToolTip(tr("Remove the selected events"));
    auto* paper = new QPushButton(tr("The paper's events"), this);
    paper->setToolTip(tr("+10 % at 3 s and +20 % at 6 s, as in the paper's Fig. 4"));
    connect(add, &QPushButton::clicked, this, &DisturbanceEditor::addEvent);
    connect(remove, &QPushButton::clicked, this, &DisturbanceEditor::removeSelected);
    connect(paper, &QPushButton::clicked, this, &DisturbanceEditor::restorePaperEvents);
    // Two rows: the panel fits a 240 px column (issue 11.12).
    auto* buttons = new QGridLayout;
    buttons->addWidget(add, 0, 0);
    buttons->addWidget(remove, 0, 1);
    buttons->addWidget(paper, 1, 0, 1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_table, 1);
    layout->addLayout(buttons);
}

bool DisturbanceEditor::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_table && event->type() == QEvent::Resize) {
        fitColumns();
    }
    return QWidget::eventFilter(watched, event);
}

void DisturbanceEditor::fitColumns() {
    // The kind as wide as its choice, the numbers as their headers; the rest shared by the
    // numbers.
    QHeaderView* header = m_table->horizontalHeader();
    const int numbers[] = {kTime, kSize, kWidth};
    const int kind = m_kindWidth + (m_table->showGrid() ? 1 : 0); // the cell is the rest
    int room = m_table->maximumViewportSize().width() - kind;
    int rows = 0;
    for (int r = 0; r < m_table->rowCount(); ++r) {
        rows += m_table->rowHeight(r);
    }
    if (rows > m_table->maximumViewportSize().height()) {
        room -= m_table->verticalScrollBar()->sizeHint().width(); // many events: it scrolls
    }
    header->resizeSection(kKind, kind);
    for (const int c : numbers) {
        room -= header->sectionSizeHint(c);
    }
    for (int i = 0; i < 3; ++i) {
        const int share = std::max(0, room) / (3 - i);
        header->resizeSection(numbers[i], header->sectionSizeHint(numbers[i]) + share);
        room -= share;
    }
}

void DisturbanceEditor::setDisturbances(const std::vector<Disturbance>& events) {
    if (events == m_events && m_table->rowCount() == static_cast<int>(events.size())) {
        return;
    }
    m_events = events;
    rebuild();
}

void DisturbanceEditor::addEvent() {
    Disturbance d;
    d.time = m_events.empty() ? 1.0 : m_events.back().time + 1.0;
    m_events.push_back(d);
    rebuild();
    emit edited(m_events);
}

void DisturbanceEditor::removeSelected() {
    std::vector<int> rows;
    for (const QModelIndex& i : m_table->selectionModel()->selectedRows()) {
        rows.push_back(i.row());
    }
    if (rows.empty() && m_table->currentRow() >= 0) {
        rows.push_back(m_table->currentRow());
    }
    std::sort(rows.rbegin(), rows.rend());
    for (int r : rows) {
        if (r >= 0 && r < static_cast<int>(m_events.size())) {
            m_events.erase(m_events.begin() + r);
        }
    }
    rebuild();
    emit edited(m_events);
}

void DisturbanceEditor::restorePaperEvents() {
    m_events = DesignInput{}.disturbances;
    rebuild();
    emit edited(m_events);
}

void DisturbanceEditor::setEvent(int row, const Disturbance& event) {
    if (row < 0 || row >= static_cast<int>(m_events.size())) {
        return;
    }
    Disturbance d = event;
    // Keep the unit consistent with the kind.
    if (d.isTorque()) {
        d.unit = DisturbanceUnit::NewtonMetres;
    } else if (d.unit == DisturbanceUnit::NewtonMetres) {
        d.unit = DisturbanceUnit::FractionOfSetpoint;
    }
    const FieldRange range = d.unit == DisturbanceUnit::FractionOfSetpoint
                                 ? limits::kDisturbanceFraction
                             : d.unit == DisturbanceUnit::Radians ? limits::kDisturbanceRadians
                                                                  : limits::kDisturbanceTorque;
    d.size = std::clamp(d.size, range.min, range.max);
    d.time = std::clamp(d.time, limits::kDisturbanceTime.min, limits::kDisturbanceTime.max);
    d.width = std::clamp(d.width, limits::kPulseWidth.min, limits::kPulseWidth.max);
    if (d == m_events[static_cast<std::size_t>(row)]) {
        return;
    }
    m_events[static_cast<std::size_t>(row)] = d;
    rebuild();
    emit edited(m_events);
}

void DisturbanceEditor::rebuild() {
    const QSignalBlocker block(m_table);
    m_table->setRowCount(static_cast<int>(m_events.size()));
    for (int r = 0; r < static_cast<int>(m_events.size()); ++r) {
        const Disturbance& d = m_events[static_cast<std::size_t>(r)];
        auto* time = new NumberSpinBox;
        time->setRange(limits::kDisturbanceTime.min, limits::kDisturbanceTime.max);
        time->setValue(d.time);
        time->setToolTip(tr("When the event happens, s (0 … 10⁴); one after the end of the run "
                            "is not reached"));
        auto* kind = kindChoice();
        kind->setCurrentIndex(kindOption(d));
        auto* size = new NumberSpinBox;
        const bool fraction = d.unit == DisturbanceUnit::FractionOfSetpoint;
        size->setRange(fraction ? -1000.0 : -1e6, fraction ? 1000.0 : 1e6);
        size->setValue(shownSize(d));
        size->setToolTip(fraction ? tr("Size of the jump in percent of the setpoint (−1000 … 1000)")
                         : d.unit == DisturbanceUnit::Radians
                             ? tr("Size of the jump, rad (−2π … 2π)")
                             : tr("Torque added at the joint, N m (−10⁶ … 10⁶)"));
        auto* width = new NumberSpinBox;
        width->setRange(limits::kPulseWidth.min, limits::kPulseWidth.max);
        width->setValue(d.width);
        width->setEnabled(d.kind == DisturbanceKind::TorquePulse);
        width->setToolTip(tr("Length of a torque pulse, s (10⁻⁶ … 10⁴); pulses only"));
        // No arrows in a cell (the keys still step): the numbers keep the cell's width.
        for (NumberSpinBox* box : {time, size, width}) {
            box->setButtonSymbols(QAbstractSpinBox::NoButtons);
        }
        m_table->setCellWidget(r, kTime, time);
        m_table->setCellWidget(r, kKind, kind);
        m_table->setCellWidget(r, kSize, size);
        m_table->setCellWidget(r, kWidth, width);

        auto current = [this, r] { return m_events[static_cast<std::size_t>(r)]; };
        connect(time, &QDoubleSpinBox::valueChanged, this, [this, r, current](double v) {
            Disturbance e = current();
            e.time = v;
            setEvent(r, e);
        });
        connect(kind, &QComboBox::currentIndexChanged, this, [this, r, current](int i) {
            Disturbance e = current();
            const KindOption& option = kKindOptions[i];
            if (option.unit != e.unit) { // a sensible size in the new unit
                e.size = option.unit == DisturbanceUnit::FractionOfSetpoint ? 0.1
                         : option.unit == DisturbanceUnit::Radians          ? 0.05
                                                                            : 0.01;
            }
            e.kind = option.kind;
            e.unit = option.unit;
            setEvent(r, e);
        });
        connect(size, &QDoubleSpinBox::valueChanged, this, [this, r, current](double v) {
            Disturbance e = current();
            e.size = e.unit == DisturbanceUnit::FractionOfSetpoint ? v / 100.0 : v;
            setEvent(r, e);
        });
        connect(width, &QDoubleSpinBox::valueChanged, this, [this, r, current](double v) {
            Disturbance e = current();
            e.width = v;
            setEvent(r, e);
        });
    }
    fitColumns(); // a row more may bring the vertical scroll bar
}

} // namespace armtune::ui
