#include "report_detail.h"

#include "accuracy.h"
#include "number_format.h"
#include "paper_reference.h"
#include "version.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace armtune::report_detail {

namespace {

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
        if (!controllerOff(e.design, s.controller)) {
            out << markdownRow(metricsCells(s));
        }
    }
    for (const Response& s : e.responses) {
        if (s.result.ok() && !s.result.value->message.empty()) {
            out << "\n" << s.result.value->message << "\n";
        }
    }
    if (!paper.empty()) {
        out << "\n## the paper's printed values\n\n"
            << markdownRow({"quantity", "printed", "computed", "unit", "note"}) << markdownRule(5);
        for (const PaperComparison& p : paper) {
            out << markdownRow({p.quantity, num(p.printed), num(p.computed), p.unit,
                                (p.erratum ? "erratum: " : "") + p.note});
        }
    }
    return out.str();
}

/// The metrics of each response as rows for people, a section per response.
std::vector<Row> responseRows(const Evaluation& e) {
    std::vector<Row> rows;
    for (const Response& s : e.responses) {
        if (controllerOff(e.design, s.controller)) {
            continue;
        }
        const std::string section =
            std::string("response: ") + toString(s.controller) +
            (s.plant == Plant::Linear ? " on the linear model" : " on the nonlinear arm");
        if (!s.result.ok()) {
            rows.push_back({section, "error", s.result.error, ""});
            continue;
        }
        const std::vector<std::string> cells = metricsCells(s);
        rows.push_back({section, "rise time", cells[2], "s"});
        rows.push_back({section, "settling time", cells[3], "s"});
        rows.push_back({section, "overshoot", cells[4], "%"});
        rows.push_back({section, "steady-state error", cells[5], "rad"});
        rows.push_back({section, "peak |u|", cells[6], "N m", "peak $|u|$"});
        rows.push_back({section, "cost J", cells[7], "", "cost $J$"});
        for (std::size_t i = 0; i < s.metrics.recoveryTimes.size(); ++i) {
            rows.push_back({section, "recovery after event " + std::to_string(i + 1),
                            opt(s.metrics.recoveryTimes[i]), "s"});
        }
        if (!s.result.value->message.empty()) {
            rows.push_back({section, "", s.result.value->message, ""});
        }
    }
    return rows;
}

/// Text with the symbols the paper's rows write in ASCII ("K1", "x2(T)", "theta_0", "u_ss",
/// "R") in math mode, numbers through texValue().
std::string texWords(const std::string& text) {
    std::string out;
    std::size_t from = 0;
    while (from <= text.size()) {
        const std::size_t end = std::min(text.find(' ', from), text.size());
        std::string word = text.substr(from, end - from), before, after;
        while (!word.empty() && word.front() == '(') {
            before += word.front();
            word.erase(0, 1);
        }
        while (!word.empty() && std::string(",;:)").find(word.back()) != std::string::npos &&
               word.rfind("(T)") != word.size() - 3) {
            after.insert(after.begin(), word.back());
            word.pop_back();
        }
        const bool indexed = word.size() >= 2 &&
                             std::isalpha(static_cast<unsigned char>(word[0])) &&
                             std::isdigit(static_cast<unsigned char>(word[1])) &&
                             (word.size() == 2 || word.substr(2) == "(T)");
        const bool subscripted = word.find('_') != std::string::npos && word.front() != '_';
        const bool symbol = word == "R" || indexed || subscripted;
        const bool tied = from >= 5 && text.compare(from - 5, 5, "(eq. ") == 0; // "(eq.~14)"
        out += (from ? (tied ? "~" : " ") : "") + latexEscape(before) +
               (symbol ? "$" + texSymbol(word) + "$" : texValue(word)) + latexEscape(after);
        from = end + 1;
    }
    return out;
}

std::string designLatex(const Evaluation& e, const std::vector<Row>& rows,
                        const std::vector<PaperComparison>& paper) {
    std::ostringstream out;
    out << "% ArmTune design report, to \\input into a LaTeX document whose preamble has\n"
           "% \\usepackage{longtable}\n"
        << latexRowsTable(rows, "ArmTune design") << "\n"
        << latexRowsTable(responseRows(e), "Responses");
    if (!paper.empty()) {
        // Four narrow columns and the note below each row, across the page.
        out << "\n\\noindent\\textbf{The paper's printed values}\n"
               "\\begin{longtable}{@{}p{0.28\\linewidth}p{0.18\\linewidth}p{0.17\\linewidth}"
               "p{0.24\\linewidth}@{}}\n\\hline\nquantity & unit & printed & computed \\\\\n"
               "\\hline\n\\endhead\n\\hline\n\\endfoot\n";
        for (const PaperComparison& p : paper) {
            out << texWords(p.quantity) << " & " << texUnit(p.unit) << " & "
                << texValue(num(p.printed)) << " & " << texValue(num(p.computed))
                << " \\\\*\n\\multicolumn{4}{@{}p{0.9\\linewidth}@{}}{\\quad\\small "
                << texWords((p.erratum ? "erratum: " : "") + p.note) << "} \\\\\n";
        }
        out << "\\end{longtable}\n";
    }
    return out.str();
}

} // namespace

std::string designText(const Evaluation& e, ReportFormat format) {
    if (format == ReportFormat::Csv) {
        return designCsv(e);
    }
    const std::vector<Row> rows = designRows(e);
    const std::vector<PaperComparison> paper = comparePaper(e.input, e.design);
    switch (format) {
    case ReportFormat::Markdown:
        return designMarkdown(e, rows, paper);
    case ReportFormat::Latex:
        return designLatex(e, rows, paper);
    case ReportFormat::Csv:
    case ReportFormat::Json:
    case ReportFormat::Header:
    case ReportFormat::Octave:
    case ReportFormat::Python:
        break;
    }
    throw std::invalid_argument("designText: not a text format");
}

std::string simulationText(const SimulationResult& r, const DesignInput& input,
                           ReportFormat format) {
    std::ostringstream out;
    const std::string what =
        std::string(toString(r.controller)) +
        (r.plant == Plant::Linear ? " on the linear model" : " on the nonlinear arm");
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
    case ReportFormat::Octave:
    case ReportFormat::Python:
    case ReportFormat::Json:
        throw std::invalid_argument("simulationText: not a text format");
    case ReportFormat::Csv:
        // The inputs first, as comment lines in the design CSV's columns (pandas: comment='#').
        out << "# ArmTune " << ARMTUNE_VERSION << " simulation: " << what
            << "\n# section,quantity,value,unit\n# simulation,plant," << toString(r.plant)
            << ",\n# simulation,controller," << toString(r.controller) << ",\n"
            << inputCsv(input, "# ") << "t,theta,omega,u" << (measured ? ",measured_theta" : "")
            << "\n";
        forEach([&](std::size_t k) {
            out << formatExact(r.time[k]) << ',' << formatExact(r.angle[k]) << ','
                << formatExact(r.velocity[k]) << ',' << formatExact(r.torque[k]);
            if (measured) {
                out << ',' << formatExact(r.measuredAngle[k]);
            }
            out << '\n';
        });
        break;
    case ReportFormat::Markdown:
        out << "# ArmTune simulation: " << what << "\n\n## input\n\n"
            << markdownRow({"quantity", "value", "unit"}) << markdownRule(3);
        for (const Row& row : inputRows(input)) {
            out << markdownRow({row.quantity, row.value, row.unit});
        }
        out << "\n## time series\n\n| t (s) | theta (rad) | omega (rad/s) | u (N m) |"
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
        out << "% ArmTune simulation, to \\input into a LaTeX document whose preamble has\n"
               "% \\usepackage{longtable}\n"
            << latexRowsTable(inputRows(input), "ArmTune simulation: " + what) << "\n";
        // Four columns fit the text width; with the measured angle, two tables of three
        // (the angle beside the measured angle, then omega and u).
        auto table =
            [&](const std::vector<std::pair<std::string, std::function<std::string(std::size_t)>>>&
                    columns) {
                out << "\n{\\setlength{\\tabcolsep}{4pt}\n\\begin{longtable}{@{}"
                    << std::string(columns.size() + 1, 'r') << "@{}}\n\\hline\n$t$ (s)";
                for (const auto& c : columns) {
                    out << " & " << c.first;
                }
                out << " \\\\\n\\hline\n\\endhead\n\\hline\n\\endfoot\n";
                forEach([&](std::size_t k) {
                    out << texValue(num(r.time[k]));
                    for (const auto& c : columns) {
                        out << " & " << texValue(c.second(k));
                    }
                    out << " \\\\\n";
                });
                out << "\\end{longtable}}\n";
            };
        const std::pair<std::string, std::function<std::string(std::size_t)>> thetaColumn{
            "$\\theta$ (rad)", theta},
            omegaColumn{"$\\omega$ (rad/s)", omega}, uColumn{"$u$ ($\\mathrm{N\\,m}$)", u},
            measuredColumn{"$\\theta_m$ (rad)", thetaM};
        if (measured) {
            table({thetaColumn, measuredColumn});
            table({omegaColumn, uColumn});
        } else {
            table({thetaColumn, omegaColumn, uColumn});
        }
        break;
    }
    if (!r.message.empty() && format != ReportFormat::Csv) {
        out << "\n" << (format == ReportFormat::Latex ? texValue(r.message) : r.message) << "\n";
    }
    return out.str();
}

} // namespace armtune::report_detail
