#include "report.h"

#include "number_format.h"
#include "report_detail.h"
#include "version.h"

#include <sstream>
#include <stdexcept>

namespace armtune {

using namespace report_detail;

ReportFormat parseReportFormat(const std::string& name) {
    return parseEnum<ReportFormat>(name, "parseReportFormat", "format");
}

std::string designReport(const Evaluation& e, ReportFormat format) {
    switch (format) {
    case ReportFormat::Json:
        return designJson(e);
    case ReportFormat::Header:
        return gainsHeader(e);
    case ReportFormat::Octave:
        return octaveCheckScript(e);
    case ReportFormat::Python:
        return pythonCheckScript(e);
    case ReportFormat::Csv:
    case ReportFormat::Markdown:
    case ReportFormat::Latex:
        break;
    }
    return designText(e, format);
}

std::string simulationReport(const SimulationResult& result, const DesignInput& input,
                             ReportFormat format) {
    switch (format) {
    case ReportFormat::Header:
    case ReportFormat::Octave:
    case ReportFormat::Python:
        throw std::invalid_argument(std::string("simulationReport: a time series has no ") +
                                    enumName(format) + " format");
    case ReportFormat::Json:
        return simulationJson(result, input);
    case ReportFormat::Csv:
    case ReportFormat::Markdown:
    case ReportFormat::Latex:
        break;
    }
    return simulationText(result, input, format);
}

std::string responsesCsv(const Evaluation& e) {
    std::vector<const SimulationResult*> shown;
    std::ostringstream out;
    out << "# ArmTune " << ARMTUNE_VERSION << " responses\n# section,quantity,value,unit\n"
        << inputCsv(e.input, "# ") << "t";
    std::size_t samples = 0;
    for (const Response& r : e.responses) {
        if (!r.result.ok()) {
            continue;
        }
        shown.push_back(&*r.result.value);
        samples = std::max(samples, r.result.value->time.size());
        const std::string prefix = std::string(toString(r.controller)) + "." + toString(r.plant);
        out << ',' << prefix << ".theta," << prefix << ".omega," << prefix << ".u";
        if (!r.result.value->measuredAngle.empty()) {
            out << ',' << prefix << ".measured_theta";
        }
    }
    out << '\n';
    for (std::size_t k = 0; k < samples; ++k) {
        out << formatExact(static_cast<double>(k) * e.input.period);
        for (const SimulationResult* s : shown) {
            if (k < s->time.size()) {
                out << ',' << formatExact(s->angle[k]) << ',' << formatExact(s->velocity[k]) << ','
                    << formatExact(s->torque[k]);
                if (!s->measuredAngle.empty()) {
                    out << ',' << formatExact(s->measuredAngle[k]);
                }
            } else {
                out << (s->measuredAngle.empty() ? ",,," : ",,,,");
            }
        }
        out << '\n';
    }
    return out.str();
}

} // namespace armtune
