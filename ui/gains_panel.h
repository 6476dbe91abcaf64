#pragma once

#include "evaluation.h"
#include "gains_model.h"

#include <QFont>
#include <QWidget>

#include <array>
#include <vector>

class QLabel;
class QStyle;
class QTableView;

class QFontMetrics;

namespace armtune::ui {

/// `text` as the gains table shows it in `width` pixels: as it is when it fits or is not a
/// number; else the number with fewer significant digits, down to five, but never rounded to
/// a 0 or ±1 it is not ("0.999996" stays, not "1").
QString fitNumber(const QString& text, const QFontMetrics& metrics, int width);

/// For each controller: K1, K2, feed-forward, closed-loop poles, the stability margins of the
/// loop (gain, phase and delay margins, Ms), the metrics of its response on the chosen plant,
/// and its diagnostics (the deadbeat's controllability, the DARE residual). A controller that
/// could not be designed shows its message instead. The table is a QTableView of a
/// GainsModel; an evaluation changes cells in place, so the selection and the scroll position
/// survive a slider drag.
class GainsPanel : public QWidget {
    Q_OBJECT
public:
    explicit GainsPanel(QWidget* parent = nullptr);

    /// Shows `evaluation`: its gains and diagnostics, the metrics of its responses on
    /// `metricsPlant`, the controllers' errors and its warnings.
    void setEvaluation(const Evaluation& evaluation, Plant metricsPlant);

    /// The text of a cell; row keys: see GainsModel::row() ("K1", "gain margin", "Ms",
    /// "settling", "diagnostic", ...).
    QString cell(const QString& row, Controller c) const;
    /// Shows or hides a controller's column, as its toolbar toggle does (issue 11.18: the
    /// finite horizon's column stayed with its toggle off). A controller beyond the paper has
    /// its column only while it is on as well.
    void setControllerVisible(Controller c, bool visible);
    /// True when the column of `c` is shown (its toggle checked, and on).
    bool isColumnShown(Controller c) const;
    /// Shows the pinned designs' gains and metrics (on `metricsPlant`) as blocks of columns
    /// after the current design's ("A: LQR"), a controller's only while its toggle is on and
    /// it is on in that design.
    void setPins(const std::vector<Pin>& pins, Plant metricsPlant);
    /// The text of a pinned design's cell (`pin` by its index in setPins()'s list).
    QString pinnedCell(int pin, const QString& row, Controller c) const;
    /// True when the column of `c` of pin `pin` is shown.
    bool isPinnedColumnShown(int pin, Controller c) const;
    /// The error shown for a controller (empty when it was designed).
    QString error(Controller c) const;
    /// The view of the table ("gainsTable").
    QTableView* table() const { return m_table; }
    /// The model the table shows.
    GainsModel* model() const { return m_model; }
    /// The table as shown, tab-separated with a header row and the row labels, one row a line
    /// (Edit > Copy the gain table): only the selected cells' rows and columns when some are
    /// selected. It pastes into a spreadsheet.
    QString tableText() const;
    /// The warnings shown under the table (Evaluation::warnings(), the finite horizon's only
    /// while its column is shown), one a line.
    QStringList warnings() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    /// A cell's widths as last measured, and the text they were measured for.
    struct MeasuredCell {
        QString text;
        int width = -1; ///< on one line; -1: not measured
        int least = 0;  ///< the least it can be shown in: its longest word, a number shortened
        bool number = false;
    };

    /// Sizes the columns to the table's width and the rows to their wrapped text (issue
    /// 11.15): every column as wide as its longest word and its header; what is left goes to
    /// the columns whose text would wrap, and numbers that still do not fit are shown with
    /// fewer digits (all of them in the tool tip and in Copy).
    void resizeColumns();
    void measure();
    void showMessages(const Evaluation& evaluation);
    void showWarnings();
    /// Hides the columns of the controllers toggled off or off in the design, and the extra
    /// gains' row while no shown column has any.
    void showColumns();

    GainsModel* m_model = nullptr;
    QTableView* m_table = nullptr;
    QLabel* m_plantLabel = nullptr;
    QLabel* m_errors = nullptr;
    QLabel* m_warnings = nullptr;
    QStringList m_warningLines; ///< every warning but the finite horizon's, as shown
    QString m_finiteWarning;    ///< shown only while its controller is
    std::array<QString, kControllers.size()> m_error;
    std::array<bool, kControllers.size()> m_toggled; ///< as the toolbar's toggles
    std::array<bool, kControllers.size()> m_off{};   ///< off in the design shown
    std::vector<MeasuredCell> m_measured;            ///< row by row, the model's columns
    int m_measuredColumns = 0;               ///< the model's columns when m_measured was sized
    QFont m_measuredFont;                    ///< the table's font when m_measured was measured
    const QStyle* m_measuredStyle = nullptr; ///< and its style
};

} // namespace armtune::ui
