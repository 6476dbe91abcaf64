#include "pins_panel.h"

#include "fields.h"
#include "pins.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>

namespace armtune::ui {

namespace {

/// A sample of a pin's line style, for its item.
QIcon styleIcon(int slot) {
    QPixmap pixmap(28, 12);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(pinLegendPen(slot, 1.6));
    painter.drawLine(QPointF(1.0, 6.0), QPointF(27.0, 6.0));
    return QIcon(pixmap);
}

} // namespace

PinsPanel::PinsPanel(Pins* pins, QWidget* parent) : QWidget(parent), m_pins(pins) {
    setObjectName("pinsPanel");
    auto* label = new QLabel(tr("Pinned:"), this);
    label->setToolTip(tr("Designs pinned with Design > Pin the design (Ctrl+P): drawn lighter on "
                         "the plots and the Bode plot, their columns in the gain table"));
    m_list = new QListWidget(this);
    m_list->setObjectName("pinsList");
    m_list->setFlow(QListView::LeftToRight);
    m_list->setWrapping(false);
    m_list->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_list->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_list->setIconSize(QSize(28, 12));
    m_list->setSpacing(2);
    m_list->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_list->setFixedHeight(fontMetrics().height() + 14);
    m_list->setToolTip(tr("Double-click or F2 renames a pin, Delete removes it"));
    m_list->installEventFilter(this);
    m_restore = new QPushButton(tr("Restore"), this);
    m_restore->setObjectName("restorePin");
    m_restore->setToolTip(tr("Make the selected pin the design being edited (Edit > Undo goes "
                             "back)"));
    m_remove = new QPushButton(tr("Remove"), this);
    m_remove->setObjectName("removePin");
    m_remove->setToolTip(tr("Remove the selected pin from the plots, the table and the Bode plot "
                            "(Delete)"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 0, 4, 2);
    layout->addWidget(label);
    layout->addWidget(m_list, 1);
    layout->addWidget(m_restore);
    layout->addWidget(m_remove);

    connect(m_pins, &Pins::changed, this, &PinsPanel::rebuild);
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (!m_rebuilding) {
            renamed(m_list->row(item), item->text());
        }
    });
    connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
        m_restore->setEnabled(row >= 0);
        m_remove->setEnabled(row >= 0);
    });
    connect(m_restore, &QPushButton::clicked, this, [this] {
        if (currentPin() >= 0) {
            emit restoreRequested(currentPin());
        }
    });
    connect(m_remove, &QPushButton::clicked, this, &PinsPanel::removeCurrent);
    rebuild();
}

int PinsPanel::currentPin() const {
    const int row = m_list->currentRow();
    return row >= 0 && row < m_pins->count() ? row : -1;
}

void PinsPanel::setCurrentPin(int index) { m_list->setCurrentRow(index); }

void PinsPanel::rebuild() {
    // In place when the pins are the same ones (a rename: this runs from the item's own
    // itemChanged(), which must not delete it); otherwise anew.
    bool same = m_list->count() == m_pins->count();
    for (int i = 0; same && i < m_list->count(); ++i) {
        same = m_list->item(i)->data(Qt::UserRole).toInt() == m_pins->pins()[std::size_t(i)].id;
    }
    const int wasId = currentPin() >= 0 ? m_list->currentItem()->data(Qt::UserRole).toInt() : 0;
    const int wasCount = m_list->count();
    m_rebuilding = true;
    if (!same) {
        m_list->clear();
    }
    int current = -1;
    for (int i = 0; i < m_pins->count(); ++i) {
        const Pin& pin = m_pins->pins()[static_cast<std::size_t>(i)];
        QListWidgetItem* item = same ? m_list->item(i) : new QListWidgetItem(m_list);
        if (!same) {
            item->setIcon(styleIcon(pin.slot));
            item->setFlags(item->flags() | Qt::ItemIsEditable);
            item->setData(Qt::UserRole, pin.id);
        }
        item->setText(pin.name);
        item->setToolTip(
            tr("%1 (%2): %3\nDouble-click or F2 renames it, Delete removes it")
                .arg(pin.name, pinStyleName(pin.slot),
                     QString::fromStdString(designCaption(pin.input(), CaptionSymbols::Window))));
        if (pin.id == wasId) {
            current = i;
        }
    }
    m_rebuilding = false;
    // The pin selected stays so; a new pin is selected; after a removal, the last one.
    if (current < 0 || m_pins->count() > wasCount) {
        current = m_pins->count() - 1;
    }
    if (m_list->currentRow() != current) {
        m_list->setCurrentRow(current);
    }
    m_restore->setEnabled(current >= 0);
    m_remove->setEnabled(current >= 0);
    setVisible(m_pins->count() > 0);
}

void PinsPanel::removeCurrent() {
    if (currentPin() >= 0) {
        m_pins->remove(currentPin());
    }
}

void PinsPanel::renamed(int row, const QString& name) {
    if (row < 0 || row >= m_pins->count()) {
        return;
    }
    const QString before = m_pins->pins()[static_cast<std::size_t>(row)].name;
    if (!m_pins->rename(row, name)) {
        const QString why =
            name.trimmed().isEmpty()
                ? tr("A pin needs a name: “%1” kept.").arg(before)
                : tr("Another pin is named “%1”: “%2” kept.").arg(name.simplified(), before);
        rebuild(); // back to the name it has
        emit refused(why);
    } else if (m_pins->pins()[static_cast<std::size_t>(row)].name != name) {
        rebuild(); // trimmed or cut (a rename to the same name sends no changed())
    }
}

bool PinsPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == m_list && event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        // While a name is edited its keys go to the editor, not to the list.
        if (key == Qt::Key_Delete || key == Qt::Key_Backspace) {
            removeCurrent();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace armtune::ui
