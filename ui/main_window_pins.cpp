// The pinned designs in the design window: Design > Pin the design, the pins' line under the
// plots (restore, rename, remove) and the panels that draw them.

#include "main_window.h"

#include "document.h"
#include "gains_panel.h"
#include "loop_panel.h"
#include "pins.h"
#include "pins_panel.h"
#include "response_plots.h"

namespace armtune::ui {

void MainWindow::connectPins() {
    connect(m_pins, &Pins::changed, this, [this] {
        m_plots->setPins(m_pins->pins());
        m_gains->setPins(m_pins->pins(), metricsPlant());
        m_loop->setPins(m_pins->pins());
    });
    connect(m_pinsPanel, &PinsPanel::restoreRequested, this, &MainWindow::restorePin);
    connect(m_pinsPanel, &PinsPanel::refused, this,
            [this](const QString& why) { showStatus(why, true); });
}

bool MainWindow::pinDesign() {
    if (m_pins->isFull()) {
        showStatus(tr("Not pinned: %1 designs are pinned already, the most there can be. Remove "
                      "one first (select it under the plots, then Remove or Delete).")
                       .arg(Pins::kMaxPins),
                   true);
        return false;
    }
    const int index = m_pins->add(m_shown);
    showStatus(tr("Pinned the design as “%1”: it stays on the plots, in the gain table and on the "
                  "Bode plot while you edit (double-click its name under the plots to rename "
                  "it).")
                   .arg(m_pins->pins()[static_cast<std::size_t>(index)].name));
    return true;
}

void MainWindow::restorePin(int index) {
    if (index < 0 || index >= m_pins->count()) {
        return;
    }
    const Pin& pin = m_pins->pins()[static_cast<std::size_t>(index)];
    if (pin.input() == m_document->input()) {
        showStatus(tr("The design is pin “%1” already.").arg(pin.name));
        return;
    }
    const QString name = pin.name; // the replace below re-evaluates, which may show a status
    m_document->replace(pin.input(), tr("to pin “%1”").arg(name));
    showStatus(tr("Restored pin “%1” (Edit > Undo goes back).").arg(name));
}

} // namespace armtune::ui
