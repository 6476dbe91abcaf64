#pragma once

#include <QWidget>

#include <functional>

class QLabel;
class QToolButton;
class QVBoxLayout;

namespace armtune::ui {

/// One group of the parameter panel: a bold title, the common fields under it, and the
/// rarely changed ones (FieldSpec::more) behind a "More" button on the title's row, so that
/// the common fields of a page fit a 1280 x 720 screen (issue 11.17). The closed button says
/// how many fields it holds and how many of them differ from the paper's example, and lists
/// their values in its tool tip: a value that changes the responses is never out of sight
/// without a word.
class ParameterSection : public QWidget {
    Q_OBJECT
public:
    explicit ParameterSection(const QString& title, QWidget* parent = nullptr);

    QString title() const;
    /// Adds a field's widget: to the common part, or (more) behind the "More" button.
    void addField(QWidget* widget, bool more);
    /// The "More" button ("moreButton"); hidden while the section has no such field.
    QToolButton* moreButton() const { return m_more; }
    /// Whether the rarely changed fields are shown.
    bool isExpanded() const;
    void setExpanded(bool expanded);
    /// Tells the closed button what it holds: `changed` of its fields differ from the
    /// default, `summary` lists them with their values (the tool tip).
    void setSummary(int changed, const QString& summary);

signals:
    void expandedChanged(bool expanded);

private:
    void updateButton();

    QLabel* m_title = nullptr;
    QToolButton* m_more = nullptr;
    QVBoxLayout* m_common = nullptr;
    QWidget* m_extra = nullptr; ///< the rarely changed fields
    QVBoxLayout* m_extraLayout = nullptr;
    int m_moreCount = 0;
    int m_changed = 0;
    QString m_summary;
};

} // namespace armtune::ui
