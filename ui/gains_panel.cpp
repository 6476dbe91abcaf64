#include "gains_panel.h"

#include "colors.h"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QStyle>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

namespace armtune::ui {

namespace {
QLabel* messageLabel(const char* name, const QColor& color, QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setObjectName(QString::fromLatin1(name));
    label->setWordWrap(true);
    label->setStyleSheet(colors::textStyle(color));
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->hide();
    return label;
}
} // namespace

GainsPanel::GainsPanel(QWidget* parent) : QWidget(parent) {
    m_model = new GainsModel(this);
    m_table = new QTableView(this);
    m_table->setObjectName("gainsTable");
    m_table->setModel(m_model);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Sized to the contents once per evaluation, by resizeColumns() (ResizeToContents would
    // re-measure on every cell change).
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_table->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
    m_table->setWordWrap(false);
    m_table->setToolTip(tr("Gains of u = u_ff − K1 θ − K2 ω and the metrics of each response"));

    m_plantLabel = new QLabel(this);
    m_errors = messageLabel("controllerErrors", colors::error(), this);
    m_warnings = messageLabel("designWarnings", colors::warning(), this);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_plantLabel);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_errors);
    layout->addWidget(m_warnings);
}

void GainsPanel::setControllerVisible(Controller c, bool visible) {
    m_table->setColumnHidden(GainsModel::column(c), !visible);
}

QString GainsPanel::tableText() const {
    // The selection's rows and columns, or every shown one; a header row and the row labels.
    std::set<int> rows, columns;
    for (const QModelIndex& index : m_table->selectionModel()->selectedIndexes()) {
        rows.insert(index.row());
        columns.insert(index.column());
    }
    if (rows.empty()) {
        for (int r = 0; r < m_model->rowCount(); ++r) {
            rows.insert(r);
        }
        for (int c = 0; c < m_model->columnCount(); ++c) {
            columns.insert(c);
        }
    }
    auto clean = [](QString text) { // a cell on one line, without a tab of its own
        return text.replace(QLatin1Char('\t'), QLatin1Char(' '))
            .replace(QLatin1Char('\n'), QLatin1Char(' '));
    };
    QString text;
    for (const int c : columns) {
        if (!m_table->isColumnHidden(c)) {
            text += QLatin1Char('\t') + clean(m_model->headerData(c, Qt::Horizontal).toString());
        }
    }
    text += QLatin1Char('\n');
    for (const int r : rows) {
        if (m_table->isRowHidden(r)) {
            continue;
        }
        text += clean(m_model->headerData(r, Qt::Vertical).toString());
        for (const int c : columns) {
            if (!m_table->isColumnHidden(c)) {
                text += QLatin1Char('\t') + clean(m_model->index(r, c).data().toString());
            }
        }
        text += QLatin1Char('\n');
    }
    return text;
}

void GainsPanel::setEvaluation(const Evaluation& e, Plant metricsPlant) {
    m_plantLabel->setText(tr("Metrics of the responses on the %1.").arg(plantName(metricsPlant)));
    m_model->setEvaluation(e, metricsPlant);
    resizeColumns();
    showMessages(e);
}

void GainsPanel::resizeColumns() {
    // What QTableView::resizeColumnToContents() does, but that measures every cell of the
    // column (a text layout each, most of the time of an update); here only the cells whose
    // text changed are measured again.
    m_table->ensurePolished();
    if (m_table->font() != m_measuredFont || m_table->style() != m_measuredStyle) {
        m_measuredFont = m_table->font();
        m_measuredStyle = m_table->style();
        m_measured = {};
    }
    QHeaderView* header = m_table->horizontalHeader();
    const int grid = m_table->showGrid() ? 1 : 0; // as QTableView::sizeHintForColumn()
    for (int c = 0; c < GainsModel::kColumnCount; ++c) {
        int content = 0;
        for (int r = 0; r < GainsModel::kRowCount; ++r) {
            MeasuredCell& measured = m_measured[r * GainsModel::kColumnCount + c];
            const QString& text = m_model->cell(r, c).text;
            if (measured.width < 0 || measured.text != text) {
                measured.text = text;
                measured.width = m_table->sizeHintForIndex(m_model->index(r, c)).width();
            }
            content = std::max(content, measured.width);
        }
        header->resizeSection(c, std::max(content + grid, header->sectionSizeHint(c)));
    }
}

void GainsPanel::showMessages(const Evaluation& e) {
    const Design& d = e.design;
    m_error = {};
    m_error[static_cast<int>(Controller::Deadbeat)] = QString::fromStdString(d.deadbeat.error);
    m_error[static_cast<int>(Controller::Lqr)] = QString::fromStdString(d.lqr.error);
    m_error[static_cast<int>(Controller::LqrFinite)] = QString::fromStdString(d.finiteLqr.error);
    QStringList errors;
    for (Controller c : {Controller::Deadbeat, Controller::Lqr, Controller::LqrFinite}) {
        const QString& err = m_error[static_cast<int>(c)];
        if (!err.isEmpty()) {
            errors << QStringLiteral("<b>%1:</b> %2").arg(controllerName(c), err.toHtmlEscaped());
        }
    }
    m_errors->setText(errors.join(QStringLiteral("<br>")));
    m_errors->setVisible(!errors.isEmpty());
    // Results that lose digits, a barely stable loop, a torque limit that cannot hold the arm,
    // a response that diverged: said in words, not only as numbers in the table.
    QStringList warnings;
    for (const std::string& w : e.warnings()) {
        warnings << QStringLiteral("⚠ ") + QString::fromStdString(w).toHtmlEscaped();
    }
    m_warnings->setText(warnings.join(QStringLiteral("<br>")));
    m_warnings->setVisible(!warnings.isEmpty());
}

QStringList GainsPanel::warnings() const {
    return m_warnings->isHidden() ? QStringList()
                                  : m_warnings->text().split(QStringLiteral("<br>"));
}

QString GainsPanel::cell(const QString& row, Controller c) const { return m_model->text(row, c); }

QString GainsPanel::error(Controller c) const { return m_error[static_cast<int>(c)]; }

} // namespace armtune::ui
