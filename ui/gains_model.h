#pragma once

#include "evaluation.h"
#include "pins.h"

#include <QAbstractTableModel>

#include <array>
#include <memory>
#include <vector>

namespace armtune::ui {

/// The text and tooltip of one cell of the gains table.
struct GainsCell {
    QString text;    ///< null before the first evaluation
    QString toolTip; ///< the text itself unless a cell explains more
};

/// One row of a requirement in the gains table: its header and a cell a controller.
struct RequirementRow {
    QString header, headerTip;
    std::array<GainsCell, kControllers.size()> cells;
    std::array<int, kControllers.size()> verdicts{}; ///< 1 pass, -1 fail, 0 none
};

/// The "Gains and metrics" table: one row per quantity (K1, K2, feed-forward, the closed-loop
/// poles, the gains on an augmented law's extra states, the stability margins, the metrics of
/// the responses on the chosen plant, a diagnostic), one column per controller: the paper's
/// (time-optimal, LQR, LQR N steps, uncontrolled), then those beyond it in kControllers' order
/// (the panel shows their columns while they are on). Holds the texts
/// computed from the last evaluation. The shape never changes: a new evaluation emits dataChanged()
/// for each cell whose text or tooltip changed (so a view repaints only those cells) and never
/// resets, so a view keeps its selection and scroll position. Below the quantities, one row
/// per enabled requirement of the design (docs/method.md section 12): PASS or FAIL with the
/// measured value for each controller, green or red; rows are inserted or removed at the end
/// as requirements come and go. After the current design's
/// columns come those of the pinned designs, if any (see setPins()).
class GainsModel : public QAbstractTableModel {
    Q_OBJECT
public:
    static constexpr int kRowCount = 18;
    static constexpr int kColumnCount = static_cast<int>(kControllers.size());
    /// All cells, row by row.
    using Cells = std::array<GainsCell, kRowCount * kColumnCount>;

    explicit GainsModel(QObject* parent = nullptr);

    /// Recomputes every cell from `evaluation`, the metrics from its responses on
    /// `metricsPlant`.
    void setEvaluation(const Evaluation& evaluation, Plant metricsPlant);

    /// The row of a key ("K1", "K2", "feed-forward", "pole 1", "pole 2", "extra gains",
    /// "gain margin", "phase margin", "delay margin", "Ms", "settling", "rise", "overshoot",
    /// "steady-state error", "peak |u|", "cost J", "recovery", "diagnostic"); -1 for any other
    /// key.
    static int row(const QString& key);
    /// The column of a controller.
    static int column(Controller c);

    /// A cell by row and column (both in range; a pinned design's column too).
    const GainsCell& cell(int row, int column) const {
        return column < kColumnCount ? m_cells[offset(row, column)] : pinnedCell(row, column);
    }
    /// The text of a cell by row key; empty for an unknown key or before the first evaluation.
    QString text(const QString& rowKey, Controller c) const;
    /// The requirement rows (after kRowCount), in the order of the enabled requirements.
    const std::vector<RequirementRow>& requirementRows() const { return m_requirements; }

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    /// DisplayRole: the text; ToolTipRole: the tooltip; nothing before the first evaluation.
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    /// data() for several roles at once.
    void multiData(const QModelIndex& index, QModelRoleDataSpan roleDataSpan) const override;
    /// Rows: the quantity with its unit; columns: the controller, in its colour, with its full
    /// name as tooltip ("A: LQR" for a pinned design's, with the design in the tooltip).
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    // -- The pinned designs (ui/pins.h, gains_model_pins.cpp) ---------------------------------
    // Each pin adds a block of kColumnCount columns after the current design's, laid out as
    // those (column pinnedColumn(pin, c)), its cells computed once from the pin's evaluation
    // (again only when the metrics' plant changes). The current design's columns are left as
    // they are: their indices, their cells and their updates do not depend on the pins.

    /// Shows `pins`, their metrics on `metricsPlant`. A new set of pins resets the model (the
    /// columns after the current design's change); a rename alone changes the headers.
    void setPins(const std::vector<Pin>& pins, Plant metricsPlant);
    /// The pins shown.
    int pinnedCount() const { return static_cast<int>(m_pinned.size()); }
    /// The column of controller c in the block of pin `pin` (its index in setPins()'s list).
    static int pinnedColumn(int pin, Controller c) { return (1 + pin) * kColumnCount + column(c); }
    /// The pin a column belongs to, or -1 for the current design's.
    static int pinOf(int column) { return column / kColumnCount - 1; }
    /// The controller a column shows, the current design's or a pin's.
    static Controller controllerOf(int column);
    /// A pin's design, as setPins() was given it (`pin` in range).
    const Evaluation& pinnedEvaluation(int pin) const {
        return *m_pinned[static_cast<std::size_t>(pin)].evaluation;
    }
    /// A pinned cell's text by row key; empty for an unknown key or pin.
    QString pinnedText(int pin, const QString& rowKey, Controller c) const;

private:
    struct PinnedBlock {
        int id = 0;
        QString name;
        std::shared_ptr<const Evaluation> evaluation;
        std::unique_ptr<Cells> cells; ///< row by row, as m_cells
    };
    /// Every cell of the current design's columns for `e` (gains_model.cpp).
    static void computeCells(Cells& cells, const Evaluation& e, Plant metricsPlant);
    /// The pins' metrics on `plant` (computed again when it is another).
    void setPinnedPlant(Plant plant);
    const GainsCell& pinnedCell(int row, int column) const;
    QVariant pinnedHeader(int section, int role) const;
    void computePinned(PinnedBlock& block) const;

    static constexpr std::size_t offset(int row, int column) {
        return static_cast<std::size_t>(row * kColumnCount + column);
    }

    /// Sets the requirement rows from `e`, inserting or removing rows at the end.
    void setRequirementRows(const Evaluation& e);

    Cells m_cells;
    std::vector<RequirementRow> m_requirements;
    std::vector<PinnedBlock> m_pinned;
    Plant m_pinnedPlant = Plant::Nonlinear; ///< the plant of the pins' metrics
};

} // namespace armtune::ui
