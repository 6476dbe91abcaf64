#include "paper_panel.h"
#include "colors.h"

#include "format.h"
#include "paper_reference.h"

#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace armtune::ui {

PaperPanel::PaperPanel(QWidget* parent) : QWidget(parent) {
    m_intro = new QLabel(this);
    m_intro->setWordWrap(true);
    m_table = new QTableWidget(0, 4, this);
    m_table->setObjectName("paperTable");
    m_table->setHorizontalHeaderLabels({tr("Quantity"), tr("Printed"), tr("ArmTune"), tr("Note")});
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(3, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    // A note wraps onto as many lines as it needs: "…" hid the errata (issue 11.15).
    m_table->setWordWrap(true);
    m_table->setTextElideMode(Qt::ElideNone);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    auto* load = new QPushButton(tr("Load the paper's example"), this);
    load->setObjectName("loadPaperExample");
    load->setToolTip(tr("m = 1/g, l = 0.3 m, T = 0.1 s, θr = θ0 = 0.5 rad, Q = diag(4, 1), R = 1"));
    connect(load, &QPushButton::clicked, this, &PaperPanel::loadPaperExample);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_intro);
    layout->addWidget(m_table, 1);
    layout->addWidget(load, 0, Qt::AlignLeft);
}

void PaperPanel::setEvaluation(const Evaluation& e) {
    const std::vector<PaperComparison> rows = comparePaper(e.input, e.design);
    if (rows.empty()) {
        m_intro->setText(tr("The paper's printed numbers are for its example (linearized at the "
                            "setpoint θ0 = θr = 0.5 rad, T = 0.1 s, Q = diag(4, 1), R = 1); this "
                            "design differs, so there is nothing to compare."));
    } else {
        m_intro->setText(tr("Soliman & Zaher's printed values and ArmTune's, for the paper's "
                            "example. Errata are marked; eq. (13) also uses F = G⁻¹X_f where "
                            "D = G⁻²X_f is meant (same value for a target at rest)."));
    }
    m_table->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
        const PaperComparison& r = rows[static_cast<std::size_t>(i)];
        const QString note =
            (r.erratum ? tr("Erratum: ") : QString()) + QString::fromStdString(r.note);
        const QString cells[4] = {QString::fromStdString(r.quantity), formatValue(r.printed, 6),
                                  formatValue(r.computed, 10), note};
        for (int c = 0; c < 4; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setToolTip(cells[c]);
            if (r.erratum) {
                item->setBackground(colors::erratum());
            }
            m_table->setItem(i, c, item);
        }
    }
}

} // namespace armtune::ui
