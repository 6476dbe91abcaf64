#pragma once

#include "simulation.h"

#include <QColor>

namespace armtune::ui {

/// Fixed, colour-blind-safe colours (Okabe-Ito) for the four responses.
inline QColor controllerColor(Controller c) {
    switch (c) {
    case Controller::None:
        return QColor(0x55, 0x55, 0x55); // grey: the uncontrolled arm
    case Controller::Deadbeat:
        return QColor(0xE6, 0x9F, 0x00); // orange
    case Controller::Lqr:
        return QColor(0x00, 0x72, 0xB2); // blue
    case Controller::LqrFinite:
        return QColor(0x00, 0x9E, 0x73); // green
    }
    return Qt::black;
}

/// User-facing names.
inline QString controllerName(Controller c) {
    switch (c) {
    case Controller::None:
        return QStringLiteral("Uncontrolled");
    case Controller::Deadbeat:
        return QStringLiteral("Time-optimal (deadbeat)");
    case Controller::Lqr:
        return QStringLiteral("LQR (Pontryagin)");
    case Controller::LqrFinite:
        return QStringLiteral("LQR, finite horizon");
    }
    return {};
}

inline QString plantName(Plant p) {
    return p == Plant::Linear ? QStringLiteral("linear model") : QStringLiteral("nonlinear arm");
}

} // namespace armtune::ui
