#include "report_min_time.h"

#include "design_file.h"
#include "number_format.h"
#include "report_detail.h"
#include "version.h"

#include <nlohmann/json.hpp>

#include <sstream>
#include <stdexcept>

namespace armtune {

namespace {

using nlohmann::ordered_json;

ordered_json pair(const Eigen::Vector2d& x) { return ordered_json::array({x(0), x(1)}); }

std::string cell(const std::optional<double>& x) { return x ? formatExact(*x) : ""; }

} // namespace

std::string minTimeReport(const MinTimeStudy& s, const DesignInput& input, ReportFormat format) {
    if (!s.linear) {
        throw std::invalid_argument("minTimeReport: no linear sequence (" + s.error + ")");
    }
    const MinTimeSequence& l = *s.linear;
    if (format == ReportFormat::Json) {
        ordered_json j;
        j["armtune"] = ARMTUNE_VERSION;
        j["input"] = ordered_json::parse(designToJson(input));
        j["umax"] = s.umax;
        j["holdingTorque"] = s.holdingTorque;
        j["period"] = s.period;
        j["objective"] = "sum |u - u_ss|";
        j["linear"] = {{"samples", l.samples},
                       {"time", l.time},
                       {"torque", l.torque},
                       {"final", pair(l.final)}};
        if (s.nonlinear) {
            const MinTimeNonlinear& n = *s.nonlinear;
            j["nonlinear"] = {{"samples", n.samples},       {"time", n.time},
                              {"torque", n.torque},         {"finalError", pair(n.finalError)},
                              {"iterations", n.iterations}, {"converged", n.converged},
                              {"message", n.message}};
        }
        return j.dump(2) + "\n";
    }
    if (format != ReportFormat::Csv) {
        throw std::invalid_argument("minTimeReport: the formats are json and csv");
    }
    std::ostringstream out;
    out << "# umax," << formatExact(s.umax) << ",N m\n";
    out << "# holdingTorque," << formatExact(s.holdingTorque) << ",N m\n";
    out << "# linear.samples," << l.samples << ",\n";
    out << "# linear.time," << formatExact(l.time) << ",s\n";
    out << "# linear.final.theta," << formatExact(l.final(0)) << ",rad\n";
    out << "# linear.final.omega," << formatExact(l.final(1)) << ",rad/s\n";
    const std::size_t nonlinearSamples = s.nonlinear ? s.nonlinear->torque.size() : 0;
    if (s.nonlinear) {
        const MinTimeNonlinear& n = *s.nonlinear;
        out << "# nonlinear.samples," << n.samples << ",\n";
        out << "# nonlinear.time," << formatExact(n.time) << ",s\n";
        out << "# nonlinear.finalError.theta," << formatExact(n.finalError(0)) << ",rad\n";
        out << "# nonlinear.finalError.omega," << formatExact(n.finalError(1)) << ",rad/s\n";
        out << "# nonlinear.iterations," << n.iterations << ",\n";
        out << "# nonlinear.converged," << (n.converged ? "true" : "false") << ",\n";
        if (!n.message.empty()) {
            out << "# nonlinear.message," << report_detail::csvField(n.message) << ",\n";
        }
    }
    out << report_detail::inputCsv(input, "# ");
    out << "k,t,u_linear,u_nonlinear\n";
    const std::size_t rows = std::max(l.torque.size(), nonlinearSamples);
    for (std::size_t k = 0; k < rows; ++k) {
        out << k << ',' << formatExact(static_cast<double>(k) * s.period) << ','
            << (k < l.torque.size() ? formatExact(l.torque[k]) : "") << ','
            << (k < nonlinearSamples ? formatExact(s.nonlinear->torque[k]) : "") << '\n';
    }
    return out.str();
}

std::string minTimeSweepReport(const std::vector<MinTimeLimitRow>& rows, ReportFormat format) {
    if (format == ReportFormat::Json) {
        ordered_json j = ordered_json::array();
        for (const MinTimeLimitRow& r : rows) {
            ordered_json o;
            o["umax"] = r.umax;
            o["reachable"] = r.reachable;
            o["samples"] = r.reachable ? ordered_json(r.samples) : ordered_json();
            o["time"] = r.reachable ? ordered_json(r.time) : ordered_json();
            o["nonlinearSamples"] =
                r.nonlinearSamples ? ordered_json(*r.nonlinearSamples) : ordered_json();
            o["nonlinearTime"] = r.nonlinearTime ? ordered_json(*r.nonlinearTime) : ordered_json();
            o["nonlinearConverged"] = r.nonlinearConverged;
            o["message"] = r.message;
            j.push_back(std::move(o));
        }
        return j.dump(2) + "\n";
    }
    if (format != ReportFormat::Csv) {
        throw std::invalid_argument("minTimeSweepReport: the formats are json and csv");
    }
    std::ostringstream out;
    out << "umax,reachable,samples,time,nonlinear_samples,nonlinear_time,nonlinear_converged,"
           "message\n";
    for (const MinTimeLimitRow& r : rows) {
        out << formatExact(r.umax) << ',' << (r.reachable ? "true" : "false") << ','
            << (r.reachable ? std::to_string(r.samples) : "") << ','
            << cell(r.reachable ? std::optional<double>(r.time) : std::nullopt) << ','
            << (r.nonlinearSamples ? std::to_string(*r.nonlinearSamples) : "") << ','
            << cell(r.nonlinearTime) << ',' << (r.nonlinearConverged ? "true" : "false") << ','
            << report_detail::csvField(r.message) << '\n';
    }
    return out.str();
}

} // namespace armtune
