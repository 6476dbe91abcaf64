#include "report_detail.h"

#include "number_format.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace armtune {

namespace report_detail {

namespace {

/// The quantities of one controller's margins: (name, value, unit), "-" where none.
std::vector<Row> marginQuantities(const char* controller, const LoopMargins& m) {
    std::vector<Row> rows;
    auto add = [&](const std::string& q, const std::string& v, const char* u) {
        rows.push_back({std::string("margins (") + controller + ")", q, v, u});
    };
    add("closed loop", m.stable ? "stable" : "unstable", "");
    add("gain margin", opt(m.gainMargin), "");
    add("gain margin frequency", opt(m.gainMarginFrequency), "rad/s");
    add("lower gain margin", opt(m.lowerGainMargin), "");
    add("lower gain margin frequency", opt(m.lowerGainMarginFrequency), "rad/s");
    add("phase margin", opt(m.phaseMargin), "deg");
    add("phase margin frequency", opt(m.phaseMarginFrequency), "rad/s");
    for (std::size_t i = 0; i < m.crossovers.size(); ++i) {
        const std::string crossover = "crossover " + std::to_string(i + 1);
        add(crossover + " frequency", num(m.crossovers[i].frequency), "rad/s");
        add(crossover + " phase margin", num(m.crossovers[i].phaseMargin), "deg");
    }
    add("delay margin", opt(m.delayMargin), "s");
    add("delay margin", opt(m.delayMarginSamples), "samples");
    add("peak sensitivity Ms", num(m.sensitivityPeak), "");
    rows.back().texQuantity = "peak sensitivity $M_s$";
    add("peak sensitivity frequency", num(m.sensitivityPeakFrequency), "rad/s");
    add("modulus margin 1/Ms", num(m.modulusMargin), "");
    rows.back().texQuantity = "modulus margin $1/M_s$";
    return rows;
}

std::string cell(const std::optional<double>& x) { return x ? formatExact(*x) : ""; }

std::string marginsCsv(const ControllerMargins& margins) {
    // One value a cell: a column pair for each gain crossover, as many as the loop with the
    // most has (empty cells for the other).
    std::size_t crossovers = 0;
    for (const std::optional<LoopMargins>* m : {&margins.deadbeat, &margins.lqr}) {
        crossovers = *m ? std::max(crossovers, (*m)->crossovers.size()) : crossovers;
    }
    std::ostringstream out;
    out << "controller,stable,gain_margin,gain_margin_frequency,lower_gain_margin,"
           "lower_gain_margin_frequency,phase_margin,phase_margin_frequency,delay_margin,"
           "delay_margin_samples,sensitivity_peak,sensitivity_peak_frequency,modulus_margin";
    for (std::size_t i = 1; i <= crossovers; ++i) {
        out << ",crossover_" << i << "_frequency,crossover_" << i << "_phase_margin";
    }
    out << '\n';
    auto row = [&out, crossovers](const char* name, const LoopMargins& m) {
        out << name << ',' << (m.stable ? "true" : "false") << ',' << cell(m.gainMargin) << ','
            << cell(m.gainMarginFrequency) << ',' << cell(m.lowerGainMargin) << ','
            << cell(m.lowerGainMarginFrequency) << ',' << cell(m.phaseMargin) << ','
            << cell(m.phaseMarginFrequency) << ',' << cell(m.delayMargin) << ','
            << cell(m.delayMarginSamples) << ',' << formatExact(m.sensitivityPeak) << ','
            << formatExact(m.sensitivityPeakFrequency) << ',' << formatExact(m.modulusMargin);
        for (std::size_t i = 0; i < crossovers; ++i) {
            if (i < m.crossovers.size()) {
                out << ',' << formatExact(m.crossovers[i].frequency) << ','
                    << formatExact(m.crossovers[i].phaseMargin);
            } else {
                out << ",,";
            }
        }
        out << '\n';
    };
    if (margins.deadbeat) {
        row("deadbeat", *margins.deadbeat);
    }
    if (margins.lqr) {
        row("lqr", *margins.lqr);
    }
    return out.str();
}

std::string marginsMarkdown(const ControllerMargins& margins) {
    std::vector<Row> rows;
    addMarginRows(margins, rows);
    std::string out = "# ArmTune stability margins\n\n" +
                      markdownRow({"section", "quantity", "value", "unit"}) + markdownRule(4);
    for (const Row& r : rows) {
        out += markdownRow({r.section, r.quantity, r.value, r.unit});
    }
    return out;
}

} // namespace

void addMarginRows(const ControllerMargins& margins, std::vector<Row>& rows) {
    for (Controller c : kControllers) {
        if (const auto& m = margins.of(c)) {
            const std::vector<Row> more = marginQuantities(toString(c), *m);
            rows.insert(rows.end(), more.begin(), more.end());
        }
    }
}

std::string robustnessCsv(const std::vector<RobustnessRow>& rows) {
    std::ostringstream out;
    out << "mass_ratio,length_ratio,payload_ratio,friction,delay,controller,stable,settling_time,"
           "overshoot,peak_torque,cost,gain_margin,phase_margin,delay_margin\n";
    for (const RobustnessRow& r : rows) {
        out << formatExact(r.massRatio) << ',' << formatExact(r.lengthRatio) << ','
            << formatExact(r.payloadRatio) << ',' << formatExact(r.friction) << ','
            << formatExact(r.delay) << ',' << toString(r.controller) << ','
            << (r.stable ? "true" : "false") << ',' << cell(r.settlingTime) << ','
            << cell(r.overshoot) << ',' << formatExact(r.peakTorque) << ',' << formatExact(r.cost)
            << ',' << cell(r.gainMargin) << ',' << cell(r.phaseMargin) << ',' << cell(r.delayMargin)
            << '\n';
    }
    return out.str();
}

} // namespace report_detail

std::string robustnessReport(const std::vector<RobustnessRow>& rows,
                             const MonteCarloResult* monteCarlo, ReportFormat format) {
    if (format == ReportFormat::Csv) {
        return report_detail::robustnessCsv(rows);
    }
    if (format == ReportFormat::Json) {
        return report_detail::robustnessJson(rows, monteCarlo);
    }
    throw std::invalid_argument("robustnessReport: robustness is written as csv or json");
}

std::string monteCarloSummaryText(const MonteCarloResult& result) {
    std::string text;
    for (const auto& [name, s] :
         {std::pair{"deadbeat", &result.deadbeat}, std::pair{"lqr", &result.lqr}}) {
        if (!*s) {
            continue;
        }
        const MonteCarloSummary& m = **s;
        auto opt = [](const std::optional<double>& x, const char* unit) {
            return x ? formatNumber(*x, 4) + unit : std::string("none");
        };
        text += std::string(name) + ": " + formatNumber(100.0 * m.fractionStable, 4) + " % of " +
                std::to_string(m.arms) + " arms stable; settling time median " +
                opt(m.medianSettlingTime, " s") + ", 95 % " + opt(m.p95SettlingTime, " s") +
                "; peak |u| median " + formatNumber(m.medianPeakTorque, 4) + " N m, 95 % " +
                formatNumber(m.p95PeakTorque, 4) + " N m; worst gain margin " +
                opt(m.worstGainMargin, "") + ", phase margin " + opt(m.worstPhaseMargin, " deg") +
                ", delay margin " + opt(m.worstDelayMargin, " s") + "\n";
    }
    return text;
}

std::string marginsReport(const ControllerMargins& margins, ReportFormat format) {
    switch (format) {
    case ReportFormat::Json:
        return report_detail::marginsJson(margins);
    case ReportFormat::Csv:
        return report_detail::marginsCsv(margins);
    case ReportFormat::Markdown:
        return report_detail::marginsMarkdown(margins);
    case ReportFormat::Latex:
    case ReportFormat::Header:
    case ReportFormat::Octave:
    case ReportFormat::Python:
        break;
    }
    throw std::invalid_argument("marginsReport: margins are written as json, csv or markdown");
}

} // namespace armtune
