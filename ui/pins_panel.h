#pragma once

#include <QWidget>

class QListWidget;
class QPushButton;

namespace armtune::ui {

class Pins;

/// The pinned designs as one line under the plots, shown while there is any: each pin by its
/// name after a sample of its line style, Restore and Remove for the one selected. A double
/// click or F2 renames a pin, Delete removes it. It edits the Pins it is given; restoring is
/// the window's (restoreRequested()), which makes it an undoable step of the document.
class PinsPanel : public QWidget {
    Q_OBJECT
public:
    explicit PinsPanel(Pins* pins, QWidget* parent = nullptr);

    /// The list of pins ("pinsList"), one item a pin in the Pins' order.
    QListWidget* list() const { return m_list; }
    QPushButton* restoreButton() const { return m_restore; }
    QPushButton* removeButton() const { return m_remove; }
    /// The pin selected (its index in the Pins), or -1.
    int currentPin() const;
    void setCurrentPin(int index);

signals:
    /// Restore was asked for pin `index`.
    void restoreRequested(int index);
    /// A rename was refused: why, for the status line.
    void refused(const QString& why);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    /// The items from the Pins, the selection kept on the pin it was on.
    void rebuild();
    void removeCurrent();
    void renamed(int row, const QString& name);

    Pins* m_pins;
    QListWidget* m_list = nullptr;
    QPushButton* m_restore = nullptr;
    QPushButton* m_remove = nullptr;
    bool m_rebuilding = false;
};

} // namespace armtune::ui
