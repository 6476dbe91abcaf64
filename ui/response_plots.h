#pragma once

#include "disturbance_grid.h"
#include "evaluation.h"
#include "pins.h"
#include "robustness_band.h"

#include <QPoint>
#include <QSize>
#include <QWidget>

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QCustomPlot;
class QCPAxisRect;
class QCPRange;
class QCPGraph;
class QCPItemStraightLine;
class QCPItemRect;
class QCPItemText;
class QCPLayer;
class QCPLegend;
class QLabel;
class QPushButton;

namespace armtune::ui {

enum class PlantMode { Linear, Nonlinear, Both };
enum class Quantity { Angle, Velocity, Torque };

/// The trace a graph of quantity q draws: the fine (substep) trace of angle and velocity
/// when there is one, the torque as held over each sample.
std::pair<const std::vector<double>&, const std::vector<double>&>
responseCurve(Quantity q, const SimulationResult& s);

/// The value axis's range for curves within [lo, hi]: 6 % of the span on either side, and a
/// curve flat to the tick labels' six digits (a constant torque) centred in +-5 % of its value
/// (+-1 at 0), so that the ticks read as different numbers (were four "0.0719138", issue 19.14).
std::pair<double, double> paddedRange(double lo, double hi);

/// Three stacked plots with a shared time axis: theta(t) with the setpoint, omega(t), and u(t)
/// drawn as zero-order-hold steps, for every response; beside theta(t), thin and dotted in
/// the response's colour, the angle its controller measured (held over each sample) wherever
/// the sensor is not ideal; disturbance markers on each; zoom and pan with the mouse
/// (double-click resets); hovering shows the values at that time.
class ResponsePlots : public QWidget {
    Q_OBJECT
public:
    explicit ResponsePlots(QWidget* parent = nullptr);

    void setEvaluation(std::shared_ptr<const Evaluation> evaluation);
    void setPlantMode(PlantMode mode);
    PlantMode plantMode() const { return m_mode; }
    void setControllerVisible(Controller c, bool visible);
    bool isControllerVisible(Controller c) const { return m_visible[static_cast<std::size_t>(c)]; }
    /// A cursor line at t on every plot (the animation's time); nullopt hides it.
    void setCursorTime(std::optional<double> t);
    /// Fits every axis to the visible data (what a double-click does).
    void resetView();
    /// True after the user panned or zoomed by hand: new responses keep the view.
    bool isManualView() const { return m_userZoomed; }
    /// While a slider is dragged the curves are drawn without antialiasing, which halves a
    /// replot of dense curves; the release redraws them smooth.
    void setFastDrawing(bool fast);
    bool isFastDrawing() const { return m_fast; }

    QCustomPlot* plot() const { return m_plot; }
    /// Resamples the curves for `columns` pixel columns (an export's width) instead of the
    /// width on screen; 0 goes back to the screen.
    void resample(int columns);
    QCPGraph* graph(Quantity q, Controller c, Plant p) const;
    /// The measured angle theta_m(k) of a response, on the theta plot: visible with the
    /// response when its SimulationResult::measuredAngle is not empty.
    QCPGraph* measuredGraph(Controller c, Plant p) const {
        return m_measured[static_cast<std::size_t>(c)][static_cast<std::size_t>(p)];
    }
    /// The Monte Carlo band to draw behind the theta curves of the deadbeat and the LQR on
    /// its plant (light, in the controller's colour), or nullptr for none.
    void setBand(std::shared_ptr<const RobustnessBand> band);
    /// The band's lower and upper edge of a controller (the deadbeat or the LQR); the upper
    /// one fills down to the lower.
    QCPGraph* bandGraph(Controller c, bool upper) const {
        return m_band[c == Controller::Lqr ? 1 : 0][upper ? 1 : 0];
    }
    /// The pinned designs to draw besides the current one (response_pins.cpp): each response
    /// shown of each pin in pinnedPen() (its controller's colour, lighter, in the pin's dash
    /// pattern), under the current curves, with one legend entry a pin ("A (pinned)"). A pin
    /// no longer in `pins` leaves the plots with all its graphs.
    void setPins(const std::vector<Pin>& pins);
    /// The pins drawn, in the order given to setPins().
    int pinCount() const { return static_cast<int>(m_pins.size()); }
    /// A pinned response's graph (pin by its index in setPins()'s list), nullptr for none.
    QCPGraph* pinnedGraph(int pin, Quantity q, Controller c, Plant p) const;
    /// A pin's legend entry (no data; in the legend while any of its responses is shown).
    QCPGraph* pinLegendEntry(int pin) const;
    /// The theta plot's legend.
    QCPLegend* legend() const { return m_legend; }
    QCPAxisRect* axisRect(Quantity q) const { return m_rects[static_cast<int>(q)]; }
    /// The times of the disturbance markers, in order, and their labels.
    QVector<double> markerTimes() const;
    QStringList markerLabels() const;
    /// The +u_max and -u_max lines on the u plot (visible while the torque is limited).
    std::array<QCPItemStraightLine*, 2> torqueLimitLines() const { return m_limitLines; }
    /// The requirements drawn (docs/method.md section 12; the strictest enabled bound of each
    /// kind): the settling band theta_r +- 2 % of the step and the settling time limit on the
    /// theta plot, the overshoot bound there, +-peak torque on the u plot; hidden when absent.
    struct RequirementLines {
        std::array<QCPItemStraightLine*, 2> settlingBand{};
        QCPItemStraightLine* settlingTime = nullptr;
        QCPItemStraightLine* overshoot = nullptr;
        std::array<QCPItemStraightLine*, 2> peakTorque{};
        QCPItemText* settlingText = nullptr;
        QCPItemText* torqueText = nullptr;
    };
    const RequirementLines& requirementLines() const { return m_requirementLines; }
    /// The disturbance torque applied at the joint (the sum of the torque steps and pulses,
    /// held over each sample as the simulation applies it), on the u plot; hidden when none.
    QCPGraph* disturbanceTorqueGraph() const { return m_disturbanceTorque; }
    /// The time a disturbance acts over, [start, end), as shaded on every plot: a pulse's
    /// width; nullopt for a jump, a step or one not reached.
    std::optional<std::pair<double, double>> markerSpan(std::size_t i) const;
    /// The hover read-out as plain text ("t = 1 s, θ (rad): Deadbeat 0.5 · LQR 0.49"; with
    /// both plants, "Deadbeat 0.5 | 0.49", linear first), shown under the plots.
    QString hoverText() const;
    /// The value a response read at time t on quantity q shows ("0.49", "0.49 (θm 0.5)",
    /// "diverged at 2.3 s"), `period` its sampling period.
    static QString hoverValue(Quantity q, const SimulationResult& s, double period, double t);

signals:
    /// The plot has drawn new content (a full replot, or the curves alone).
    void drawn();

public:
    /// Shows the read-out for time t on quantity q, as hovering there does; it follows every
    /// new evaluation until the pointer leaves the plots (clearHover()).
    void hoverAt(Quantity q, double t);
    /// Back to the hint, as when the pointer leaves the plots.
    void clearHover();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void buildPlots();
    void refreshHover();
    /// "LQR (Pontryagin)", with the plant when both are shown ("LQR (Pontryagin), linear").
    QString responseName(Controller c, Plant p) const;
    /// How a response of `e` is shown: '0' hidden (its plant or controller is not shown, or
    /// it has no result), 'd' diverged, '1' shown, '2' shown with a measured angle.
    char shownAs(const Evaluation* e, Controller c, Plant p) const;
    /// Fills `g` with (t, y) decimated to the pixel columns of the visible time range (as
    /// held steps when `steps`).
    void fillCurve(QCPGraph* g, Quantity q, const std::vector<double>& t,
                   const std::vector<double>& y, bool steps);
    void buildAxes();
    void buildLayers();
    void buildGraphs(int quantity);
    void buildMeasuredGraphs();
    void buildSetpoint();
    void buildTorqueOverlays();
    /// The +-u_max lines and the disturbance torque, from the evaluation.
    void updateTorqueOverlays();
    void buildRequirementOverlays();
    void updateRequirementOverlays();
    /// A pin's graphs and legend entry (response_pins.cpp).
    struct PinnedCurves;
    void buildPinned(PinnedCurves& pin);
    void removePinned(PinnedCurves& pin);
    /// The pins' part of updateVisibility()'s key, and their pens, visibility and legend
    /// entries once it changed.
    QString pinsShownKey() const;
    void updatePinsVisibility();
    void addPinsToLegend();
    /// Fills the pins' shown graphs, unless what they were sampled for is unchanged.
    void refreshPins();
    /// True when some pinned response shown ran the whole span.
    bool pinsCompleted() const;
    /// Widens [lo, hi] to the pins' traces of quantity q shown, those that diverged only when
    /// `withDiverged`.
    void widenByPins(int q, bool withDiverged, double& lo, double& hi);
    /// The hover read-out's entries for the pins at time t on quantity q.
    void pinsHover(Quantity q, double t, QStringList& plain, QStringList& rich) const;
    void buildBand();
    /// Fills the band's graphs (visible with their controller and plant).
    void refreshBand();
    void addBandToLegend();
    void connectPlot();
    void connectViewInteractions();
    void setManualView(bool manual);
    /// `range` of the time axis moved (not resized, unless it is wider) into [0, the
    /// simulated span].
    QCPRange withinSpan(const QCPRange& range) const;
    void rebuildMarkers(std::size_t count);
    void updateVisibility();
    void updateMarkers();
    /// Moves the markers' labels down a line where they would overprint (after each layout:
    /// a zoom or a new size changes the pixels between them).
    void layoutMarkerLabels();
    void replot();
    /// The view over the whole duration and the curves' value ranges, without the replot;
    /// `keepIfClose` keeps a value range that still holds the curves and is at most 1.5 times
    /// the fitted one.
    void fitView(bool keepIfClose);
    /// fitView(true) unless the user has zoomed or panned by hand.
    void refitUnlessZoomed();
    /// The response is shown and ran the whole span (it did not diverge).
    bool shownCompleted(Controller c, Plant p) const;
    /// What a replot draws besides the curves; equal keys: only the curves layer changed.
    std::vector<double> sceneKey() const;
    /// Fills the shown graphs from the evaluation, decimated to columns() over the visible
    /// time range; hidden graphs hold no data.
    void refreshData();
    int columns() const;

    QCustomPlot* m_plot = nullptr;
    QLabel* m_readout = nullptr;
    QPushButton* m_resetButton = nullptr; ///< shown while the view is manual
    std::optional<QPoint> m_pressedAt;    ///< where the mouse button went down on the plot
    std::optional<std::pair<Quantity, double>> m_hover; ///< where the read-out is, if anywhere
    QString m_hoverText; ///< the read-out as plain text (it is shown with coloured names)
    std::array<QCPAxisRect*, 3> m_rects{};
    QCPLegend* m_legend = nullptr;
    /// [quantity][controller][plant]
    std::array<std::array<std::array<QCPGraph*, 2>, kControllers.size()>, 3> m_graphs{};
    std::array<std::array<QCPGraph*, 2>, kControllers.size()> m_measured{}; ///< [controller][plant]
    QCPGraph* m_measuredEntry = nullptr; ///< no data: the legend's "measured θ" line
    QCPItemStraightLine* m_setpoint = nullptr;
    std::array<QCPItemStraightLine*, 3> m_cursor{};
    std::vector<std::array<QCPItemStraightLine*, 3>> m_markers;
    std::vector<std::array<QCPItemText*, 3>> m_markerText;  ///< a label on every plot
    std::vector<std::array<QCPItemRect*, 3>> m_markerSpans; ///< a pulse's width on every plot
    std::array<QCPItemStraightLine*, 2> m_limitLines{};
    QCPItemText* m_limitText = nullptr;
    QCPGraph* m_disturbanceTorque = nullptr;
    RequirementLines m_requirementLines;
    DisturbanceGrid m_grid; ///< the disturbances on the samples, kept between evaluations
    std::shared_ptr<const Evaluation> m_evaluation;
    PlantMode m_mode = PlantMode::Nonlinear;
    /// Shown unless hidden: the finite horizon is hidden at first; a controller beyond the paper
    /// is shown as soon as its switch is on (it has no response while off).
    std::array<bool, kControllers.size()> m_visible{true, true, true, false, true,
                                                    true, true, true, true};
    bool m_shortNames = false; ///< the legend names the controllers briefly (responseName())
    bool m_userZoomed = false;
    bool m_fast = false;
    int m_resampleColumns = 0;
    QString m_shownKey;                 ///< see updateVisibility()
    QCPLayer* m_curves = nullptr;       ///< the graphs' buffered layer
    std::vector<double> m_drawnScene;   ///< sceneKey() of the last full replot
    QSize m_sampledSize;                ///< the axis rect's size refreshData() sampled for
    std::vector<std::size_t> m_indices; ///< refreshData's buffer, kept between calls
    struct PinnedCurves {
        int id = 0;
        int slot = 0;
        QString name;
        std::shared_ptr<const Evaluation> evaluation;
        /// [quantity][controller][plant]
        std::array<std::array<std::array<QCPGraph*, 2>, kControllers.size()>, 3> graphs{};
        QCPGraph* entry = nullptr; ///< no data: the legend's line
    };
    std::vector<PinnedCurves> m_pins;
    std::vector<double> m_pinsSampled; ///< what refreshPins() last sampled the pins for
    /// The pins' value ranges, [quantity][without, with the diverged responses] as (lo, hi),
    /// for what pinsShownKey() was m_pinRangesKey (none before the first).
    std::array<std::array<std::pair<double, double>, 2>, 3> m_pinRanges{};
    std::optional<QString> m_pinRangesKey;
    std::shared_ptr<const RobustnessBand> m_bandData;
    std::array<std::array<QCPGraph*, 2>, 2> m_band{}; ///< [deadbeat, lqr][lower, upper]
};

} // namespace armtune::ui
