#include "gains_panel.h"

#include "colors.h"

#include <QEvent>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QScrollBar>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>
#include <vector>

namespace armtune::ui {

namespace {
/// What a cell adds to its text's width: QStyledItemDelegate's margin on each side.
int cellPadding(const QWidget* view) {
    return 2 * (view->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, view) + 1);
}

/// The number `text` with `digits` significant digits, or a null string when it is not one.
QString withDigits(const QString& text, int digits) {
    bool ok = false;
    const double v = QLocale::c().toDouble(text, &ok);
    return ok ? QLocale::c().toString(v, 'g', digits) : QString();
}

/// The fewest digits a number is cut to when its column is narrow.
constexpr int kLeastDigits = 5;
/// Pixels a text laid out takes beyond its advance (rounding): a measured width's margin.
constexpr int kSlack = 2;

/// True when `shorter` reads as a round value (0, ±1) that `text` is not: a pole at
/// 0.999996 must not read "1", on the unit circle (it is stable).
bool roundsToLandmark(const QString& text, const QString& shorter) {
    const double v = QLocale::c().toDouble(text), s = QLocale::c().toDouble(shorter);
    return v != s && (s == 0.0 || std::abs(s) == 1.0);
}

/// Widths for columns of `levels` (each column's least, numbers whole, nothing wrapped) in
/// `room`: level by level, every column raised towards the next level in proportion to what
/// it lacks, and what is left after the last shared evenly.
void distribute(const std::vector<std::array<int, 3>>& levels, int room, std::vector<int>& widths) {
    const auto n = static_cast<int>(levels.size());
    for (int i = 0; i < n; ++i) {
        widths[static_cast<std::size_t>(i)] = levels[static_cast<std::size_t>(i)][0];
    }
    int left = room - std::accumulate(widths.begin(), widths.end(), 0);
    for (std::size_t level = 1; level < 3 && left > 0; ++level) {
        int lack = 0;
        for (std::size_t i = 0; i < levels.size(); ++i) {
            lack += std::max(0, levels[i][level] - widths[i]);
        }
        if (lack == 0) {
            continue;
        }
        const int given = std::min(left, lack);
        int spent = 0;
        for (std::size_t i = 0; i < levels.size(); ++i) {
            const int want = std::max(0, levels[i][level] - widths[i]);
            const int add = static_cast<int>(static_cast<long long>(given) * want / lack);
            widths[i] += add;
            spent += add;
        }
        left -= spent;
    }
    for (int i = 0; i < n && left > 0; ++i) { // the rest, evenly
        const int add = left / (n - i);
        widths[static_cast<std::size_t>(i)] += add;
        left -= add;
    }
}

/// Shows a number that does not fit its cell with fewer digits, never elided ("0.18538…").
class FittingDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

protected:
    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override {
        QStyledItemDelegate::initStyleOption(option, index);
        if (option->rect.width() > 0 && !withDigits(option->text, 10).isNull()) {
            // Painting a number (a size hint has no width yet): on one line, never broken at
            // its point.
            option->features &= ~QStyleOptionViewItem::WrapText;
            option->text = fitNumber(option->text, option->fontMetrics,
                                     option->rect.width() - cellPadding(option->widget) - kSlack);
        }
    }
};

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

/// `text` when it fits `width` pixels; a number that does not, with fewer digits (down to
/// kLeastDigits, but never to a round 0 or ±1 it is not: then as many as that takes).
QString fitNumber(const QString& text, const QFontMetrics& metrics, int width) {
    if (metrics.horizontalAdvance(text) <= width || withDigits(text, 10).isNull()) {
        return text;
    }
    QString fitted = text;
    for (int digits = 9; digits >= kLeastDigits; --digits) {
        const QString shorter = withDigits(text, digits);
        if (roundsToLandmark(text, shorter)) {
            break; // keep the digits that tell it from the landmark
        }
        fitted = shorter;
        if (metrics.horizontalAdvance(shorter) <= width) {
            break;
        }
    }
    return fitted;
}

GainsPanel::GainsPanel(QWidget* parent) : QWidget(parent) {
    m_toggled.fill(true);
    m_model = new GainsModel(this);
    m_table = new QTableView(this);
    m_table->setObjectName("gainsTable");
    m_table->setModel(m_model);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setItemDelegate(new FittingDelegate(m_table));
    // Sized to the width and the contents by resizeColumns(), once per evaluation and per
    // resize (ResizeToContents would re-measure every cell on every cell change).
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_table->horizontalHeader()->setStretchLastSection(false);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_table->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
    m_table->setWordWrap(true);
    m_table->setTextElideMode(Qt::ElideNone);
    m_table->installEventFilter(this);
    m_table->setToolTip(tr("Gains of u = u_ff − K1 θ − K2 ω and the metrics of each response"));

    m_plantLabel = new QLabel(this);
    m_plantLabel->setWordWrap(true);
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
    m_toggled[static_cast<std::size_t>(c)] = visible;
    showColumns();
    resizeColumns(); // the others share its room
    showWarnings();
}

bool GainsPanel::isColumnShown(Controller c) const {
    return !m_table->isColumnHidden(GainsModel::column(c));
}

void GainsPanel::showColumns() {
    bool extra = false;
    const int extraRow = GainsModel::row(QStringLiteral("extra gains"));
    for (int column = 0; column < m_model->columnCount(); ++column) {
        const int pin = GainsModel::pinOf(column);
        const Controller c = GainsModel::controllerOf(column);
        const auto i = static_cast<std::size_t>(c);
        const bool off =
            pin < 0 ? m_off[i] : controllerOff(m_model->pinnedEvaluation(pin).design, c);
        const bool shown = m_toggled[i] && !off;
        m_table->setColumnHidden(column, !shown);
        const QString& text = m_model->cell(extraRow, column).text;
        extra = extra || (shown && !text.isEmpty() && text != QStringLiteral("–"));
    }
    m_table->setRowHidden(extraRow, !extra); // the paper's laws have none
}

void GainsPanel::setPins(const std::vector<Pin>& pins, Plant metricsPlant) {
    m_model->setPins(pins, metricsPlant);
    // Side by side: each controller's column, then its columns of the pins, in their order.
    QHeaderView* header = m_table->horizontalHeader();
    int visual = 0;
    for (int base = 0; base < GainsModel::kColumnCount; ++base) {
        for (int block = 0; block <= m_model->pinnedCount(); ++block) {
            const int logical = block * GainsModel::kColumnCount + base;
            header->moveSection(header->visualIndex(logical), visual++);
        }
    }
    showColumns();
    resizeColumns();
}

QString GainsPanel::pinnedCell(int pin, const QString& row, Controller c) const {
    return m_model->pinnedText(pin, row, c);
}

bool GainsPanel::isPinnedColumnShown(int pin, Controller c) const {
    return pin >= 0 && pin < m_model->pinnedCount() &&
           !m_table->isColumnHidden(GainsModel::pinnedColumn(pin, c));
}

bool GainsPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_table && event->type() == QEvent::Resize) {
        resizeColumns();
    }
    return QWidget::eventFilter(watched, event);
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
    // In the order shown (a pin's columns stand beside the current design's).
    std::vector<int> shownColumns(columns.begin(), columns.end());
    const QHeaderView* header = m_table->horizontalHeader();
    std::stable_sort(shownColumns.begin(), shownColumns.end(), [header](int a, int b) {
        return header->visualIndex(a) < header->visualIndex(b);
    });
    auto clean = [](QString text) { // a cell on one line, without a tab of its own
        return text.replace(QLatin1Char('\t'), QLatin1Char(' '))
            .replace(QLatin1Char('\n'), QLatin1Char(' '));
    };
    QString text;
    for (const int c : shownColumns) {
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
        for (const int c : shownColumns) {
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
    for (Controller c : kControllers) {
        m_off[static_cast<std::size_t>(c)] = controllerOff(e.design, c);
    }
    showColumns();
    resizeColumns();
    showMessages(e);
}

void GainsPanel::measure() {
    // Only the cells whose text changed are measured again: a text layout each was most of the
    // time of an update when every cell was.
    m_table->ensurePolished();
    const int columns = m_model->columnCount();
    if (m_table->font() != m_measuredFont || m_table->style() != m_measuredStyle ||
        columns != m_measuredColumns) {
        m_measuredFont = m_table->font();
        m_measuredStyle = m_table->style();
        m_measuredColumns = columns;
        m_measured.assign(static_cast<std::size_t>(GainsModel::kRowCount * columns), {});
    }
    const QFontMetrics metrics(m_table->font());
    const int padding = cellPadding(m_table);
    for (int r = 0; r < GainsModel::kRowCount; ++r) {
        for (int c = 0; c < columns; ++c) {
            MeasuredCell& measured = m_measured[static_cast<std::size_t>(r * columns + c)];
            const QString& text = m_model->cell(r, c).text;
            if (measured.width >= 0 && measured.text == text) {
                continue;
            }
            measured.text = text;
            measured.width = metrics.horizontalAdvance(text) + padding + kSlack;
            measured.number = !withDigits(text, kLeastDigits).isNull();
            if (measured.number) { // as fitNumber() shortens it at the least
                measured.least = std::min(measured.width,
                                          metrics.horizontalAdvance(fitNumber(text, metrics, 0)) +
                                              padding + kSlack);
                continue;
            }
            int word = 0;
            for (const QString& w : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
                word = std::max(word, metrics.horizontalAdvance(w));
            }
            measured.least = word + padding + kSlack;
        }
    }
}

void GainsPanel::resizeColumns() {
    measure();
    QHeaderView* header = m_table->horizontalHeader();
    QHeaderView* rows = m_table->verticalHeader();
    const int grid = m_table->showGrid() ? 1 : 0; // as QTableView::sizeHintForColumn()
    // Three widths a column: the least (its header, its longest word, its numbers to
    // kLeastDigits), with its numbers whole, and with no text wrapped.
    std::vector<int> shown;
    std::vector<std::array<int, 3>> levels;
    const int columns = m_measuredColumns;
    for (int c = 0; c < columns; ++c) {
        if (m_table->isColumnHidden(c)) {
            continue;
        }
        const int head = header->sectionSizeHint(c);
        std::array<int, 3> w = {head, head, head};
        for (int r = 0; r < GainsModel::kRowCount; ++r) {
            const MeasuredCell& m = m_measured[static_cast<std::size_t>(r * columns + c)];
            w[0] = std::max(w[0], m.least);
            w[1] = std::max(w[1], m.number ? m.width : m.least);
            w[2] = std::max(w[2], m.width);
        }
        shown.push_back(c);
        levels.push_back({w[0] + grid, w[1] + grid, w[2] + grid});
    }
    if (shown.empty()) {
        return;
    }
    // The wrapped rows' heights, as the delegate will lay them out.
    QStyleOptionViewItem option;
    option.initFrom(m_table);
    option.font = m_table->font();
    option.fontMetrics = QFontMetrics(option.font);
    option.features = QStyleOptionViewItem::WrapText;
    option.widget = m_table;
    const int lineHeight = rows->defaultSectionSize();
    std::vector<int> widths(shown.size());
    int room = m_table->maximumViewportSize().width(); // without the row labels' column
    for (int pass = 0; pass < 2; ++pass) {
        distribute(levels, room, widths);
        for (std::size_t i = 0; i < shown.size(); ++i) {
            header->resizeSection(shown[i], widths[i]);
        }
        int height = 0; // of the rows (the viewport is below the header)
        for (int r = 0; r < GainsModel::kRowCount; ++r) {
            int h = std::max(lineHeight, rows->sectionSizeHint(r));
            for (std::size_t i = 0; i < shown.size(); ++i) {
                const MeasuredCell& m =
                    m_measured[static_cast<std::size_t>(r * columns + shown[i])];
                if (!m.number && m.width > widths[i]) { // wrapped
                    option.rect = QRect(0, 0, widths[i] - grid, lineHeight);
                    const QModelIndex index = m_model->index(r, shown[i]);
                    h = std::max(h, m_table->itemDelegate()->sizeHint(option, index).height() +
                                        lineHeight - option.fontMetrics.height());
                }
            }
            rows->resizeSection(r, h); // a hidden row keeps it for when it is shown
            height += m_table->isRowHidden(r) ? 0 : h;
        }
        // The requirements' rows: one line of cells, a robust one's label on two.
        for (int r = GainsModel::kRowCount; r < m_model->rowCount(); ++r) {
            const int h = std::max(lineHeight, rows->sectionSizeHint(r));
            rows->resizeSection(r, h);
            height += h;
        }
        if (height <= m_table->maximumViewportSize().height()) {
            break; // no vertical scroll bar
        }
        room -= m_table->verticalScrollBar()->sizeHint().width();
    }
}

void GainsPanel::showMessages(const Evaluation& e) {
    const Design& d = e.design;
    QStringList errors;
    for (Controller c : kControllers) {
        QString& err = m_error[static_cast<std::size_t>(c)];
        err = QString::fromStdString(designError(d, c)); // "" when designed or off
        if (!err.isEmpty()) {
            errors << QStringLiteral("<b>%1:</b> %2").arg(controllerName(c), err.toHtmlEscaped());
        }
    }
    m_errors->setText(errors.join(QStringLiteral("<br>")));
    m_errors->setVisible(!errors.isEmpty());
    // Results that lose digits, a barely stable loop, a torque limit that cannot hold the arm,
    // a response that diverged: said in words, not only as numbers in the table.
    m_warningLines.clear();
    const std::vector<std::string> all = e.warnings();
    const std::string finite = e.finiteHorizonWarning();
    for (const std::string& w : all) {
        if (w != finite) {
            m_warningLines << QStringLiteral("⚠ ") + QString::fromStdString(w).toHtmlEscaped();
        }
    }
    m_finiteWarning = finite.empty()
                          ? QString()
                          : QStringLiteral("⚠ ") + QString::fromStdString(finite).toHtmlEscaped();
    showWarnings();
}

void GainsPanel::showWarnings() {
    // The finite horizon's warning only while its column (and its curves) are shown.
    QStringList lines = m_warningLines;
    if (!m_finiteWarning.isEmpty() &&
        !m_table->isColumnHidden(GainsModel::column(Controller::LqrFinite))) {
        lines << m_finiteWarning;
    }
    m_warnings->setText(lines.join(QStringLiteral("<br>")));
    m_warnings->setVisible(!lines.isEmpty());
}

QStringList GainsPanel::warnings() const {
    return m_warnings->isHidden() ? QStringList()
                                  : m_warnings->text().split(QStringLiteral("<br>"));
}

QString GainsPanel::cell(const QString& row, Controller c) const { return m_model->text(row, c); }

QString GainsPanel::error(Controller c) const { return m_error[static_cast<std::size_t>(c)]; }

} // namespace armtune::ui
