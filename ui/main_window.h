#pragma once

#include "evaluation.h"

#include <QMainWindow>

class QCheckBox;
class QComboBox;
class QLabel;

namespace armtune::ui {

class ArmPanel;
class GainsPanel;
class PaperPanel;
class ParameterPanel;
class PolePlot;
class Presenter;
class ResponsePlots;

/// The design window. It only assembles the panels and wires them to the presenter.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    Presenter* presenter() const { return m_presenter; }
    ParameterPanel* parameters() const { return m_parameters; }
    ResponsePlots* plots() const { return m_plots; }
    GainsPanel* gains() const { return m_gains; }
    PolePlot* poles() const { return m_poles; }
    ArmPanel* arm() const { return m_arm; }
    PaperPanel* paper() const { return m_paper; }
    QComboBox* plantChoice() const { return m_plantChoice; }
    QCheckBox* controllerToggle(Controller c) const { return m_toggles[static_cast<int>(c)]; }
    /// The message line under the window (rejected input).
    QString statusText() const;

    /// Replaces the whole design (presets, later files).
    void setDesign(const DesignInput& input);

private:
    void showEvaluation(const Evaluation& e);
    Plant metricsPlant() const;

    Presenter* m_presenter = nullptr;
    ParameterPanel* m_parameters = nullptr;
    ResponsePlots* m_plots = nullptr;
    GainsPanel* m_gains = nullptr;
    PolePlot* m_poles = nullptr;
    ArmPanel* m_arm = nullptr;
    PaperPanel* m_paper = nullptr;
    QComboBox* m_plantChoice = nullptr;
    std::array<QCheckBox*, 4> m_toggles{};
    QLabel* m_status = nullptr;
};

} // namespace armtune::ui
