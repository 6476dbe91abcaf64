#include "parameter_panel.h"

#include "arm_model.h"
#include "document.h"
#include "parameter_section.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QTabBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <vector>

namespace armtune::ui {

namespace {

/// In FieldSpec::Page order (showPage() indexes the tabs by it).
constexpr FieldSpec::Page kPages[] = {FieldSpec::Page::Parameters, FieldSpec::Page::RealArm,
                                      FieldSpec::Page::Controllers};

QString pageTitle(FieldSpec::Page page) {
    switch (page) {
    case FieldSpec::Page::RealArm:
        return QObject::tr("Real arm");
    case FieldSpec::Page::Controllers:
        return QObject::tr("Controllers");
    case FieldSpec::Page::Parameters:
        break;
    }
    return QObject::tr("Parameters");
}

/// A line at the top of the page, or "".
QString pageNote(FieldSpec::Page page) {
    switch (page) {
    case FieldSpec::Page::RealArm:
        return QObject::tr("What the responses run on: the controllers are designed on the "
                           "model of the Parameters page.");
    case FieldSpec::Page::Controllers:
        return QObject::tr("Controllers beyond the paper (docs/method.md section 11): each one "
                           "switched on adds its curves, its toggle in the toolbar and its "
                           "column in the gain table.");
    case FieldSpec::Page::Parameters:
        break;
    }
    return QString();
}

/// The spin boxes of a page in one column: every control's as wide as the widest, so the
/// sliders are of one width (issue 11.16).
void alignColumns(const std::vector<ParameterControl*>& controls) {
    int spin = 0;
    for (const ParameterControl* c : controls) {
        spin = std::max({spin, c->spinBox()->sizeHint().width(), c->spinBox()->minimumWidth()});
    }
    for (ParameterControl* c : controls) {
        c->setSpinWidth(spin);
    }
}

/// "m/s^2" -> "m/s²" for the window.
QString unitText(const char* unit) {
    return QString::fromUtf8(unit).replace(QStringLiteral("^2"), QStringLiteral("²"));
}

/// A field's SI unit as the window writes it: the slider span's, else the range's.
QString fieldUnit(const FieldSpec& f) {
    return unitText(f.typical.unit[0] ? f.typical.unit : f.range.unit);
}

/// A field as the "More" button's tool tip lists it: "Gravity g 9.81 m/s²", "Real damping
/// b_true: same as the model", "Linearize at the setpoint (θ0 = θr): on".
QString fieldSummary(const FieldSpec& f, const DesignInput& in) {
    const QString label = QString::fromStdString(f.label());
    if (f.follows[0] != '\0' && !f.appliesTo(in)) {
        return QObject::tr("%1: same as the model").arg(label);
    }
    const double v = f.get(in);
    if (f.checkLabel[0] != '\0') { // a check box: checked is true, or a choice's first option
        const bool checked = f.type == FieldType::Boolean ? v != 0.0 : v == 0.0;
        return QStringLiteral("%1: %2").arg(QObject::tr(f.checkLabel),
                                            checked ? QObject::tr("on") : QObject::tr("off"));
    }
    switch (f.type) {
    case FieldType::Choice: {
        const auto i = static_cast<std::size_t>(v);
        return i < f.optionLabels.size() ? QObject::tr(f.optionLabels[i]) : label;
    }
    default:
        break;
    }
    const bool degrees = f.display == FieldDisplay::Angle;
    const QString unit = degrees ? QStringLiteral("°") : fieldUnit(f);
    const QString shown = QLocale::c().toString(degrees ? v * 180.0 / kPi : v, 'g', 6);
    return f.appliesTo(in) ? QStringLiteral("%1 %2 %3").arg(label, shown, unit).trimmed()
                           : QObject::tr("%1: not used").arg(label);
}

/// True when the field differs from the paper's example (and, with a switch, is switched on).
bool isChanged(const FieldSpec& f, const DesignInput& in) {
    return (f.appliesTo(in) || !f.hasSwitch()) && f.get(in) != defaultValue(f);
}

} // namespace

ParameterSpec parameterSpec(const FieldSpec& f) {
    ParameterSpec s;
    s.name = QString::fromLatin1(f.key);
    s.label = QString::fromStdString(f.label());
    s.unit = fieldUnit(f);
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
    QMap<QString, QWidget*> widgets;
    for (const FieldSpec& f : designFields()) {
        if (f.group[0] != '\0') {
            widgets.insert(QString::fromLatin1(f.key), makeControl(f));
        }
    }
    m_pages = new QTabWidget;
    m_pages->setObjectName("parameterPages");
    m_pages->setDocumentMode(true);
    // Three tabs in the 240 px dock at 1280 x 720: narrower padding than the style's (with it
    // "Controllers" was cut and the tabs scrolled).
    m_pages->tabBar()->setStyleSheet(QStringLiteral("QTabBar::tab { padding: 4px 7px; }"));
    for (FieldSpec::Page page : kPages) {
        m_pages->addTab(buildPage(page, widgets), pageTitle(page));
    }
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(m_pages);
    showInput(DesignInput{});
}

QWidget* ParameterPanel::buildPage(FieldSpec::Page page, const QMap<QString, QWidget*>& widgets) {
    auto* inner = new QWidget;
    auto* column = new QVBoxLayout(inner);
    if (const QString note = pageNote(page); !note.isEmpty()) {
        auto* label = new QLabel(note);
        label->setWordWrap(true);
        column->addWidget(label);
    }
    column->setContentsMargins(6, 4, 6, 4);
    column->setSpacing(4);
    QMap<QString, std::size_t> sections; ///< a group's index in m_sections
    std::vector<ParameterControl*> controls;
    for (const FieldSpec& f : designFields()) {
        const QString key = QString::fromLatin1(f.key);
        const FieldSpec* follower = followerOf(f);
        if (f.group[0] == '\0' || f.page != page || (follower && follower->group[0] != '\0')) {
            continue; // a follower's switch is drawn in the follower's control
        }
        const QString title = tr(f.group);
        if (!sections.contains(title)) {
            auto* created = new ParameterSection(title);
            column->addWidget(created);
            sections.insert(title, m_sections.size());
            m_sections.push_back({created, {}});
            connect(created, &ParameterSection::expandedChanged, this,
                    &ParameterPanel::sectionsChanged);
        }
        Section& section = m_sections[sections.value(title)];
        if (ParameterControl* c = m_controls.value(key)) {
            if (f.follows[0] != '\0' && f.hasSwitch()) {
                c->setAccessory(widgets.value(QString::fromLatin1(f.switchKey)));
            }
            controls.push_back(c);
        }
        section.widget->addField(widgets.value(key), f.more);
        if (f.more) {
            section.more.push_back(&f);
        }
    }
    column->addStretch(1);
    alignColumns(controls);

    auto* scroll = new QScrollArea;
    scroll->setWidget(inner);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    return scroll;
}

void ParameterPanel::showPage(FieldSpec::Page page) {
    m_pages->setCurrentIndex(static_cast<int>(page));
}

ParameterSection* ParameterPanel::section(const QString& title) const {
    for (const Section& s : m_sections) {
        if (s.widget->title() == title) {
            return s.widget;
        }
    }
    return nullptr;
}

QStringList ParameterPanel::expandedSections() const {
    QStringList titles;
    for (const Section& s : m_sections) {
        if (s.widget->isExpanded()) {
            titles << s.widget->title();
        }
    }
    return titles;
}

void ParameterPanel::setExpandedSections(const QStringList& titles) {
    for (const Section& s : m_sections) {
        s.widget->setExpanded(titles.contains(s.widget->title()));
    }
}

void ParameterPanel::summarizeSections(const DesignInput& in) {
    for (const Section& s : m_sections) {
        int changed = 0;
        QStringList values;
        for (const FieldSpec* f : s.more) {
            values << fieldSummary(*f, in);
            changed += isChanged(*f, in);
        }
        s.widget->setSummary(changed, values.join(QStringLiteral("; ")));
    }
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
    const QString name = tr(f.name);
    if (std::any_of(f.optionLabels.begin(), f.optionLabels.end(), [&name](const char* label) {
            return tr(label).startsWith(name, Qt::CaseInsensitive);
        })) {
        return combo; // "Holding torque of the linear model" says what it is
    }
    // "Velocity [true velocity]": the name before options that do not say it.
    auto* row = new QWidget;
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 2, 0, 2);
    auto* label = new QLabel(name);
    label->setToolTip(combo->toolTip());
    layout->addWidget(label);
    layout->addWidget(combo, 1);
    combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo->setMinimumContentsLength(8); // a long option is elided, the panel keeps its width
    return row;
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
            // A value that follows a model field shows the model's while its own is not used;
            // θ0 shows θr while the model is linearized at the setpoint (the value it starts
            // from when unchecked).
            const bool applies = f.appliesTo(in);
            const char* shown = f.follows[0] != '\0'                   ? f.follows
                                : std::string(f.offWord) == "setpoint" ? "setpoint"
                                                                       : "";
            c->setValueSilently(!applies && shown[0] != '\0' ? findField(shown)->get(in) : v);
            c->setEditable(applies);
        } else if (QCheckBox* box = m_checks.value(key)) {
            const QSignalBlocker block(box);
            box->setChecked(f.type == FieldType::Boolean ? v != 0.0 : v == 0.0);
        } else if (QComboBox* combo = m_choices.value(key)) {
            const QSignalBlocker block(combo);
            combo->setCurrentIndex(static_cast<int>(v));
        }
    }
    summarizeSections(in);
}

void connectPanel(ParameterPanel* panel, Document* document) {
    QObject::connect(panel, &ParameterPanel::fieldEdited, document, &Document::setField);
    QObject::connect(panel, &ParameterPanel::editFinished, document, &Document::endDrag);
    QObject::connect(document, &Document::inputChanged, panel, &ParameterPanel::showInput);
    panel->showInput(document->input());
}

} // namespace armtune::ui
