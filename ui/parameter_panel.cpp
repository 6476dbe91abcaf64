#include "parameter_panel.h"

#include "document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGroupBox>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace armtune::ui {

namespace {

/// "m/s^2" -> "m/s²" for the window.
QString unitText(const char* unit) {
    return QString::fromUtf8(unit).replace(QStringLiteral("^2"), QStringLiteral("²"));
}

} // namespace

ParameterSpec parameterSpec(const FieldSpec& f) {
    ParameterSpec s;
    s.name = QString::fromLatin1(f.key);
    s.label = QString::fromStdString(f.label());
    s.unit = unitText(f.typical.unit[0] ? f.typical.unit : f.range.unit);
    s.sliderMin = f.typical.min;
    s.sliderMax = f.typical.max;
    s.min = f.range.min;
    s.max = f.range.max;
    s.scale = f.scale == FieldScale::Logarithmic ? SliderScale::Logarithmic : SliderScale::Linear;
    s.display = f.display == FieldDisplay::Angle ? DisplayUnit::Degrees : DisplayUnit::Native;
    s.integer = f.type == FieldType::Integer;
    s.help = QString::fromUtf8(f.help);
    return s;
}

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
    auto* inner = new QWidget;
    auto* column = new QVBoxLayout(inner);
    QMap<QString, QVBoxLayout*> groups;
    for (const FieldSpec& f : designFields()) {
        if (f.group[0] == '\0') {
            continue;
        }
        const QString title = QString::fromUtf8(f.group);
        if (!groups.contains(title)) {
            auto* box = new QGroupBox(tr(f.group));
            auto* layout = new QVBoxLayout(box);
            layout->setSpacing(2);
            column->addWidget(box);
            groups.insert(title, layout);
        }
        groups.value(title)->addWidget(makeControl(f));
    }
    column->addStretch(1);

    auto* scroll = new QScrollArea;
    scroll->setWidget(inner);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);
    showInput(DesignInput{});
}

QWidget* ParameterPanel::makeControl(const FieldSpec& f) {
    const QString key = QString::fromLatin1(f.key);
    if (f.isNumeric()) {
        auto* c = new ParameterControl(parameterSpec(f));
        m_controls.insert(key, c);
        connect(c, &ParameterControl::valueChanged, this,
                [this, c, key](double v) { emit fieldEdited(key, v, c->isSliderDown()); });
        connect(c, &ParameterControl::editFinished, this, &ParameterPanel::editFinished);
        return c;
    }
    if (f.checkLabel[0] != '\0') {
        // A Boolean is checked when true; a two-option choice when it is its first option.
        auto* box = new QCheckBox(tr(f.checkLabel));
        box->setObjectName(key);
        box->setToolTip(tr(f.help));
        m_checks.insert(key, box);
        const bool boolean = f.type == FieldType::Boolean;
        connect(box, &QCheckBox::toggled, this, [this, key, boolean](bool on) {
            emit fieldEdited(key, (on == boolean) ? 1.0 : 0.0, false);
        });
        return box;
    }
    auto* combo = new QComboBox;
    combo->setObjectName(key);
    for (const char* label : f.optionLabels) {
        combo->addItem(tr(label));
    }
    combo->setToolTip(tr(f.help));
    m_choices.insert(key, combo);
    connect(combo, &QComboBox::currentIndexChanged, this,
            [this, key](int i) { emit fieldEdited(key, i, false); });
    return combo;
}

void ParameterPanel::showInput(const DesignInput& in) {
    for (const FieldSpec& f : designFields()) {
        const QString key = QString::fromLatin1(f.key);
        const double v = f.get(in);
        if (ParameterControl* c = m_controls.value(key)) {
            if (f.crossLimit) {
                const FieldRange r = f.crossLimit(in).range;
                c->setRange(std::max(r.min, f.range.min), std::min(r.max, f.range.max));
            }
            c->setValueSilently(v);
            c->setEnabled(f.appliesTo(in));
        } else if (QCheckBox* box = m_checks.value(key)) {
            const QSignalBlocker block(box);
            box->setChecked(f.type == FieldType::Boolean ? v != 0.0 : v == 0.0);
        } else if (QComboBox* combo = m_choices.value(key)) {
            const QSignalBlocker block(combo);
            combo->setCurrentIndex(static_cast<int>(v));
        }
    }
}

void connectPanel(ParameterPanel* panel, Document* document) {
    QObject::connect(panel, &ParameterPanel::fieldEdited, document, &Document::setField);
    QObject::connect(panel, &ParameterPanel::editFinished, document, &Document::endDrag);
    QObject::connect(document, &Document::inputChanged, panel, &ParameterPanel::showInput);
    panel->showInput(document->input());
}

} // namespace armtune::ui
