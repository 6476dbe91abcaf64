#include "requirements_panel.h"

#include "colors.h"
#include "fields.h"
#include "format.h"
#include "robustness.h"
#include "validation.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QShortcut>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QVBoxLayout>

#include <chrono>
#include <cmath>

namespace armtune::ui {

namespace {

constexpr std::size_t kKinds = EnumNames<RequirementKind>::names.size();

/// The editors of the kind and the unit: a list, applied as soon as a choice is made.
class RequirementDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override {
        if (index.column() != RequirementsModel::kKind) {
            return QStyledItemDelegate::createEditor(parent, option, index);
        }
        auto* box = new QComboBox(parent);
        for (std::size_t k = 0; k < kKinds; ++k) {
            const auto kind = static_cast<RequirementKind>(k);
            box->addItem(QObject::tr(requirementName(kind)) +
                         (kind == RequirementKind::DelayMargin ? QObject::tr(" (s)") : QString()));
        }
        box->addItem(QObject::tr("Delay margin (samples T)"));
        connect(box, &QComboBox::activated, this,
                [this, box] { emit const_cast<RequirementDelegate*>(this)->commitData(box); });
        return box;
    }

    void setEditorData(QWidget* editor, const QModelIndex& index) const override {
        if (auto* box = qobject_cast<QComboBox*>(editor)) {
            box->setCurrentIndex(index.data(Qt::EditRole).toInt());
            return;
        }
        QStyledItemDelegate::setEditorData(editor, index);
    }

    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override {
        if (auto* box = qobject_cast<QComboBox*>(editor)) {
            model->setData(index, box->currentIndex());
            return;
        }
        QStyledItemDelegate::setModelData(editor, model, index);
    }
};

/// The fields the tuner can vary, with their labels.
struct VaryField {
    const char* name;
    const char* label;
    bool weight;
};
constexpr VaryField kVaryFields[] = {
    {"q1", "q1", true}, {"q2", "q2", true}, {"r", "R", true}, {"period", "T", false}};

constexpr Controller kTuned[] = {Controller::Lqr, Controller::Lqi, Controller::Deadbeat};

} // namespace

Requirement typicalRequirement(RequirementKind kind) {
    Requirement r;
    r.kind = kind;
    switch (kind) {
    case RequirementKind::Settling:
    case RequirementKind::Recovery:
        r.bound = 1.0;
        break;
    case RequirementKind::Rise:
        r.bound = 0.5;
        break;
    case RequirementKind::Overshoot:
        r.bound = 5.0;
        break;
    case RequirementKind::SteadyError:
        r.bound = 1e-3;
        break;
    case RequirementKind::PeakTorque:
        r.bound = 0.2;
        break;
    case RequirementKind::GainMargin:
    case RequirementKind::SensitivityPeak:
        r.bound = 2.0;
        break;
    case RequirementKind::PhaseMargin:
        r.bound = 45.0;
        break;
    case RequirementKind::DelayMargin:
        r.bound = 0.5;
        r.inSamples = true;
        break;
    }
    return r;
}

RequirementsModel::RequirementsModel(QObject* parent) : QAbstractTableModel(parent) {}

void RequirementsModel::setRequirements(const std::vector<Requirement>& list) {
    if (list == m_list) {
        return;
    }
    if (list.size() != m_list.size()) {
        beginResetModel();
        m_list = list;
        endResetModel();
        return;
    }
    m_list = list;
    emit dataChanged(index(0, 0), index(rowCount() - 1, kColumns - 1));
}

int RequirementsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_list.size());
}

int RequirementsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumns;
}

QVariant RequirementsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return QVariant();
    }
    const Requirement& r = m_list[static_cast<std::size_t>(index.row())];
    switch (index.column()) {
    case kOn:
        return role == Qt::CheckStateRole ? QVariant(r.enabled ? Qt::Checked : Qt::Unchecked)
               : role == Qt::ToolTipRole  ? tr("Checked and drawn while on")
                                          : QVariant();
    case kKind:
        if (role == Qt::DisplayRole) { // short, the tab is 240 px wide; the list says it all
            // As the gains table's rows name them (GM, PM, DM: the margins).
            return QString::fromUtf8(requirementShortName(r.kind)) +
                   (isUpperBound(r.kind) ? " ≤" : " ≥");
        }
        if (role == Qt::EditRole) {
            return r.inSamples ? kDelayInSamples : static_cast<int>(r.kind);
        }
        if (role == Qt::ToolTipRole) {
            return tr(requirementName(r.kind)) + ": " +
                   QString::fromStdString(requirementExpression(r));
        }
        return QVariant();
    case kBound: {
        const QString unit = QString::fromUtf8(requirementUnit(r));
        if (role == Qt::DisplayRole) {
            return formatValue(r.bound, 6) + (unit.isEmpty() ? QString() : " " + unit);
        }
        if (role == Qt::EditRole) {
            return formatValue(r.bound, 6);
        }
        if (role == Qt::ToolTipRole) {
            return unit == "T" ? tr("In sampling periods T") : tr("Type a number");
        }
        return QVariant();
    }
    case kRobust:
        return role == Qt::CheckStateRole ? QVariant(r.robust ? Qt::Checked : Qt::Unchecked)
               : role == Qt::ToolTipRole
                   ? tr("Must hold on every arm of the box set on the Real arm tab; the worst "
                        "counts")
                   : QVariant();
    default:
        return QVariant();
    }
}

QVariant RequirementsModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
    case kOn:
        return tr("On");
    case kKind:
        return tr("Kind");
    case kBound:
        return tr("Bound");
    case kRobust:
        return tr("Robust");
    default:
        return QVariant();
    }
}

Qt::ItemFlags RequirementsModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) {
        return Qt::NoItemFlags;
    }
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    switch (index.column()) {
    case kOn:
    case kRobust:
        return f | Qt::ItemIsUserCheckable;
    default:
        return f | Qt::ItemIsEditable;
    }
}

bool RequirementsModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.row() >= rowCount()) {
        return false;
    }
    std::vector<Requirement> list = m_list;
    Requirement& r = list[static_cast<std::size_t>(index.row())];
    switch (index.column()) {
    case kOn:
    case kRobust:
        if (role != Qt::CheckStateRole) {
            return false;
        }
        (index.column() == kOn ? r.enabled : r.robust) =
            value.toInt() == static_cast<int>(Qt::Checked);
        break;
    case kKind: {
        const int k = value.toInt();
        if (k < 0 || k > kDelayInSamples || k == data(index, Qt::EditRole).toInt()) {
            return false;
        }
        const bool samples = k == kDelayInSamples;
        const Requirement typical = typicalRequirement(samples ? RequirementKind::DelayMargin
                                                               : static_cast<RequirementKind>(k));
        r.kind = typical.kind;
        r.bound = typical.bound;
        r.inSamples = typical.inSamples;
        if (r.kind == RequirementKind::DelayMargin && !samples) {
            r.inSamples = false;
            r.bound = 0.05; // s: half a sample of the paper's T
        }
        break;
    }
    case kBound: {
        bool ok = value.typeId() == QMetaType::Double;
        double x = value.toDouble();
        if (!ok) {
            const QString text = value.toString().trimmed();
            x = text.toDouble(&ok);
            if (!ok) {
                x = QLocale().toDouble(text, &ok);
            }
        }
        if (!ok) {
            emit refused(
                tr("%1: '%2' is not a number").arg(tr(requirementName(r.kind)), value.toString()));
            return false;
        }
        r.bound = x;
        if (const std::string problem = requirementProblem(r); !problem.empty()) {
            emit refused(QString::fromStdString(problem));
            return false;
        }
        break;
    }
    default:
        return false;
    }
    if (list == m_list) {
        return true;
    }
    m_list = list;
    emit dataChanged(this->index(index.row(), 0), this->index(index.row(), kColumns - 1));
    emit edited(m_list);
    return true;
}

RequirementsPanel::RequirementsPanel(QWidget* parent) : QWidget(parent) {
    m_pool.setMaxThreadCount(1);
    m_model = new RequirementsModel(this);
    m_table = new QTableView;
    m_table->setObjectName(QStringLiteral("requirementsTable"));
    m_table->setModel(m_model);
    m_table->setItemDelegate(new RequirementDelegate(m_table));
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setEditTriggers(QAbstractItemView::AllEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(RequirementsModel::kBound,
                                                      QHeaderView::Stretch);
    m_table->setWordWrap(false);
    m_add = new QPushButton(tr("Add"));
    m_add->setToolTip(tr("Add a requirement (then choose its kind and bound)"));
    m_remove = new QPushButton(tr("Remove"));
    m_remove->setToolTip(tr("Remove the selected requirements (Delete)"));
    auto* del = new QShortcut(QKeySequence::Delete, m_table);
    del->setContext(Qt::WidgetShortcut);
    connect(del, &QShortcut::activated, this, &RequirementsPanel::removeSelected);

    m_controller = new QComboBox;
    m_controller->setObjectName(QStringLiteral("tuneController"));
    for (Controller c : kTuned) {
        m_controller->addItem(controllerShortName(c));
    }
    m_controller->setToolTip(tr("The controller the tuner designs"));
    m_objective = new QComboBox;
    m_objective->setObjectName(QStringLiteral("tuneObjective"));
    m_objective->addItems({tr("cost J"), tr("settling time"), tr("peak |u|")});
    m_objective->setToolTip(tr("What the tuner minimizes among the designs that meet every "
                               "requirement (J with the starting Q and R)"));
    auto* varyRow = new QHBoxLayout;
    for (const VaryField& v : kVaryFields) {
        auto* box = new QCheckBox(QString::fromUtf8(v.label));
        box->setObjectName(QStringLiteral("vary-") + v.name);
        box->setChecked(v.weight);
        box->setToolTip(v.weight ? tr("Let the tuner vary the weight %1 (log scale, ×10⁻³ to ×10³)")
                                       .arg(QString::fromUtf8(v.label))
                                 : tr("Let the tuner vary the sampling period (T/5 to 2 T)"));
        m_vary.push_back(box);
        varyRow->addWidget(box);
        connect(box, &QCheckBox::toggled, this, &RequirementsPanel::updateButtons);
    }
    varyRow->addStretch(1);
    m_tune = new QPushButton(tr("Tune"));
    m_tune->setObjectName(QStringLiteral("tuneButton"));
    m_tune->setToolTip(tr("Search the varied fields for a design that meets every requirement "
                          "(NLopt: a random search, then a subplex); the result is one undo step"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setToolTip(tr("Stop the tuner; the design stays as it is"));
    m_cancel->setEnabled(false);
    m_applyClosest = new QPushButton(tr("Apply closest"));
    m_applyClosest->setToolTip(tr("Apply the design that came closest, though it misses"));
    m_applyClosest->setVisible(false);
    m_progress = new QProgressBar;
    m_progress->setToolTip(tr("Designs the tuner has evaluated"));
    m_progress->setTextVisible(true);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_message = new QLabel;
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_add);
    buttons->addWidget(m_remove);
    buttons->addStretch(1);
    auto* tuneRow = new QHBoxLayout;
    tuneRow->addWidget(m_controller, 1);
    tuneRow->addWidget(m_objective, 1);
    auto* runRow = new QHBoxLayout; // the bar under the buttons: the tab fits 240 px
    runRow->addWidget(m_tune);
    runRow->addWidget(m_cancel);
    runRow->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_table, 1);
    layout->addLayout(buttons);
    auto* tuneTitle = new QLabel(tr("<b>Tuner</b>: the controller, what it minimizes, the "
                                    "fields it varies"));
    tuneTitle->setWordWrap(true);
    layout->addWidget(tuneTitle);
    layout->addLayout(tuneRow);
    layout->addLayout(varyRow);
    layout->addLayout(runRow);
    layout->addWidget(m_progress);
    layout->addWidget(m_applyClosest);
    layout->addWidget(m_message);

    connect(m_model, &RequirementsModel::edited, this, &RequirementsPanel::edited);
    connect(m_model, &RequirementsModel::refused, this,
            [this](const QString& message) { showMessage(message, true); });
    connect(m_add, &QPushButton::clicked, this, &RequirementsPanel::addRequirement);
    connect(m_remove, &QPushButton::clicked, this, &RequirementsPanel::removeSelected);
    connect(m_tune, &QPushButton::clicked, this, &RequirementsPanel::startTune);
    connect(m_cancel, &QPushButton::clicked, this, &RequirementsPanel::cancelTune);
    connect(m_applyClosest, &QPushButton::clicked, this, &RequirementsPanel::applyClosest);
    connect(m_controller, &QComboBox::currentIndexChanged, this, &RequirementsPanel::updateButtons);
    updateButtons();
}

RequirementsPanel::~RequirementsPanel() {
    cancelTune();
    m_pool.waitForDone();
}

void RequirementsPanel::setInput(const DesignInput& in) {
    m_input = in;
    m_model->setRequirements(in.requirements);
    updateButtons();
}

QCheckBox* RequirementsPanel::varyBox(const QString& name) const {
    for (std::size_t i = 0; i < m_vary.size(); ++i) {
        if (name == QLatin1String(kVaryFields[i].name)) {
            return m_vary[i];
        }
    }
    return nullptr;
}

QString RequirementsPanel::message() const { return m_message->text(); }

void RequirementsPanel::showMessage(const QString& text, bool error) {
    m_message->setStyleSheet(error ? colors::textStyle(colors::error()) : QString());
    m_message->setText(text);
}

void RequirementsPanel::addRequirement() {
    std::vector<Requirement> list = m_model->requirements();
    if (list.size() >= limits::kMaxRequirements) {
        showMessage(tr("At most %1 requirements").arg(limits::kMaxRequirements), true);
        return;
    }
    list.push_back(typicalRequirement(RequirementKind::Settling));
    emit edited(list);
    m_table->setCurrentIndex(
        m_model->index(static_cast<int>(list.size()) - 1, RequirementsModel::kKind));
}

void RequirementsPanel::removeSelected() {
    std::vector<Requirement> list = m_model->requirements();
    std::vector<bool> drop(list.size(), false);
    for (const QModelIndex& i : m_table->selectionModel()->selectedIndexes()) {
        drop[static_cast<std::size_t>(i.row())] = true;
    }
    if (m_table->currentIndex().isValid()) {
        drop[static_cast<std::size_t>(m_table->currentIndex().row())] = true;
    }
    std::vector<Requirement> kept;
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (!drop[i]) {
            kept.push_back(list[i]);
        }
    }
    if (kept.size() != list.size()) {
        emit edited(kept);
    }
}

void RequirementsPanel::updateButtons() {
    const Controller c = kTuned[std::max(0, m_controller->currentIndex())];
    for (std::size_t i = 0; i < m_vary.size(); ++i) {
        m_vary[i]->setEnabled(!m_running && (!kVaryFields[i].weight || c != Controller::Deadbeat));
    }
    bool varied = false;
    for (QCheckBox* box : m_vary) {
        varied = varied || (box->isChecked() && box->isEnabled());
    }
    bool enabled = false;
    for (const Requirement& r : m_input.requirements) {
        enabled = enabled || r.enabled;
    }
    m_tune->setEnabled(!m_running && varied && enabled);
    m_tune->setToolTip(!enabled  ? tr("Add a requirement to tune to")
                       : !varied ? tr("Choose a field to vary")
                                 : tr("Search the varied fields for a design that meets every "
                                      "requirement; the result is one undo step"));
    m_cancel->setEnabled(m_running);
    m_controller->setEnabled(!m_running);
    m_objective->setEnabled(!m_running);
}

void RequirementsPanel::startTune() {
    if (m_running) {
        // The newest request wins: the running tune stops at its next evaluation and this one
        // starts when it has (finished()), on the design as it is then.
        m_restart = true;
        *m_stop = true;
        return;
    }
    TuneSpec spec;
    spec.controller = kTuned[std::max(0, m_controller->currentIndex())];
    spec.objective = static_cast<TuneObjective>(std::max(0, m_objective->currentIndex()));
    spec.plant = Plant::Nonlinear;
    spec.seed = static_cast<std::uint64_t>(m_input.sensor.seed);
    spec.maxSeconds = m_timeBudget;
    QStringList names;
    for (std::size_t i = 0; i < m_vary.size(); ++i) {
        if (m_vary[i]->isChecked() && m_vary[i]->isEnabled()) {
            names << QString::fromUtf8(kVaryFields[i].name);
        }
    }
    try {
        spec.vary = parseTuneVariables(names.join(',').toStdString(), m_input, spec.controller);
    } catch (const std::invalid_argument& e) {
        showMessage(QString::fromUtf8(e.what()), true);
        return;
    }
    m_running = true;
    ++m_runs;
    m_result.reset();
    m_applyClosest->setVisible(false);
    m_stop = std::make_shared<std::atomic<bool>>(false);
    m_progress->setRange(0, spec.globalEvaluations + spec.localEvaluations);
    m_progress->setValue(0);
    showMessage(tr("Tuning…"), false);
    updateButtons();
    m_pool.start([this, input = m_input, spec, stop = m_stop] {
        using Clock = std::chrono::steady_clock;
        auto last = Clock::now();
        std::shared_ptr<const TuneResult> result;
        QString error;
        try {
            result = std::make_shared<const TuneResult>(tune(
                input, spec,
                [&](int done, int budget) {
                    // At most every 40 ms: the window's bar moves at least every 100 ms.
                    if (Clock::now() - last >= std::chrono::milliseconds(40)) {
                        last = Clock::now();
                        m_mailbox.post([this, done, budget] { progressed(done, budget); });
                    }
                },
                stop.get()));
        } catch (const StudyStopped&) {
            error = tr("Tuning canceled; the design is unchanged.");
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        m_mailbox.post([this, result, error, spec] { finished(result, error, spec); });
    });
}

void RequirementsPanel::cancelTune() {
    m_restart = false;
    if (m_stop) {
        *m_stop = true;
    }
}

void RequirementsPanel::progressed(int done, int budget) {
    if (m_running) {
        m_progress->setRange(0, budget);
        m_progress->setValue(done);
    }
}

DesignInput RequirementsPanel::withTunedFields(const TuneResult& result,
                                               const TuneSpec& spec) const {
    DesignInput after = m_input; // the design as it is now: edits made meanwhile are kept
    for (const TuneVariable& v : spec.vary) {
        const FieldSpec& f = *findField(v.key);
        f.set(after, f.get(result.input));
    }
    if (spec.controller == Controller::Lqi) {
        after.controllers.lqi = true;
    }
    clampToLimits(after);
    return after;
}

void RequirementsPanel::finished(std::shared_ptr<const TuneResult> result, QString error,
                                 TuneSpec spec) {
    m_running = false;
    m_stop.reset();
    updateButtons(); // the varied fields' boxes are enabled again: startTune() reads them
    if (m_restart) { // a newer request came in: this result is stale, whatever it is
        m_restart = false;
        startTune();
        return;
    }
    if (!result) {
        m_progress->setValue(0);
        showMessage(error, !error.startsWith(tr("Tuning canceled")));
        return;
    }
    m_progress->setValue(m_progress->maximum());
    m_result = *result;
    m_resultSpec = spec;
    QStringList fields;
    for (const TuneVariable& v : spec.vary) {
        const FieldSpec& f = *findField(v.key);
        fields << QString::fromUtf8(f.uiSymbol) + " = " +
                      QString::fromStdString(fieldText(f, result->input, 4));
    }
    // The search's own note (its time budget reached), after what it found.
    const QString note =
        result->message.empty()
            ? QString()
            : QLatin1Char(' ') + QString::fromStdString(result->message) + QLatin1Char('.');
    if (result->feasible) {
        showMessage(
            tr("Found in %1 evaluations: %2.").arg(result->evaluations).arg(fields.join(", ")) +
                note,
            false);
        emit applyRequested(withTunedFields(*result, spec), tr("tune"));
        return;
    }
    QStringList misses;
    for (const RequirementResult& r : result->results) {
        if (!r.pass) {
            misses << QString::fromStdString(requirementExpression(r.requirement)) + " (" +
                          QString::fromStdString(measureText(r)) + ")";
        }
    }
    showMessage(tr("No design meets every requirement (%1 evaluations). The closest, %2, misses "
                   "%3.")
                        .arg(result->evaluations)
                        .arg(fields.join(", "), misses.join(", ")) +
                    note,
                true);
    m_applyClosest->setVisible(true);
}

void RequirementsPanel::applyClosest() {
    if (m_result && m_resultSpec) {
        emit applyRequested(withTunedFields(*m_result, *m_resultSpec), tr("tune (closest)"));
        m_applyClosest->setVisible(false);
    }
}

} // namespace armtune::ui
