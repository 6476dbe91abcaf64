#pragma once

#include <QDoubleSpinBox>
#include <QWidget>

class QLabel;
class QSlider;

namespace armtune::ui {

/// How a control maps its value: linear or logarithmic slider, SI value shown as is or in
/// degrees.
enum class SliderScale { Linear, Logarithmic };
enum class DisplayUnit { Native, Degrees };

/// What one ParameterControl edits. The slider covers the sensible span; the spin box accepts
/// the whole valid range (the core's hard limits), so typed values beyond the slider pin it.
struct ParameterSpec {
    QString name;  ///< objectName, the DesignInput field it edits ("period")
    QString label; ///< "Sampling period T"
    QString unit;  ///< "s"
    double sliderMin = 0.0, sliderMax = 1.0;
    double min = 0.0, max = 1.0; ///< valid range of the value (SI)
    SliderScale scale = SliderScale::Linear;
    DisplayUnit display = DisplayUnit::Native;
    bool integer = false;
    QString help; ///< what it is; the tooltip adds the unit and the range
};

/// A spin box that shows up to 10 significant digits in the shortest form ("0.1", "1e-06",
/// "0.1019367992") and accepts scientific notation. It never rounds the value it holds, and it
/// is wide enough for ten digits (issue 11.14: "0.10193679" was all that showed).
class NumberSpinBox : public QDoubleSpinBox {
    Q_OBJECT
public:
    static constexpr int kDigits = 10;

    explicit NumberSpinBox(QWidget* parent = nullptr);
    QString textFromValue(double value) const override;
    /// Room for "0.1234567891" (and a sign when the range has negative values); the
    /// QDoubleSpinBox's own hint measures the range's ends, "10" or "1e+06".
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    double valueFromText(const QString& text) const override;
    QValidator::State validate(QString& text, int& pos) const override;
    void fixup(QString& text) const override;
    /// The text the last fixup() replaced (an entry out of range or incomplete), once: empty
    /// when the last entry was valid.
    QString takeRejected() const;

private:
    mutable QString m_rejected;
};

/// A label with the unit ("Mass m (kg)") above a slider and a spin box. The value is held
/// exactly (in SI units): setValue(0.1) keeps 0.1, and the slider and spin box only show it.
class ParameterControl : public QWidget {
    Q_OBJECT
public:
    explicit ParameterControl(const ParameterSpec& spec, QWidget* parent = nullptr);

    double value() const { return m_value; }
    const ParameterSpec& spec() const { return m_spec; }
    QSlider* slider() const { return m_slider; }
    NumberSpinBox* spinBox() const { return m_spin; }
    QLabel* label() const { return m_label; }

    /// Puts `widget` (a check box that switches the value, say) in a row between the label and
    /// the slider; the control takes it over. setEditable() leaves it enabled.
    void setAccessory(QWidget* widget);
    /// Gives the spin box this width (at least), so that the sliders of a column are of one
    /// width (issue 11.16).
    void setSpinWidth(int width);
    /// Enables or greys the value's label, slider and spin box (not the accessory).
    void setEditable(bool editable);
    bool isEditable() const;

    /// Sets the value (clamped to the valid range) and emits valueChanged when it changed.
    void setValue(double value);
    /// Sets the value without emitting (used when the whole input is replaced).
    void setValueSilently(double value);

    /// Narrows (or restores) the valid range, within the spec's; the value is clamped
    /// silently. Returns true when the value changed.
    bool setRange(double min, double max);

    /// True while the user holds the slider: a whole drag is one edit (for undo).
    bool isSliderDown() const;
    /// Why the last typed entry was not taken as it was (in red under the control, with the
    /// valid range), or empty (issue 11.20).
    QString entryMessage() const;

signals:
    void valueChanged(double value);
    void editFinished(); ///< slider released or spin box edited

private:
    int toSlider(double value) const;
    double fromSlider(int position) const;
    double toDisplay(double value) const;
    double fromDisplay(double shown) const;
    /// Clamps, stores and shows `value` (the slider and spin box follow, silently).
    void assign(double value);
    void show();
    void updateSecondary();
    /// After an entry: says in place why one out of range was clamped or not taken.
    void checkEntry();

    ParameterSpec m_spec;
    double m_min = 0.0, m_max = 0.0; ///< the current valid range (may be narrower than the spec's)
    double m_value = 0.0;
    QLabel* m_label = nullptr;
    QSlider* m_slider = nullptr;
    NumberSpinBox* m_spin = nullptr;
    QLabel* m_secondary = nullptr; ///< rad beside degrees
    QLabel* m_message = nullptr;   ///< why the last entry was not taken, in red
};

} // namespace armtune::ui
