#pragma once

#include "evaluation.h"

#include <QColor>
#include <QObject>
#include <QPen>
#include <QString>

#include <memory>
#include <vector>

namespace armtune::ui {

/// One pinned design: a design kept beside the one being edited, to compare with it. It holds
/// the evaluation that was shown when it was pinned (its design is that evaluation's input), so
/// that the panels draw it without computing anything again.
struct Pin {
    int id = 0;   ///< unique while the window lives: a panel tells its pins apart by it
    int slot = 0; ///< 0 to Pins::kMaxPins - 1, the first free one: its line style
    QString name; ///< "A" to "D" at first; what the legend, the table and the list show
    std::shared_ptr<const Evaluation> evaluation; ///< never null

    /// The design pinned (what Restore puts back).
    const DesignInput& input() const { return evaluation->input; }
};

/// The pinned designs of the design window, at most kMaxPins, in the order they were pinned.
/// They are not part of the design or of its undo history: an edit, an undo or a new file
/// leaves them as they are, and only add(), rename(), remove() and clear() change them, each
/// followed by changed().
class Pins : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxPins = 4;
    /// A longer name is cut: it heads a column of the gain table and a legend entry.
    static constexpr int kMaxNameLength = 24;

    explicit Pins(QObject* parent = nullptr);

    const std::vector<Pin>& pins() const { return m_pins; }
    int count() const { return static_cast<int>(m_pins.size()); }
    bool isFull() const { return count() >= kMaxPins; }
    /// The index of the pin with `id`, or -1.
    int indexOf(int id) const;

    /// Pins `evaluation` under the first letter no pin is named ("A" for the first) in the
    /// first free slot, and returns its index; returns -1 and changes nothing when kMaxPins
    /// designs are pinned already or `evaluation` is null.
    int add(std::shared_ptr<const Evaluation> evaluation);
    /// Renames pin `index` to `name` trimmed and cut to kMaxNameLength characters. Returns
    /// false and changes nothing for an index out of range, an empty name or the name of
    /// another pin (two pins of one name could not be told apart in a legend).
    bool rename(int index, const QString& name);
    /// Removes pin `index`; false for an index out of range.
    bool remove(int index);
    /// Removes every pin.
    void clear();

signals:
    /// A pin was added, renamed or removed.
    void changed();

private:
    std::vector<Pin> m_pins;
    int m_nextId = 1;
};

/// The lighter tone a pinned design's curves of controller c are drawn in: its colour halfway
/// to white, so that the current design's curves stand out.
QColor pinnedColor(Controller c);
/// The pen of a pinned curve of controller c: pinnedColor(c), dashed in the pattern of `slot`
/// (long dashes, dots, dash-dot, dash-dot-dot), so that two pins of one controller differ.
QPen pinnedPen(Controller c, int slot, double width = 1.3);
/// The pen of a pin's legend entry: its slot's pattern in grey (the curves' colours are their
/// controllers').
QPen pinLegendPen(int slot, double width = 1.3);
/// The line style of `slot` in words ("dashed", "dotted", "dash-dot", "dash-dot-dot").
QString pinStyleName(int slot);
/// The background of a pinned design's cells in the gain table: a light grey that sets its
/// columns apart from the current design's.
QColor pinnedCellBackground();
/// "A (pinned)": a pin's legend entry.
QString pinLegendName(const QString& name);

} // namespace armtune::ui
