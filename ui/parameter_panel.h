#pragma once

#include "design_input.h"
#include "fields.h"
#include "parameter_control.h"

#include <QMap>
#include <QWidget>

#include <vector>

class QCheckBox;
class QComboBox;
class QTabWidget;

namespace armtune::ui {

class Document;
class ParameterSection;

/// A control's spec from a field of core's table (slider span, scale, range, label, help).
ParameterSpec parameterSpec(const FieldSpec& field);

/// A control for every field of core's table that has a panel group: sliders with spin boxes
/// for numbers, check boxes and combo boxes for switches and choices, on one tab per
/// FieldSpec::Page ("Parameters", "Real arm", "Controllers"), in sections by group, the rarely
/// changed fields of a group behind its "More" button; the spin boxes of a page are of one width,
/// and so are its sliders. A value that follows a model field has its switch ("same as the model")
/// under its label, and shows the model's value while it does not apply. It keeps no design of its
/// own: it shows the input it is given and reports each edit as (field key, value).
class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    /// Shows `input` without emitting fieldEdited(): values, which controls are enabled (a
    /// field that does not apply is greyed), and the ranges that depend on other fields.
    void showInput(const DesignInput& input);

    /// The slider of a numeric field ("period", "arm.mass"); nullptr if there is none.
    ParameterControl* control(const QString& key) const { return m_controls.value(key); }
    QCheckBox* check(const QString& key) const { return m_checks.value(key); }
    QComboBox* choice(const QString& key) const { return m_choices.value(key); }
    QCheckBox* linearizeAtSetpoint() const { return check(QStringLiteral("linearization")); }
    QCheckBox* limitTorque() const { return check(QStringLiteral("simulation.limitTorque")); }
    QComboBox* holdingTorque() const { return choice(QStringLiteral("holdingTorque")); }
    /// The tabs, one per page in FieldSpec::Page order.
    QTabWidget* pages() const { return m_pages; }
    /// Shows the tab of `page`.
    void showPage(FieldSpec::Page page);
    /// The section of a group ("Arm", "Real arm"), or nullptr.
    ParameterSection* section(const QString& title) const;
    /// The titles of the sections whose "More" is open (kept in the settings).
    QStringList expandedSections() const;
    void setExpandedSections(const QStringList& titles);

signals:
    /// The user set field `key` to `value` (the table's double form); `dragging` is true
    /// while its slider is held.
    void fieldEdited(const QString& key, double value, bool dragging);
    /// A slider was released or a value typed: the edit is complete.
    void editFinished();
    /// A section's "More" was opened or closed.
    void sectionsChanged();

private:
    QWidget* makeControl(const FieldSpec& field);
    /// The scrolled column of `page`'s groups, from the controls made for every field.
    QWidget* buildPage(FieldSpec::Page page, const QMap<QString, QWidget*>& widgets);

    /// Updates the closed "More" buttons: how many of their fields differ from the default.
    void summarizeSections(const DesignInput& input);

    QTabWidget* m_pages = nullptr;
    struct Section {
        ParameterSection* widget = nullptr;
        std::vector<const FieldSpec*> more; ///< the fields behind its "More"
    };
    std::vector<Section> m_sections;

    QMap<QString, ParameterControl*> m_controls;
    QMap<QString, QCheckBox*> m_checks;
    QMap<QString, QComboBox*> m_choices;
};

/// Wires a panel to the document that owns the design: edits go to the document, and the
/// document's input comes back to the panel.
void connectPanel(ParameterPanel* panel, Document* document);

} // namespace armtune::ui
