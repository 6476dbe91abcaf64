#pragma once

#include "design_input.h"
#include "parameter_control.h"

#include <QMap>
#include <QWidget>

class QCheckBox;
class QComboBox;

namespace armtune::ui {

/// The table of slider spans (here, in ui) within the hard limits of core's validation.
std::vector<ParameterSpec> parameterSpecs();

/// Every DesignInput parameter as a control. Edits are reported as a whole new input.
class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    /// Shows `input` without emitting edited().
    void setInput(const DesignInput& input);
    const DesignInput& input() const { return m_input; }

    /// The control of a field ("period", "arm.mass", ...); nullptr if there is none.
    ParameterControl* control(const QString& name) const { return m_controls.value(name); }
    QCheckBox* linearizeAtSetpoint() const { return m_atSetpoint; }
    QCheckBox* limitTorque() const { return m_limitTorque; }
    QComboBox* holdingTorque() const { return m_holding; }

signals:
    /// The user changed `field`; `dragging` is true while its slider is held.
    void edited(const armtune::DesignInput& input, const QString& field, bool dragging);
    /// A slider was released or a value typed: the edit is complete.
    void editFinished();

private:
    void apply(const QString& field, double value);
    void refreshEnabled();
    /// Narrows the duration and substep ranges so that samples and integration steps stay
    /// within core's limits for the current period; clamps values that fall outside.
    void refreshLimits();

    DesignInput m_input;
    QMap<QString, ParameterControl*> m_controls;
    QCheckBox* m_atSetpoint = nullptr;
    QCheckBox* m_limitTorque = nullptr;
    QComboBox* m_holding = nullptr;
};

} // namespace armtune::ui
