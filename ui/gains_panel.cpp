#include "gains_panel.h"

#include "colors.h"
#include "format.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace armtune::ui {

namespace {
// Columns in this order.
const Controller kColumns[] = {Controller::Deadbeat, Controller::Lqr, Controller::LqrFinite,
                               Controller::None};
int column(Controller c) {
    for (int i = 0; i < 4; ++i) {
        if (kColumns[i] == c) {
            return i;
        }
    }
    return 0;
}
} // namespace

GainsPanel::GainsPanel(QWidget* parent) : QWidget(parent) {
    const std::pair<const char*, const char*> rows[] = {
        {"K1", "K1 (N m/rad)"},
        {"K2", "K2 (N m s/rad)"},
        {"feed-forward", "Feed-forward (N m)"},
        {"pole 1", "Closed-loop pole 1"},
        {"pole 2", "Closed-loop pole 2"},
        {"settling", "Settling time, 2 % (s)"},
        {"rise", "Rise time 10–90 % (s)"},
        {"overshoot", "Overshoot (%)"},
        {"steady-state error", "Steady-state error (rad)"},
        {"peak |u|", "Peak |u| (N m)"},
        {"cost J", "Cost J, eq. (17)"},
        {"recovery", "Recovery after disturbances (s)"},
        {"diagnostic", "Diagnostic"},
    };
    m_table = new QTableWidget(static_cast<int>(std::size(rows)), 4, this);
    m_table->setObjectName("gainsTable");
    QStringList labels;
    for (const auto& [key, label] : rows) {
        m_rowKeys << QString::fromLatin1(key);
        labels << QString::fromUtf8(label);
    }
    m_table->setVerticalHeaderLabels(labels);
    m_table->setHorizontalHeaderLabels({tr("Time-optimal"), tr("LQR"), tr("LQR, N steps"),
                                        tr("Uncontrolled")});
    for (int c = 0; c < 4; ++c) {
        auto* h = m_table->horizontalHeaderItem(c);
        h->setForeground(controllerColor(kColumns[c]));
        h->setToolTip(controllerName(kColumns[c]));
    }
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Sized once per evaluation (ResizeToContents would re-measure on every cell change).
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_table->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 8);
    m_table->setWordWrap(false);
    m_table->setToolTip(tr("Gains of u = u_ff − K1 θ − K2 ω and the metrics of each response"));

    m_plantLabel = new QLabel(this);
    m_errors = new QLabel(this);
    m_errors->setObjectName("controllerErrors");
    m_errors->setWordWrap(true);
    m_errors->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_errors->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_errors->hide();
    m_warnings = new QLabel(this);
    m_warnings->setObjectName("designWarnings");
    m_warnings->setWordWrap(true);
    m_warnings->setStyleSheet(QStringLiteral("color: #8a4b00;"));
    m_warnings->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_warnings->hide();

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_plantLabel);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_errors);
    layout->addWidget(m_warnings);
}

void GainsPanel::setEvaluation(const Evaluation& e, Plant metricsPlant) {
    m_plantLabel->setText(tr("Metrics of the responses on the %1.").arg(plantName(metricsPlant)));
    auto set = [this](const QString& row, Controller c, const QString& text,
                      const QString& tip = QString()) {
        const int r = static_cast<int>(m_rowKeys.indexOf(row));
        QTableWidgetItem* item = m_table->item(r, column(c));
        if (!item) {
            item = new QTableWidgetItem;
            m_table->setItem(r, column(c), item);
        }
        item->setText(text);
        item->setToolTip(tip.isEmpty() ? text : tip);
    };
    const Design& d = e.design;
    m_error = {};
    m_error[static_cast<int>(Controller::Deadbeat)] = QString::fromStdString(d.deadbeat.error);
    m_error[static_cast<int>(Controller::Lqr)] = QString::fromStdString(d.lqr.error);
    m_error[static_cast<int>(Controller::LqrFinite)] = QString::fromStdString(d.finiteLqr.error);

    const QString dash = QStringLiteral("–");
    // Gains.
    if (d.deadbeat.ok()) {
        const DeadbeatDesign& db = *d.deadbeat.value;
        set("K1", Controller::Deadbeat, formatValue(db.K(0)));
        set("K2", Controller::Deadbeat, formatValue(db.K(1)));
        set("feed-forward", Controller::Deadbeat, formatValue(db.feedForward), tr("R = u_ss + K1 θr"));
        set("pole 1", Controller::Deadbeat, formatComplex(db.poles[0], 3));
        set("pole 2", Controller::Deadbeat, formatComplex(db.poles[1], 3));
        set("diagnostic", Controller::Deadbeat,
            tr("controllability %1").arg(formatValue(db.controllability, 3)),
            tr("|det[H GH]| / (C2² T³): 1 for a free mass, 0 at singular sampling; "
               "cond([H GH]) = %1").arg(formatValue(db.conditionNumber, 3)));
    } else {
        for (const char* r : {"K1", "K2", "feed-forward", "pole 1", "pole 2"}) {
            set(r, Controller::Deadbeat, dash);
        }
        set("diagnostic", Controller::Deadbeat, tr("not designed"), error(Controller::Deadbeat));
    }
    if (d.lqr.ok()) {
        const LqrDesign& l = *d.lqr.value;
        set("K1", Controller::Lqr, formatValue(l.K(0)));
        set("K2", Controller::Lqr, formatValue(l.K(1)));
        set("feed-forward", Controller::Lqr, formatValue(l.feedForward), tr("u_ff = u_ss + K1 θr"));
        set("pole 1", Controller::Lqr, formatComplex(l.poles[0]));
        set("pole 2", Controller::Lqr, formatComplex(l.poles[1]));
        set("diagnostic", Controller::Lqr, tr("DARE residual %1").arg(formatValue(l.residual, 2)),
            tr("Relative residual of the discrete algebraic Riccati equation"));
    } else {
        for (const char* r : {"K1", "K2", "feed-forward", "pole 1", "pole 2"}) {
            set(r, Controller::Lqr, dash);
        }
        set("diagnostic", Controller::Lqr, tr("not designed"), error(Controller::Lqr));
    }
    if (d.finiteLqr.ok()) {
        const FiniteHorizonLqr& f = *d.finiteLqr.value;
        set("K1", Controller::LqrFinite, formatValue(f.gains.front()(0)));
        set("K2", Controller::LqrFinite, formatValue(f.gains.front()(1)));
        set("feed-forward", Controller::LqrFinite, formatValue(f.feedForward.front()));
        set("pole 1", Controller::LqrFinite, dash, tr("time-varying"));
        set("pole 2", Controller::LqrFinite, dash, tr("time-varying"));
        set("diagnostic", Controller::LqrFinite,
            d.lqr.ok() ? tr("|F(0) − P|/|P| = %1")
                             .arg(formatValue((f.F0 - d.lqr.value->P).norm() / d.lqr.value->P.norm(), 2))
                       : tr("N = %1").arg(f.horizon()));
    } else {
        for (const char* r : {"K1", "K2", "feed-forward", "pole 1", "pole 2", "diagnostic"}) {
            set(r, Controller::LqrFinite, dash);
        }
    }
    set("K1", Controller::None, dash);
    set("K2", Controller::None, dash);
    set("feed-forward", Controller::None, formatValue(d.holdingTorque), tr("step torque u = u_ss"));
    set("pole 1", Controller::None, dash);
    set("pole 2", Controller::None, dash);
    set("diagnostic", Controller::None, tr("open loop"));

    // Metrics on the chosen plant.
    for (Controller c : kControllers) {
        const Response& r = e.response(c, metricsPlant);
        if (!r.result.ok()) {
            for (const char* row : {"settling", "rise", "overshoot", "steady-state error",
                                    "peak |u|", "cost J", "recovery"}) {
                set(row, c, dash);
            }
            continue;
        }
        const ResponseMetrics& m = r.metrics;
        set("settling", c, formatOptional(m.settlingTime, 4));
        set("rise", c, formatOptional(m.riseTime, 4));
        set("overshoot", c, formatOptional(m.overshoot, 3));
        set("steady-state error", c, formatOptional(m.steadyStateError, 3));
        QString peak = formatValue(m.peakTorque, 5);
        if (e.input.simulation.limitTorque) {
            peak += QStringLiteral(" (u_max %1)").arg(formatValue(e.input.simulation.maxTorque, 4));
        }
        set("peak |u|", c, peak);
        set("cost J", c, formatValue(m.cost, 5));
        QStringList rec;
        for (const auto& t : m.recoveryTimes) {
            rec << formatOptional(t, 3);
        }
        set("recovery", c, rec.isEmpty() ? dash : rec.join(QStringLiteral(" / ")));
        if (r.result.value->status == SimulationStatus::Diverged) {
            set("diagnostic", c, tr("diverged"), QString::fromStdString(r.result.value->message));
        }
    }
    QStringList errors;
    for (Controller c : {Controller::Deadbeat, Controller::Lqr, Controller::LqrFinite}) {
        const QString& err = m_error[static_cast<int>(c)];
        if (!err.isEmpty()) {
            errors << QStringLiteral("<b>%1:</b> %2").arg(controllerName(c), err.toHtmlEscaped());
        }
    }
    m_table->resizeColumnsToContents();
    m_errors->setText(errors.join(QStringLiteral("<br>")));
    m_errors->setVisible(!errors.isEmpty());
    // Results that lose digits, a barely stable loop, a torque limit that cannot hold the arm,
    // a response that diverged: said in words, not only as numbers in the table.
    QStringList warnings;
    for (const std::string& w : e.warnings()) {
        warnings << QStringLiteral("⚠ ") + QString::fromStdString(w).toHtmlEscaped();
    }
    m_warnings->setText(warnings.join(QStringLiteral("<br>")));
    m_warnings->setVisible(!warnings.isEmpty());
}

QStringList GainsPanel::warnings() const {
    return m_warnings->isHidden() ? QStringList()
                                  : m_warnings->text().split(QStringLiteral("<br>"));
}

QString GainsPanel::cell(const QString& row, Controller c) const {
    const QTableWidgetItem* item = m_table->item(static_cast<int>(m_rowKeys.indexOf(row)), column(c));
    return item ? item->text() : QString();
}

QString GainsPanel::error(Controller c) const { return m_error[static_cast<int>(c)]; }

} // namespace armtune::ui
