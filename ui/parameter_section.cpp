#include "parameter_section.h"

#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

namespace armtune::ui {

ParameterSection::ParameterSection(const QString& title, QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("section ") + title);
    m_title = new QLabel(title);
    QFont bold = m_title->font();
    bold.setBold(true);
    m_title->setFont(bold);
    m_title->setWordWrap(true); // beside the "More" button in a narrow panel
    m_more = new QToolButton;
    m_more->setObjectName("moreButton");
    m_more->setCheckable(true);
    m_more->setAutoRaise(true);
    m_more->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_more->hide();
    connect(m_more, &QToolButton::toggled, this, &ParameterSection::setExpanded);

    auto* rule = new QFrame;
    rule->setFrameShape(QFrame::HLine);
    rule->setFrameShadow(QFrame::Sunken);

    auto* head = new QHBoxLayout;
    head->setContentsMargins(0, 0, 0, 0);
    head->addWidget(m_title, 1);
    head->addWidget(m_more);
    m_common = new QVBoxLayout;
    m_common->setContentsMargins(0, 0, 0, 0);
    m_common->setSpacing(2);
    m_extra = new QWidget;
    m_extra->setObjectName("moreFields");
    m_extraLayout = new QVBoxLayout(m_extra);
    m_extraLayout->setContentsMargins(0, 0, 0, 0);
    m_extraLayout->setSpacing(2);
    m_extra->hide();

    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(2);
    column->addLayout(head);
    column->addWidget(rule);
    column->addLayout(m_common);
    column->addWidget(m_extra);
    updateButton();
}

QString ParameterSection::title() const { return m_title->text(); }

void ParameterSection::addField(QWidget* widget, bool more) {
    if (!more) {
        m_common->addWidget(widget);
        return;
    }
    m_extraLayout->addWidget(widget);
    ++m_moreCount;
    m_more->show();
    updateButton();
}

bool ParameterSection::isExpanded() const { return m_more->isChecked(); }

void ParameterSection::setExpanded(bool expanded) {
    if (m_moreCount == 0 || expanded == !m_extra->isHidden()) {
        return;
    }
    m_extra->setVisible(expanded); // first: the button's toggled() comes back here
    m_more->setChecked(expanded);
    updateButton();
    emit expandedChanged(expanded);
}

void ParameterSection::setSummary(int changed, const QString& summary) {
    if (changed == m_changed && summary == m_summary) {
        return; // every slider move asks
    }
    m_changed = changed;
    m_summary = summary;
    updateButton();
}

void ParameterSection::updateButton() {
    const bool open = !m_extra->isHidden();
    m_more->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
    if (open) {
        m_more->setText(tr("Less"));
    } else if (m_changed > 0) { // "*": as a modified document's title
        m_more->setText(tr("More (%1) *").arg(m_moreCount));
    } else {
        m_more->setText(tr("More (%1)").arg(m_moreCount));
    }
    const QString changed = m_changed > 0
                                ? tr(" (%n of them differ from the paper's example)", "", m_changed)
                                : QString();
    m_more->setToolTip(
        open ? tr("Hide the fields that are rarely changed")
             : tr("Show the fields that are rarely changed%1: %2").arg(changed, m_summary));
}

} // namespace armtune::ui
