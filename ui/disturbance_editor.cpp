#include "disturbance_editor.h"

#include "colors.h"
#include "disturbance_model.h"
#include "gains_panel.h"
#include "parameter_control.h"
#include "validation.h"

#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

namespace armtune::ui {

namespace {

/// What a cell's text leaves of its width: the style's margins on either side.
int cellPadding(const QWidget* widget) {
    const QStyle* style = widget ? widget->style() : QApplication::style();
    return 2 * (style->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, widget) + 1);
}

/// The editors of the cells: the kind's choice, or a number box without arrows (Up and Down
/// step it) whose range is the field's valid range. What is typed goes to the model as text,
/// so that an entry out of range is refused with a message rather than clamped or dropped.
class DisturbanceDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&,
                          const QModelIndex& index) const override {
        if (index.column() == DisturbanceModel::Kind) {
            auto* kind = new QComboBox(parent);
            kind->addItems(DisturbanceModel::kindLabels());
            kind->setToolTip(index.data(Qt::ToolTipRole).toString());
            // A choice from the list applies at once; Up and Down apply with Tab or Enter.
            connect(kind, &QComboBox::activated, this, [this, kind] {
                emit const_cast<DisturbanceDelegate*>(this)->commitData(kind);
            });
            return kind;
        }
        const auto* model = static_cast<const DisturbanceModel*>(index.model());
        const FieldRange range = model->range(index);
        auto* box = new NumberSpinBox(parent);
        box->setButtonSymbols(QAbstractSpinBox::NoButtons); // the numbers keep the cell's width
        box->setFrame(false);
        box->setRange(range.min, range.max);
        box->setAccelerated(false); // Up three times: three steps
        // Steps: 0.1 s, 1 %, 0.01 rad or N m.
        box->setSingleStep(index.column() != DisturbanceModel::Size ? 0.1
                           : std::string(range.unit) == "%"         ? 1.0
                                                                    : 0.01);
        box->setToolTip(index.data(Qt::ToolTipRole).toString());
        return box;
    }

    void updateEditorGeometry(QWidget* editor, const QStyleOptionViewItem& option,
                              const QModelIndex& index) const override {
        QStyledItemDelegate::updateEditorGeometry(editor, option, index);
        if (qobject_cast<QComboBox*>(editor)) {
            // The column is as wide as the kind's text; its open choice may cover the size.
            editor->resize(std::max(editor->width(), editor->sizeHint().width()), editor->height());
        }
    }

    void setEditorData(QWidget* editor, const QModelIndex& index) const override {
        if (auto* kind = qobject_cast<QComboBox*>(editor)) {
            kind->setCurrentIndex(index.data(Qt::EditRole).toInt());
        } else {
            auto* box = static_cast<NumberSpinBox*>(editor);
            box->setValue(index.data(Qt::EditRole).toDouble());
            box->selectAll(); // typing replaces the text
        }
    }

    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override {
        if (auto* kind = qobject_cast<QComboBox*>(editor)) {
            model->setData(index, kind->currentIndex());
            return;
        }
        auto* box = static_cast<NumberSpinBox*>(editor);
        // Enter lets the box fix an entry out of its range up first (back to the held value):
        // what was typed is then the rejected text.
        QString typed = box->takeRejected().trimmed();
        if (typed.isEmpty()) {
            typed = box->cleanText().trimmed();
        }
        const bool taken = typed == box->textFromValue(box->value())
                               ? model->setData(index, box->value()) // stepped: held, unrounded
                               : model->setData(index, typed);
        if (!taken) {
            setEditorData(box, index); // refused: the kept value, to type anew
        }
    }

protected:
    /// Enter applies the cell and keeps it open with its text selected, as a spin box in the
    /// cell did: Up, Down or typing go on from the value applied. Tab moves on, Escape leaves.
    bool eventFilter(QObject* object, QEvent* event) override {
        auto* editor = qobject_cast<QWidget*>(object);
        if (editor && event->type() == QEvent::KeyPress) {
            const int key = static_cast<QKeyEvent*>(event)->key();
            if (key == Qt::Key_Return || key == Qt::Key_Enter) {
                emit commitData(editor);
                if (auto* box = qobject_cast<QAbstractSpinBox*>(editor)) {
                    box->selectAll();
                }
                return true;
            }
        }
        return QStyledItemDelegate::eventFilter(object, event);
    }

    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override {
        QStyledItemDelegate::initStyleOption(option, index);
        if (index.column() != DisturbanceModel::Kind && option->rect.width() > 0) {
            // A number on one line, never broken at its point; with fewer digits if need be.
            option->features &= ~QStyleOptionViewItem::WrapText;
            option->text = fitNumber(option->text, option->fontMetrics,
                                     option->rect.width() - cellPadding(option->widget));
        }
    }
};

} // namespace

DisturbanceEditor::DisturbanceEditor(QWidget* parent) : QWidget(parent) {
    m_model = new DisturbanceModel(this);
    m_table = new QTableView(this);
    m_table->setObjectName("disturbanceTable");
    m_table->setModel(m_model);
    m_table->setItemDelegate(new DisturbanceDelegate(m_table));
    // A click opens the cell's editor, as the spin boxes in the cells did; typing replaces.
    m_table->setEditTriggers(QAbstractItemView::CurrentChanged |
                             QAbstractItemView::SelectedClicked | QAbstractItemView::DoubleClicked |
                             QAbstractItemView::EditKeyPressed | QAbstractItemView::AnyKeyPressed);
    m_table->setTabKeyNavigation(true);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_table->horizontalHeader()->setMinimumSectionSize(30); // with a vertical scroll bar too
    // The kind's column as wide as its longest text: its open choice may be wider.
    for (const QString& label : DisturbanceModel::kindLabels()) {
        m_kindWidth = std::max(m_kindWidth, m_table->fontMetrics().horizontalAdvance(label) +
                                                cellPadding(m_table) + 2);
    }
    m_table->installEventFilter(this);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setToolTip(tr("Events during the simulation. Output jumps move the angle at the "
                           "first sample at or after their time; torques add to the "
                           "controller's torque at the joint over whole sampling intervals. "
                           "Events after the end of the run are grey."));
    m_message = new QLabel(this);
    m_message->setObjectName("disturbanceMessage");
    m_message->setWordWrap(true);
    m_message->setStyleSheet(colors::textStyle(colors::error()));
    m_message->hide();
    m_note = new QLabel(this);
    m_note->setObjectName("disturbanceNote");
    m_note->setWordWrap(true);
    m_note->setStyleSheet(colors::textStyle(colors::warning()));
    m_note->hide();
    connect(m_model, &DisturbanceModel::refused, this, [this](const QString& message) {
        m_message->setText(message);
        m_message->show();
    });
    connect(m_model, &DisturbanceModel::edited, this,
            [this](const std::vector<Disturbance>& events) {
                m_message->hide();
                showNote();
                emit edited(events);
            });
    connect(m_model, &QAbstractItemModel::modelReset, this, &DisturbanceEditor::fitColumns);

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
    layout->addWidget(m_message);
    layout->addWidget(m_note);
    layout->addLayout(buttons);
}

bool DisturbanceEditor::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_table && event->type() == QEvent::Resize) {
        fitColumns();
    }
    return QWidget::eventFilter(watched, event);
}

void DisturbanceEditor::fitColumns() {
    // The kind as wide as its text, the numbers as their headers; the rest shared by the
    // numbers.
    QHeaderView* header = m_table->horizontalHeader();
    const int numbers[] = {DisturbanceModel::Time, DisturbanceModel::Size, DisturbanceModel::Width};
    const int kind = m_kindWidth + (m_table->showGrid() ? 1 : 0); // the cell is the rest
    int room = m_table->maximumViewportSize().width() - kind;
    int rows = 0;
    for (int r = 0; r < m_model->rowCount(); ++r) {
        rows += m_table->rowHeight(r);
    }
    if (rows > m_table->maximumViewportSize().height()) {
        room -= m_table->verticalScrollBar()->sizeHint().width(); // many events: it scrolls
    }
    header->resizeSection(DisturbanceModel::Kind, kind);
    for (const int c : numbers) {
        room -= header->sectionSizeHint(c);
    }
    for (int i = 0; i < 3; ++i) {
        const int share = std::max(0, room) / (3 - i);
        header->resizeSection(numbers[i], header->sectionSizeHint(numbers[i]) + share);
        room -= share;
    }
}

void DisturbanceEditor::setInput(const DesignInput& in) {
    m_model->setInput(in);
    showNote();
}

const std::vector<Disturbance>& DisturbanceEditor::disturbances() const {
    return m_model->events();
}

QString DisturbanceEditor::message() const {
    return m_message->isHidden() ? QString() : m_message->text();
}

QString DisturbanceEditor::note() const { return m_note->isHidden() ? QString() : m_note->text(); }

void DisturbanceEditor::showNote() {
    m_note->setVisible(m_model->hasZeroPercentJumps());
    m_note->setText(tr("θr = 0: a jump in % of it is 0 rad and does nothing; choose Jump (rad)."));
}

void DisturbanceEditor::addEvent() {
    std::vector<Disturbance> events = m_model->events();
    Disturbance d;
    d.time = events.empty() ? 1.0 : events.back().time + 1.0;
    events.push_back(d);
    m_model->setEvents(events);
}

void DisturbanceEditor::removeSelected() {
    std::vector<int> rows;
    for (const QModelIndex& i : m_table->selectionModel()->selectedRows()) {
        rows.push_back(i.row());
    }
    if (rows.empty() && m_table->currentIndex().isValid()) {
        rows.push_back(m_table->currentIndex().row());
    }
    std::vector<Disturbance> events = m_model->events();
    std::sort(rows.rbegin(), rows.rend());
    for (int r : rows) {
        if (r >= 0 && r < static_cast<int>(events.size())) {
            events.erase(events.begin() + r);
        }
    }
    m_model->setEvents(events);
}

void DisturbanceEditor::restorePaperEvents() { m_model->setEvents(DesignInput{}.disturbances); }

void DisturbanceEditor::setEvent(int row, const Disturbance& event) {
    std::vector<Disturbance> events = m_model->events();
    if (row < 0 || row >= static_cast<int>(events.size())) {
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
    events[static_cast<std::size_t>(row)] = d;
    m_model->setEvents(events);
}

} // namespace armtune::ui
