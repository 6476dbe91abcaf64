#pragma once

#include "evaluation.h"
#include "simulation.h"

#include <algorithm>

#include <QColor>

namespace armtune::ui {

/// True when kControllers lists the controllers in the enum's order: the window's per-controller
/// arrays are of kControllers.size() and indexed by static_cast<std::size_t>(c).
constexpr bool controllersInEnumOrder() {
    for (std::size_t i = 0; i < kControllers.size(); ++i) {
        if (static_cast<std::size_t>(kControllers[i]) != i) {
            return false;
        }
    }
    return true;
}
static_assert(controllersInEnumOrder());

/// One of the paper's four (always designed) rather than a controller beyond it (designed
/// while its switch is on).
inline bool isPaperController(Controller c) {
    return std::find(kPaperControllers.begin(), kPaperControllers.end(), c) !=
           kPaperControllers.end();
}

/// The other colours of the window and the figures, each named for its role.
namespace colors {
inline QColor reference() { return Qt::black; } ///< setpoint and zero lines
inline QColor guide() { return Qt::gray; }      ///< the unit circle, unknown states
inline QColor legendBackground() { return QColor(255, 255, 255, 220); }
inline QColor labelBackground() { return QColor(255, 255, 255, 200); }
inline QColor cursor() { return QColor(200, 0, 0); }                ///< the time cursor
inline QColor disturbance() { return QColor(150, 0, 150); }         ///< disturbance markers
inline QColor disturbanceSpan() { return QColor(150, 0, 150, 28); } ///< a pulse's width
inline QColor torqueLimit() { return QColor(200, 60, 0); }          ///< the +-u_max lines
inline QColor erratum() { return QColor(255, 236, 200); }           ///< the paper's wrong numbers
inline QColor error() { return QColor(0xb0, 0x00, 0x20); }          ///< error texts
inline QColor warning() { return QColor(0x8a, 0x4b, 0x00); }        ///< warning texts
inline QColor requirement() { return QColor(0x20, 0x80, 0x40); }    ///< requirement bounds
inline QColor pass() { return QColor(0x1a, 0x6e, 0x2e); }           ///< a requirement that holds
inline QColor fail() { return QColor(0xb0, 0x00, 0x20); }           ///< one that fails
/// "color: #rrggbb;" for a label's style sheet.
inline QString textStyle(const QColor& c) { return QStringLiteral("color: %1;").arg(c.name()); }
} // namespace colors

/// Fixed, colour-blind-safe colours for the responses: Okabe-Ito for the paper's four and for
/// the delay-compensated and integral laws (each next to the colour of the law it extends),
/// Paul Tol's wine and teal for the minimum-time and scheduled laws.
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
    case Controller::DeadbeatDelay:
        return QColor(0xD5, 0x5E, 0x00); // vermillion, beside the deadbeat's orange
    case Controller::LqrDelay:
        return QColor(0x56, 0xB4, 0xE9); // sky blue, beside the LQR's blue
    case Controller::Lqi:
        return QColor(0xCC, 0x79, 0xA7); // reddish purple
    case Controller::MinTime:
        return QColor(0x88, 0x22, 0x55); // wine
    case Controller::Scheduled:
        return QColor(0x44, 0xAA, 0x99); // teal
    }
    return colors::reference();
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
    default:
        break;
    }
    return QString::fromUtf8(controllerWords(c)); // beyond the paper: core's words
}

/// The same, in one word, for a legend in a narrow dock (the colours match the long names').
inline QString controllerShortName(Controller c) {
    switch (c) {
    case Controller::Deadbeat:
        return QStringLiteral("Deadbeat");
    case Controller::Lqr:
        return QStringLiteral("LQR");
    case Controller::DeadbeatDelay:
        return QStringLiteral("Deadbeat+τ");
    case Controller::LqrDelay:
        return QStringLiteral("LQR+τ");
    case Controller::Lqi:
        return QStringLiteral("LQI");
    case Controller::Scheduled:
        return QStringLiteral("Scheduled");
    default:
        return controllerName(c);
    }
}

inline QString plantName(Plant p) {
    return p == Plant::Linear ? QStringLiteral("linear model") : QStringLiteral("nonlinear arm");
}

} // namespace armtune::ui
