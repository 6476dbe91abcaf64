#include "report.h"

#include "number_format.h"

#include <nlohmann/json.hpp>

#include <sstream>
#include <stdexcept>

namespace armtune {

namespace {

using nlohmann::ordered_json;

/// The controllers of the band, deadbeat first.
std::vector<const ControllerBand*> bands(const RobustnessBand& band) {
    std::vector<const ControllerBand*> out;
    for (const std::optional<ControllerBand>* b : {&band.deadbeat, &band.lqr}) {
        if (*b) {
            out.push_back(&**b);
        }
    }
    return out;
}

std::string bandCsv(const RobustnessBand& band) {
    const std::vector<const ControllerBand*> bs = bands(band);
    std::ostringstream out;
    out << "t";
    for (const ControllerBand* b : bs) {
        out << ',' << toString(b->controller) << "_theta_min," << toString(b->controller)
            << "_theta_max";
    }
    out << '\n';
    for (std::size_t k = 0; k < band.time.size(); ++k) {
        out << formatExact(band.time[k]);
        for (const ControllerBand* b : bs) {
            if (k < b->angleMin.size()) { // else every arm of it was unstable
                out << ',' << formatExact(b->angleMin[k]) << ',' << formatExact(b->angleMax[k]);
            } else {
                out << ",,";
            }
        }
        out << '\n';
    }
    return out.str();
}

std::string bandJson(const RobustnessBand& band) {
    ordered_json j;
    j["arms"] = band.arms;
    j["spread"] = band.spread;
    j["seed"] = band.seed;
    j["plant"] = toString(band.plant);
    j["time"] = band.time;
    for (const ControllerBand* b : bands(band)) {
        j[toString(b->controller)] = {{"arms", b->arms},
                                      {"unstable", b->unstable},
                                      {"thetaMin", b->angleMin},
                                      {"thetaMax", b->angleMax}};
    }
    return j.dump(2) + "\n";
}

} // namespace

std::string bandReport(const RobustnessBand& band, ReportFormat format) {
    if (format == ReportFormat::Csv) {
        return bandCsv(band);
    }
    if (format == ReportFormat::Json) {
        return bandJson(band);
    }
    throw std::invalid_argument("bandReport: a band is written as csv or json");
}

} // namespace armtune
