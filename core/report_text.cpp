#include "report_detail.h"

#include "accuracy.h"
#include "number_format.h"
#include "paper_reference.h"

#include <algorithm>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace armtune::report_detail {

namespace {

std::string designCsv(const Evaluation& e, const std::vector<Row>& rows,
                      const std::vector<PaperComparison>& paper) {
    std::ostringstream out;
    out << "section,quantity,value,unit\n";
    for (const Row& r : rows) {
        out << csvField(r.section) << ',' << csvField(r.quantity) << ',' << csvField(r.value) << ','
            << csvField(r.unit) << '\n';
    }
    const std::vector<std::string> header = metricsHeader();
    for (const Response& s : e.responses) {
        const std::vector<std::string> cells = metricsCells(s);
        const std::string section =
            std::string("response ") + toString(s.controller) + " " + toString(s.plant);
        for (std::size_t i = 2; i < cells.size(); ++i) {
            out << csvField(section) << ',' << csvField(header[i]) << ',' << csvField(cells[i])
                << ",\n";
        }
    }
    for (const PaperComparison& p : paper) {
        out << "paper," << csvField(p.quantity + " printed") << ',' << num(p.printed) << ",\n";
    }
    return out.str();
}

std::string designMarkdown(const Evaluation& e, const std::vector<Row>& rows,
                           const std::vector<PaperComparison>& paper) {
    std::ostringstream out;
    out << "# ArmTune design\n";
    std::string section;
    for (const Row& r : rows) {
        if (r.section != section) {
            section = r.section;
            out << "\n## " << section << "\n\n| quantity | value | unit |\n|---|---|---|\n";
        }
        out << markdownRow({r.quantity, r.value, r.unit});
    }
    out << "\n## responses\n\n"
        << markdownRow(metricsHeader()) << markdownRule(metricsHeader().size());
    for (const Response& s : e.responses) {
        out << markdownRow(metricsCells(s));
    }
    for (const Response& s : e.responses) {
        if (s.result.ok() && !s.result.value->message.empty()) {
            out << "\n" << s.result.value->message << "\n";
        }
    }
    if (!paper.empty()) {
        out << "\n## the paper's printed values\n\n"
            << markdownRow({"quantity", "printed", "computed", "note"}) << markdownRule(4);
        for (const PaperComparison& p : paper) {
            out << markdownRow({p.quantity, num(p.printed), num(p.computed),
                                (p.erratum ? "erratum: " : "") + p.note});
        }
    }
    return out.str();
}

std::string designLatex(const Evaluation& e, const std::vector<Row>& rows) {
    std::ostringstream out;
    // LaTeX (booktabs)
    out << "% ArmTune design report; needs \\usepackage{booktabs}\n"
        << "\\begin{tabular}{llll}\n\\toprule\nsection & quantity & value & unit \\\\\n\\midrule\n";
    std::string section;
    for (const Row& r : rows) {
        if (!section.empty() && r.section != section) {
            out << "\\midrule\n";
        }
        section = r.section;
        out << latexEscape(r.section) << " & " << latexEscape(r.quantity) << " & "
            << latexEscape(r.value) << " & " << latexEscape(r.unit) << " \\\\\n";
    }
    out << "\\bottomrule\n\\end{tabular}\n\n";
    const std::vector<std::string> header = metricsHeader();
    out << "\\begin{tabular}{" << std::string(header.size(), 'l') << "}\n\\toprule\n";
    for (std::size_t i = 0; i < header.size(); ++i) {
        out << (i ? " & " : "") << latexEscape(header[i]);
    }
    out << " \\\\\n\\midrule\n";
    for (const Response& s : e.responses) {
        const std::vector<std::string> cells = metricsCells(s);
        for (std::size_t i = 0; i < cells.size(); ++i) {
            out << (i ? " & " : "") << latexEscape(cells[i]);
        }
        out << " \\\\\n";
    }
    out << "\\bottomrule\n\\end{tabular}\n";
    return out.str();
}

} // namespace

std::string designText(const Evaluation& e, ReportFormat format) {
    const std::vector<Row> rows = designRows(e);
    const std::vector<PaperComparison> paper = comparePaper(e.input, e.design);
    switch (format) {
    case ReportFormat::Csv:
        return designCsv(e, rows, paper);
    case ReportFormat::Markdown:
        return designMarkdown(e, rows, paper);
    case ReportFormat::Latex:
        return designLatex(e, rows);
    case ReportFormat::Json:
    case ReportFormat::Header:
        break;
    }
    throw std::invalid_argument("designText: not a text format");
}

std::string simulationText(const SimulationResult& r, ReportFormat format) {
    std::ostringstream out;
    const std::size_t n = r.time.size();
    const bool measured = !r.measuredAngle.empty(); // the sensor is not ideal
    // The tables for people show each sample to its column's accuracy (omega at rest is
    // rounding noise, 1e-15 rad/s); the CSV keeps the doubles.
    const double thetaAccuracy = sampleAccuracy(r.angle),
                 omegaAccuracy = sampleAccuracy(r.velocity), uAccuracy = sampleAccuracy(r.torque),
                 measuredAccuracy = sampleAccuracy(r.measuredAngle);
    auto theta = [&](std::size_t k) { return formatToAccuracy(r.angle[k], thetaAccuracy); };
    auto omega = [&](std::size_t k) { return formatToAccuracy(r.velocity[k], omegaAccuracy); };
    auto u = [&](std::size_t k) { return formatToAccuracy(r.torque[k], uAccuracy); };
    auto thetaM = [&](std::size_t k) {
        return formatToAccuracy(r.measuredAngle[k], measuredAccuracy);
    };
    auto forEach = [&](const std::function<void(std::size_t)>& f) {
        for (std::size_t k = 0; k < n; ++k) {
            f(k);
        }
    };
    switch (format) {
    case ReportFormat::Header:
    case ReportFormat::Json:
        throw std::invalid_argument("simulationText: not a text format");
    case ReportFormat::Csv:
        out << "t,theta,omega,u" << (measured ? ",measured_theta" : "") << "\n";
        forEach([&](std::size_t k) {
            out << formatNumber(r.time[k], 15) << ',' << formatExact(r.angle[k]) << ','
                << formatExact(r.velocity[k]) << ',' << formatExact(r.torque[k]);
            if (measured) {
                out << ',' << formatExact(r.measuredAngle[k]);
            }
            out << '\n';
        });
        break;
    case ReportFormat::Markdown:
        out << "| t (s) | theta (rad) | omega (rad/s) | u (N m) |"
            << (measured ? " measured theta (rad) |\n|---|---|---|---|---|\n"
                         : "\n|---|---|---|---|\n");
        forEach([&](std::size_t k) {
            out << "| " << num(r.time[k]) << " | " << theta(k) << " | " << omega(k) << " | " << u(k)
                << " |";
            if (measured) {
                out << ' ' << thetaM(k) << " |";
            }
            out << '\n';
        });
        break;
    case ReportFormat::Latex:
        out << "% needs \\usepackage{booktabs}\n\\begin{tabular}{" << (measured ? "rrrrr" : "rrrr")
            << "}\n\\toprule\n"
               "$t$ (s) & $\\theta$ (rad) & $\\omega$ (rad/s) & $u$ (N m)"
            << (measured ? " & $\\theta_m$ (rad)" : "") << " \\\\\n\\midrule\n";
        forEach([&](std::size_t k) {
            out << num(r.time[k]) << " & " << theta(k) << " & " << omega(k) << " & " << u(k);
            if (measured) {
                out << " & " << thetaM(k);
            }
            out << " \\\\\n";
        });
        out << "\\bottomrule\n\\end{tabular}\n";
        break;
    }
    if (!r.message.empty() && format != ReportFormat::Csv) {
        out << "\n" << r.message << "\n";
    }
    return out.str();
}

} // namespace armtune::report_detail
