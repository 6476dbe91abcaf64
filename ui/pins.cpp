#include "pins.h"

#include "colors.h"

#include <algorithm>
#include <array>

namespace armtune::ui {

namespace {

/// The dash patterns of the slots, in pen widths: each unlike the others and unlike Qt's
/// DashLine, which draws the linear model when both plants are shown.
const std::array<QVector<qreal>, Pins::kMaxPins> kPatterns = {
    QVector<qreal>{7.0, 3.0},
    QVector<qreal>{1.0, 2.0},
    QVector<qreal>{6.0, 2.5, 1.0, 2.5},
    QVector<qreal>{6.0, 2.0, 1.0, 2.0, 1.0, 2.0},
};

int clampSlot(int slot) { return std::clamp(slot, 0, Pins::kMaxPins - 1); }

} // namespace

Pins::Pins(QObject* parent) : QObject(parent) {}

int Pins::indexOf(int id) const {
    for (int i = 0; i < count(); ++i) {
        if (m_pins[static_cast<std::size_t>(i)].id == id) {
            return i;
        }
    }
    return -1;
}

int Pins::add(std::shared_ptr<const Evaluation> evaluation) {
    if (isFull() || !evaluation) {
        return -1;
    }
    auto taken = [this](auto pred) { return std::any_of(m_pins.begin(), m_pins.end(), pred); };
    Pin pin;
    pin.id = m_nextId++;
    while (taken([&pin](const Pin& p) { return p.slot == pin.slot; })) {
        ++pin.slot;
    }
    for (char letter = 'A'; letter <= 'Z'; ++letter) {
        const QString name(QLatin1Char{letter});
        if (!taken([&name](const Pin& p) { return p.name == name; })) {
            pin.name = name;
            break;
        }
    }
    pin.evaluation = std::move(evaluation);
    m_pins.push_back(std::move(pin));
    emit changed();
    return count() - 1;
}

bool Pins::rename(int index, const QString& name) {
    if (index < 0 || index >= count()) {
        return false;
    }
    const QString clean = name.simplified().left(kMaxNameLength).trimmed();
    if (clean.isEmpty()) {
        return false;
    }
    for (int i = 0; i < count(); ++i) {
        if (i != index && m_pins[static_cast<std::size_t>(i)].name == clean) {
            return false;
        }
    }
    Pin& pin = m_pins[static_cast<std::size_t>(index)];
    if (pin.name != clean) {
        pin.name = clean;
        emit changed();
    }
    return true;
}

bool Pins::remove(int index) {
    if (index < 0 || index >= count()) {
        return false;
    }
    m_pins.erase(m_pins.begin() + index);
    emit changed();
    return true;
}

void Pins::clear() {
    if (m_pins.empty()) {
        return;
    }
    m_pins.clear();
    emit changed();
}

QColor pinnedColor(Controller c) {
    const QColor base = controllerColor(c);
    auto half = [](int v) { return (v + 255) / 2; };
    return QColor(half(base.red()), half(base.green()), half(base.blue()));
}

QPen pinnedPen(Controller c, int slot, double width) {
    QPen pen(pinnedColor(c), width);
    pen.setDashPattern(kPatterns[static_cast<std::size_t>(clampSlot(slot))]);
    return pen;
}

QPen pinLegendPen(int slot, double width) {
    QPen pen(colors::guide(), width);
    pen.setDashPattern(kPatterns[static_cast<std::size_t>(clampSlot(slot))]);
    return pen;
}

QString pinStyleName(int slot) {
    switch (clampSlot(slot)) {
    case 0:
        return Pins::tr("dashed");
    case 1:
        return Pins::tr("dotted");
    case 2:
        return Pins::tr("dash-dot");
    default:
        return Pins::tr("dash-dot-dot");
    }
}

QColor pinnedCellBackground() { return QColor(0xF2, 0xF2, 0xF2); }

QString pinLegendName(const QString& name) { return Pins::tr("%1 (pinned)").arg(name); }

} // namespace armtune::ui
