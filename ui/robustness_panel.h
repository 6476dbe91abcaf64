#pragma once

#include "robustness_evaluator.h"

#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace armtune::ui {

class Document;
class Evaluator;
class ResponsePlots;
class RobustnessMap;

/// `input` with the real arm at a cell of the map: mass = ratio x the model's, and length =
/// ratio x the model's (or the computation delay), their "same as the model" switches off.
DesignInput withRealArmAt(const DesignInput& input, double massRatio, double second,
                          SecondAxis axis);

/// The Robustness tab: the mismatch maps of the deadbeat and the LQR (RobustnessMap) over the
/// ranges chosen here, and, with "Monte Carlo band", a Monte Carlo study whose summary it
/// tabulates and whose band it hands to the response plots. It computes on its
/// RobustnessEvaluator only while it can be seen (setShown()), and again when shown if the
/// design or a range changed meanwhile.
class RobustnessPanel : public QWidget {
    Q_OBJECT
public:
    explicit RobustnessPanel(QWidget* parent = nullptr);

    /// The design shown (the published evaluation's input).
    void setInput(const DesignInput& input);
    /// Whether the panel can be seen (its dock's visibilityChanged).
    void setShown(bool shown);
    bool isShown() const { return m_shown; }
    /// What the controls and the design ask for.
    RobustnessRequest request() const;

    RobustnessEvaluator* evaluator() const { return m_evaluator; }
    RobustnessMap* map() const { return m_map; }
    QComboBox* axisChoice() const { return m_axis; }
    QComboBox* plantChoice() const { return m_plant; }
    /// [0] mass ratio, [1] second axis: from, to, count.
    QDoubleSpinBox* from(int axis) const { return m_from[axis]; }
    QDoubleSpinBox* to(int axis) const { return m_to[axis]; }
    QSpinBox* count(int axis) const { return m_count[axis]; }
    QCheckBox* monteCarloToggle() const { return m_monteCarlo; }
    QSpinBox* armsBox() const { return m_arms; }
    QDoubleSpinBox* spreadBox() const { return m_spread; }
    QSpinBox* seedBox() const { return m_seed; }
    QTableWidget* summaryTable() const { return m_summary; }
    QString statusText() const;

signals:
    /// A cell was clicked: make the real arm that of the cell.
    void realArmPicked(double massRatio, double second, armtune::SecondAxis axis);
    /// The band to draw behind the responses (nullptr: none, or none for the design shown).
    void bandChanged(std::shared_ptr<const armtune::RobustnessBand> band);

private:
    QWidget* buildRanges();
    QWidget* buildMonteCarlo();
    void controlsChanged();
    void axisChanged();
    void compute();
    void showResult(const std::shared_ptr<const RobustnessResult>& result);
    void showSummary(const std::shared_ptr<const RobustnessResult>& result);
    void updateCross();
    void setStatus(const QString& text, bool error = false);

    RobustnessEvaluator* m_evaluator = nullptr;
    RobustnessMap* m_map = nullptr;
    QComboBox* m_axis = nullptr;
    QComboBox* m_plant = nullptr;
    QDoubleSpinBox* m_from[2] = {};
    QDoubleSpinBox* m_to[2] = {};
    QSpinBox* m_count[2] = {};
    QLabel* m_secondLabel = nullptr;
    QCheckBox* m_monteCarlo = nullptr;
    QSpinBox* m_arms = nullptr;
    QDoubleSpinBox* m_spread = nullptr;
    QSpinBox* m_seed = nullptr;
    QTableWidget* m_summary = nullptr;
    QLabel* m_status = nullptr;
    DesignInput m_input;
    bool m_shown = false;
    bool m_bandShown = false; ///< a band was handed out and not withdrawn
};

/// Wires the tab: the published design to it, its clicks to the document (one undo step,
/// "Change real arm from the robustness map"), its band to the response plots.
void connectRobustness(RobustnessPanel* panel, Evaluator* evaluator, Document* document,
                       ResponsePlots* plots);

} // namespace armtune::ui
