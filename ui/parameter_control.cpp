#include "parameter_control.h"
#include "arm_model.h"

#include "colors.h"
#include "format.h"

#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSpinBox>

#include <algorithm>
#include <cmath>
#include <utility>

namespace armtune::ui {

namespace {
constexpr int kSliderSteps = 1000;

/// Rounds to 4 significant digits, so that a slider produces readable values.
double roundSignificant(double x) {
    if (x == 0.0 || !std::isfinite(x)) {
        return x;
    }
    const double p = std::pow(10.0, 3 - std::floor(std::log10(std::abs(x))));
    return std::round(x * p) / p;
}
} // namespace

NumberSpinBox::NumberSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
    setDecimals(17); // hold the value unrounded; textFromValue decides what is shown
    setKeyboardTracking(false);
    setAccelerated(true);
}

QString NumberSpinBox::textFromValue(double value) const {
    return QLocale::c().toString(value, 'g', kDigits);
}

QSize NumberSpinBox::sizeHint() const {
    // As QAbstractSpinBox::sizeHint(), for the widest text of ten digits below 1 instead of
    // the range's ends.
    ensurePolished();
    QString widest = QStringLiteral("0.") + QString(kDigits, QLatin1Char('8'));
    if (minimum() < 0.0) {
        widest.prepend(QLatin1Char('-'));
    }
    const int w = fontMetrics().horizontalAdvance(widest + QLatin1Char(' ')) + 2; // + the cursor
    const int h = lineEdit()->sizeHint().height();
    QStyleOptionSpinBox option;
    initStyleOption(&option);
    return style()->sizeFromContents(QStyle::CT_SpinBox, &option, QSize(w, h), this);
}

QSize NumberSpinBox::minimumSizeHint() const { return sizeHint(); }

double NumberSpinBox::valueFromText(const QString& text) const {
    if (text == textFromValue(value())) {
        // The held value as shown: re-reading its ten digits (as a shortcut's commit does)
        // would round a typed 0.47883553707136794 and push an undo step that changes nothing.
        return value();
    }
    bool ok = false;
    const double v = QLocale::c().toDouble(text.trimmed(), &ok);
    return ok ? v : value();
}

QValidator::State NumberSpinBox::validate(QString& text, int&) const {
    const QString t = text.trimmed();
    if (t.isEmpty() || t == "-" || t == "+" || t.endsWith('e') || t.endsWith('E') ||
        t.endsWith("e-") || t.endsWith("e+") || t == ".") {
        return QValidator::Intermediate;
    }
    bool ok = false;
    const double v = QLocale::c().toDouble(t, &ok);
    if (!ok || !std::isfinite(v)) {
        return QValidator::Invalid;
    }
    return v >= minimum() && v <= maximum() ? QValidator::Acceptable : QValidator::Intermediate;
}

void NumberSpinBox::fixup(QString& text) const {
    m_rejected = text;
    text = textFromValue(value());
}

QString NumberSpinBox::takeRejected() const { return std::exchange(m_rejected, QString()); }

ParameterControl::ParameterControl(const ParameterSpec& spec, QWidget* parent)
    : QWidget(parent), m_spec(spec), m_min(spec.min), m_max(spec.max) {
    setObjectName(spec.name);
    m_label = new QLabel(spec.label, this);
    m_slider = new QSlider(Qt::Horizontal, this);
    m_slider->setMinimumWidth(60); // its own hint is 84 px: the panel fits 240 px
    m_slider->setRange(0, spec.integer && spec.scale == SliderScale::Linear
                              ? static_cast<int>(spec.sliderMax - spec.sliderMin)
                              : kSliderSteps);
    m_spin = new NumberSpinBox(this);
    m_spin->setRange(toDisplay(spec.min), toDisplay(spec.max));
    // Up and Down step a tenth of the value's order of magnitude (a period of 0.1 s goes to
    // 0.11, a mass of 0.102 kg to 0.112): a step of 1 made it 1.1 s, or ten times the mass.
    // Whole numbers step by 1.
    if (!spec.integer) {
        m_spin->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    }
    if (spec.display == DisplayUnit::Degrees) {
        m_spin->setRange(std::min(toDisplay(spec.min), toDisplay(spec.max)),
                         std::max(toDisplay(spec.min), toDisplay(spec.max)));
    }
    // The unit in the label, so that the spin box and the slider share the row.
    const QString unit = spec.display == DisplayUnit::Degrees ? QStringLiteral("°") : spec.unit;
    if (!unit.isEmpty()) {
        m_label->setText(QStringLiteral("%1 (%2)").arg(spec.label, unit));
    }
    m_label->setWordWrap(true); // a long one wraps rather than widen the panel

    const QString range = QStringLiteral("%1 … %2 %3")
                              .arg(formatValue(spec.min, 6), formatValue(spec.max, 6), spec.unit);
    const QString tip =
        QStringLiteral("<b>%1</b><br>%2<br>Unit: %3. Valid range: %4%5")
            .arg(spec.label, spec.help, spec.unit.isEmpty() ? "none" : spec.unit, range,
                 spec.scale == SliderScale::Logarithmic ? QStringLiteral(" (logarithmic slider)")
                                                        : QString());
    for (QWidget* w : {static_cast<QWidget*>(m_label), static_cast<QWidget*>(m_slider),
                       static_cast<QWidget*>(m_spin)}) {
        w->setToolTip(tip);
    }

    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 1, 0, 1);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(0);
    // Row 1 is empty (no height) unless setAccessory() fills it.
    grid->addWidget(m_slider, 2, 0);
    grid->addWidget(m_spin, 2, 1);
    if (spec.display == DisplayUnit::Degrees) { // the value in rad beside the label
        m_secondary = new QLabel(this);
        m_secondary->setToolTip(tip);
        m_secondary->setStyleSheet(QStringLiteral("color: palette(mid);"));
        grid->addWidget(m_label, 0, 0);
        grid->addWidget(m_secondary, 0, 1, Qt::AlignRight);
    } else {
        grid->addWidget(m_label, 0, 0, 1, 2);
    }
    grid->setColumnStretch(0, 1);

    connect(m_slider, &QSlider::valueChanged, this, [this](int pos) {
        double v = fromSlider(pos);
        v = m_spec.integer ? std::round(v) : roundSignificant(v);
        setValue(v);
    });
    connect(m_slider, &QSlider::sliderReleased, this, &ParameterControl::editFinished);
    m_message = new QLabel(this);
    m_message->setObjectName("entryMessage");
    m_message->setWordWrap(true);
    m_message->setStyleSheet(colors::textStyle(colors::error()));
    m_message->hide();
    grid->addWidget(m_message, 3, 0, 1, 2);
    connect(m_spin, &QAbstractSpinBox::editingFinished, this, &ParameterControl::checkEntry);
    connect(m_spin, &QDoubleSpinBox::valueChanged, this, [this](double shown) {
        setValue(fromDisplay(shown));
        emit editFinished();
    });
    assign(spec.min);
}

void ParameterControl::checkEntry() {
    const QString rejected = m_spin->takeRejected().trimmed();
    bool ok = false;
    const double typed = QLocale::c().toDouble(rejected, &ok);
    const QString unit = m_spec.display == DisplayUnit::Degrees ? QStringLiteral("°") : m_spec.unit;
    const QString range = QStringLiteral("%1 … %2 %3")
                              .arg(m_spin->textFromValue(m_spin->minimum()),
                                   m_spin->textFromValue(m_spin->maximum()), unit)
                              .trimmed();
    if (rejected.isEmpty()) {
        return; // taken as typed (a new value clears a message), or a focus-out after Enter
    }
    QString message;
    if (ok && typed > m_spin->maximum()) {
        // Above the range: the largest valid value, which is what such an entry asks for.
        m_spin->setValue(m_spin->maximum());
        message =
            tr("%1 is above the valid range %2: set to the largest value.").arg(rejected, range);
    } else {
        message = tr("%1 is not valid here (%2): kept %3.")
                      .arg(rejected, range, m_spin->textFromValue(m_spin->value()));
    }
    m_message->setText(message);
    m_message->setVisible(!message.isEmpty());
    m_spin->setStyleSheet(message.isEmpty()
                              ? QString()
                              : QStringLiteral("QAbstractSpinBox { border: 1px solid %1; }")
                                    .arg(colors::error().name()));
}

QString ParameterControl::entryMessage() const {
    return m_message->isHidden() ? QString() : m_message->text();
}

bool ParameterControl::setRange(double min, double max) {
    min = std::max(min, m_spec.min);
    max = std::min(max, m_spec.max);
    if (min == m_min && max == m_max) {
        return false;
    }
    m_min = min;
    m_max = max;
    m_spin->setRange(toDisplay(m_min), toDisplay(m_max));
    const double old = m_value;
    assign(m_value);
    return m_value != old;
}

void ParameterControl::setAccessory(QWidget* widget) {
    static_cast<QGridLayout*>(layout())->addWidget(widget, 1, 0, 1, 2);
}

void ParameterControl::setSpinWidth(int width) { m_spin->setMinimumWidth(width); }

void ParameterControl::setEditable(bool editable) {
    for (QWidget* w : {static_cast<QWidget*>(m_label), static_cast<QWidget*>(m_slider),
                       static_cast<QWidget*>(m_spin)}) {
        w->setEnabled(editable);
    }
    if (m_secondary) {
        m_secondary->setEnabled(editable);
    }
}

bool ParameterControl::isEditable() const { return m_spin->isEnabled(); }

bool ParameterControl::isSliderDown() const { return m_slider->isSliderDown(); }

void ParameterControl::setValue(double value) {
    const double old = m_value;
    setValueSilently(value);
    if (m_value != old) {
        emit valueChanged(m_value);
    }
}

void ParameterControl::setValueSilently(double value) {
    if (value != m_value) { // the value it shows already (the control that made the edit)
        assign(value);
        if (!m_message->isHidden()) { // a new value: the last entry's message is past
            m_message->hide();
            m_spin->setStyleSheet(QString());
        }
    }
}

void ParameterControl::assign(double value) {
    if (!std::isfinite(value)) {
        return;
    }
    m_value = std::clamp(value, m_min, m_max);
    if (m_spec.integer) {
        m_value = std::round(m_value);
    }
    show();
}

void ParameterControl::show() {
    const QSignalBlocker b1(m_slider);
    const QSignalBlocker b2(m_spin);
    m_slider->setValue(toSlider(m_value));
    m_spin->setValue(toDisplay(m_value));
    updateSecondary();
}

void ParameterControl::updateSecondary() {
    if (m_secondary) {
        m_secondary->setText(formatValue(m_value, 6) + QStringLiteral(" rad"));
    }
}

int ParameterControl::toSlider(double value) const {
    const double lo = m_spec.sliderMin, hi = m_spec.sliderMax;
    double f = 0.0;
    if (m_spec.scale == SliderScale::Logarithmic) {
        const double v = std::max(value, lo);
        f = (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo));
    } else {
        f = (value - lo) / (hi - lo);
    }
    f = std::clamp(f, 0.0, 1.0);
    return static_cast<int>(std::lround(f * m_slider->maximum()));
}

double ParameterControl::fromSlider(int position) const {
    const double f = static_cast<double>(position) / m_slider->maximum();
    const double lo = m_spec.sliderMin, hi = m_spec.sliderMax;
    if (m_spec.scale == SliderScale::Logarithmic) {
        return std::exp(std::log(lo) + f * (std::log(hi) - std::log(lo)));
    }
    return lo + f * (hi - lo);
}

double ParameterControl::toDisplay(double value) const {
    return m_spec.display == DisplayUnit::Degrees ? value * 180.0 / kPi : value;
}

double ParameterControl::fromDisplay(double shown) const {
    return m_spec.display == DisplayUnit::Degrees ? shown * kPi / 180.0 : shown;
}

} // namespace armtune::ui
